package org.leversc.fiji.figure;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;
import org.leversc.fiji.render.CpuRenderer;
import org.leversc.fiji.render.Frame;
import org.leversc.fiji.volume.SampleSpheroid;

/** Previews for a view drawn elsewhere (the browser view) keep to the figure's preview budget. */
class FigurePreviewTest {

  private Figure figure;

  @AfterEach
  void close() {
    if (figure != null) {
      figure.close();
    }
  }

  @Test
  void previewCapturesShrinkToMeetTheRateAndKeepFullSizeWhereFramesAreCheap() {
    figure = new Figure(6, "t", new CpuRenderer(2), 40, 30, m -> {});
    figure.show(new SampleSpheroid(64, 64, 32));
    // Previewing outlasts the captures however slowly a busy machine draws them (at the usual
    // 200 ms rest, one drawn that slowly ends it before it is asked about).
    figure.setPreviewRestMs(30_000);
    figure.setPreviewRate(1000); // 1 ms a preview: no frame of this size is that quick
    Frame f = null;
    for (int i = 0; i < 6; i++) {
      f = figure.previewCapture(400, 300, () -> true).frame();
    }
    assertTrue(figure.previewing(), "a preview capture counts as a preview request");
    assertTrue(f.width() <= 100 && f.height() <= 75, "coarsened: " + f.width() + "×" + f.height());
    figure.setPreviewRate(0.5); // 2 s a preview: cheap frames come at full size
    for (int i = 0; i < 30; i++) { // refining by half again a frame from the coarsest
      f = figure.previewCapture(80, 60, () -> true).frame();
    }
    assertEquals(80, f.width());
    assertEquals(60, f.height());
  }

  @Test
  void previewsGoToTheListenersAndTheFullFrameFollowsOnceTheyStop() throws Exception {
    java.util.List<String> log = new java.util.concurrent.CopyOnWriteArrayList<>();
    figure = new Figure(6, "t", new CpuRenderer(2), 80, 60, log::add);
    figure.show(new SampleSpheroid(32, 32, 16));
    java.util.concurrent.BlockingQueue<Object[]> frames =
        new java.util.concurrent.LinkedBlockingQueue<>();
    figure.addFrameListener(
        (f, version, preview) -> frames.add(new Object[] {f, version, preview}));
    figure.model().updateView(v -> v.withZoom(0.2));
    long v = figure.version();
    figure.preview();
    Object[] first = frames.poll(20, java.util.concurrent.TimeUnit.SECONDS);
    assertTrue(first != null, "a preview came: " + log);
    assertEquals(true, first[2]);
    assertEquals(v, first[1]);
    Object[] refined = frames.poll(20, java.util.concurrent.TimeUnit.SECONDS);
    assertTrue(refined != null, "the full frame came: " + log);
    assertEquals(false, refined[2]);
    assertEquals(80, ((Frame) refined[0]).width());
    assertTrue(!figure.previewing());
  }
}
