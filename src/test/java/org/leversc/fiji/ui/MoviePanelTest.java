package org.leversc.fiji.ui;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import ij.ImagePlus;
import ij.plugin.AVI_Reader;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.CancellationException;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.TimeUnit;
import javax.swing.SwingUtilities;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.leversc.fiji.Awaiting;
import org.leversc.fiji.params.ClipMode;
import org.leversc.fiji.params.Keyframe;
import org.leversc.fiji.params.Movie;
import org.leversc.fiji.plugin.ImageJMovies;
import org.leversc.fiji.render.Frame;

/** The Movie panel: keyframes from the view, preview, AVI through ImageJ, cancel, JSON. */
class MoviePanelTest {

  @TempDir Path dir;

  private static void onEdt(Runnable r) throws Exception {
    SwingUtilities.invokeAndWait(r);
  }

  /** A panel writing through ImageJ, with two keyframes 0.4 s apart at 10 fps, 64×48. */
  private MoviePanel twoKeyframes(WindowHarness h) throws Exception {
    MoviePanel[] p = new MoviePanel[1];
    onEdt(() -> p[0] = new MoviePanel(h.figure, new ImageJMovies()));
    MoviePanel m = p[0];
    onEdt(
        () -> {
          m.seconds.setValue(0.4);
          m.fps.setValue(10.0);
          m.width.setValue(64);
          m.height.setValue(48);
          m.addKeyframe();
        });
    h.drag(h.cx() - 30, h.cy(), h.cx() + 20, h.cy() + 10);
    h.figure
        .model()
        .update(s -> s.withView(s.view().withZoom(0.3).withClipMode(ClipMode.BEHIND_PLANE)));
    onEdt(m::addKeyframe);
    return m;
  }

  private static Frame captureOf(WindowHarness h, Keyframe k) {
    h.figure.model().update(s -> s.withView(k.view()).withRender(k.render()));
    return h.figure.capture(64, 48);
  }

  private static int[] slice(ImagePlus imp, int n) {
    int[] px = ((int[]) imp.getStack().getProcessor(n).getPixels()).clone();
    for (int i = 0; i < px.length; i++) {
      px[i] &= 0xffffff;
    }
    return px;
  }

  @Test
  void aKeyframeMovieWrittenToAviReadsBackWithImageJ() throws Exception {
    try (WindowHarness h = new WindowHarness(160, 120)) {
      MoviePanel m = twoKeyframes(h);
      assertEquals(2, m.keyframes.size());
      var before = h.figure.state().view();
      Path avi = dir.resolve("movie.avi");
      CompletableFuture<Void>[] done = new CompletableFuture[1];
      onEdt(() -> done[0] = m.start(false, avi));
      done[0].get(120, TimeUnit.SECONDS);
      WindowHarness.settle();
      assertEquals(5, m.progress.getValue());
      assertTrue(m.status.getText().startsWith("5 frames written"), m.status.getText());
      assertEquals(before, h.figure.state().view(), "the view is restored");
      ImagePlus back = AVI_Reader.open(avi.toString(), false);
      assertEquals(5, back.getStackSize());
      assertEquals(64, back.getWidth());
      assertEquals(48, back.getHeight());
      assertArrayEquals(captureOf(h, m.keyframes.get(0)).rgb(), slice(back, 1), "first frame");
      assertArrayEquals(captureOf(h, m.keyframes.get(1)).rgb(), slice(back, 5), "last frame");
      assertFalse(java.util.Arrays.equals(slice(back, 1), slice(back, 3)), "it moves");
    }
  }

  @Test
  void cancellingStopsTheMovieAndWritesNothing() throws Exception {
    try (WindowHarness h = new WindowHarness(160, 120)) {
      MoviePanel m = twoKeyframes(h);
      Path avi = dir.resolve("never.avi");
      CompletableFuture<Void>[] done = new CompletableFuture[1];
      onEdt(
          () -> {
            m.turnSeconds.setValue(600.0); // a long 360° turn: 6001 frames
            done[0] = m.start(true, avi);
            assertTrue(m.cancel.isEnabled());
            m.cancel.doClick();
          });
      assertThrows(CancellationException.class, () -> done[0].get(60, TimeUnit.SECONDS));
      WindowHarness.settle();
      assertEquals("cancelled", m.status.getText());
      assertFalse(Files.exists(avi));
      assertTrue(m.write.isEnabled() && !m.cancel.isEnabled());
    }
  }

  @Test
  void keyframesReorderDeleteSaveAndLoad() throws Exception {
    try (WindowHarness h = new WindowHarness(160, 120)) {
      MoviePanel m = twoKeyframes(h);
      Keyframe first = m.keyframes.get(0);
      onEdt(
          () -> {
            m.list.setSelectedIndex(0);
            m.moveSelected(1);
          });
      assertEquals(first, m.keyframes.get(1));
      assertEquals(1, m.list.getSelectedIndex());
      onEdt(() -> m.seconds.setValue(3.0));
      assertEquals(3.0, m.keyframes.get(1).seconds());
      Path json = dir.resolve("keys.json");
      Movie saved = m.movie();
      m.saveKeyframes(json);
      onEdt(
          () -> {
            m.deleteSelected();
            m.deleteSelected();
          });
      assertEquals(0, m.keyframes.size());
      onEdt(
          () -> {
            try {
              m.loadKeyframes(json);
            } catch (java.io.IOException e) {
              throw new IllegalStateException(e);
            }
          });
      assertEquals(saved, m.movie());
    }
  }

  @Test
  void previewPlaysTheKeyframesInTheWindow() throws Exception {
    try (WindowHarness h = new WindowHarness(160, 120)) {
      MoviePanel m = twoKeyframes(h);
      h.figure.model().update(s -> s.withViewReset());
      onEdt(m.preview::doClick);
      Awaiting.until("the preview ends", () -> !m.preview.isSelected());
      assertEquals(m.keyframes.get(1).view(), h.figure.state().view(), "at the last keyframe");
    }
  }
}
