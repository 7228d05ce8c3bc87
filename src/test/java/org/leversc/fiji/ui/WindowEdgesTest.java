package org.leversc.fiji.ui;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.Component;
import java.awt.Dimension;
import java.awt.Rectangle;
import java.awt.Window;
import java.awt.event.MouseEvent;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.BlockingQueue;
import java.util.concurrent.LinkedBlockingQueue;
import java.util.concurrent.Semaphore;
import java.util.concurrent.TimeUnit;
import javax.swing.AbstractButton;
import javax.swing.JDialog;
import javax.swing.SwingUtilities;
import org.junit.jupiter.api.Test;
import org.leversc.fiji.figure.Figure;
import org.leversc.fiji.figure.PickResult;
import org.leversc.fiji.math.Mat3;
import org.leversc.fiji.params.FigureState;
import org.leversc.fiji.params.Keyframe;
import org.leversc.fiji.render.CpuRenderer;
import org.leversc.fiji.render.Frame;
import org.leversc.fiji.render.RenderLimits;
import org.leversc.fiji.render.Renderer;
import org.leversc.fiji.render.Scene;
import org.leversc.fiji.volume.SampleSpheroid;
import org.leversc.fiji.volume.VoxelSource;

/** The window's rough edges a new user met: toolbar, Movie dialog, keyframe list, Play. */
class WindowEdgesTest {

  /** Actions with every toolbar button a Fiji figure has (Re-send, Open OME-Zarr). */
  private static final FigureWindow.Actions ALL_BUTTONS =
      new FigureWindow.Actions() {
        public void voxelClicked(PickResult pick) {}

        public void snapshot() {}

        public void resend() {}

        public boolean canResend() {
          return true;
        }

        public boolean canOpen() {
          return true;
        }

        public void closed() {}
      };

  @Test
  void everyToolbarControlIsInsideTheWindowAtItsDefaultSize() throws Exception {
    try (WindowHarness h = new WindowHarness(160, 120)) {
      FigureWindow[] w = new FigureWindow[1];
      Figure figure = new Figure(8, "default size", new CpuRenderer(1), 800, 600, m -> {});
      try {
        SwingUtilities.invokeAndWait(
            () -> {
              // as the window opens in Fiji: packed around the 800×600 view and the sidebar
              w[0] = new FigureWindow(figure, "default size", ALL_BUTTONS);
              w[0].setVisible(true);
            });
        WindowHarness.settle();
        FigureWindow window = w[0];
        int viewAndSidebar =
            window.renderArea().getPreferredSize().width
                + window.sidebar().getPreferredSize().width;
        assertTrue(
            window.getContentPane().getWidth() <= viewAndSidebar,
            "the toolbar does not widen the window: " + window.getContentPane().getWidth());
        assertToolbarInside(window);
        // narrower still, by hand: the toolbar wraps onto more rows and keeps every control
        SwingUtilities.invokeAndWait(
            () -> {
              window.setSize(420, window.getHeight());
              window.validate();
              window.validate(); // the toolbar's height follows its new width
            });
        assertToolbarInside(window);
      } finally {
        if (w[0] != null) {
          SwingUtilities.invokeAndWait(w[0]::dispose);
        }
        figure.close();
      }
    }
  }

  private static void assertToolbarInside(FigureWindow window) throws Exception {
    List<String> names = new ArrayList<>();
    SwingUtilities.invokeAndWait(
        () -> {
          Rectangle visible = new Rectangle(window.getContentPane().getSize());
          for (Component c : window.toolbar().getComponents()) {
            if (!c.isVisible()) {
              continue;
            }
            Rectangle r = SwingUtilities.convertRectangle(c.getParent(), c.getBounds(), window);
            r = SwingUtilities.convertRectangle(window, r, window.getContentPane());
            String name = c instanceof AbstractButton b ? b.getText() : c.getClass().getName();
            assertTrue(r.width > 0 && r.height > 0, name + " has no size: " + r);
            assertTrue(visible.contains(r), name + " at " + r + " is outside " + visible);
            names.add(name);
          }
          Rectangle bar = window.toolbar().getBounds();
          assertTrue(bar.y + bar.height <= window.renderArea().getY(), "the view starts below it");
        });
    for (String expected :
        List.of("Open OME-Zarr…", "Re-send image", "Grid", "Scale bar", "Axes", "Movie…")) {
      assertTrue(names.contains(expected), expected + " in " + names);
    }
  }

  @Test
  void theMovieDialogOpensInsideTheScreen() throws Exception {
    try (WindowHarness h = new WindowHarness(160, 120)) {
      Rectangle screen = MovieDialog.screen(h.window);
      // the figure window at the screen's right edge, where the dialog has no room beside it
      SwingUtilities.invokeAndWait(
          () -> h.window.setLocation(screen.x + screen.width - h.window.getWidth(), screen.y));
      AbstractButton movie = find(h.window, "movie");
      SwingUtilities.invokeAndWait(movie::doClick);
      WindowHarness.settle();
      JDialog dialog = null;
      for (Window w : h.window.getOwnedWindows()) {
        if (w instanceof JDialog d && d.isShowing()) {
          dialog = d;
        }
      }
      assertNotNull(dialog, "the Movie dialog opened");
      Rectangle at = dialog.getBounds();
      SwingUtilities.invokeAndWait(((Window) dialogOf(h))::dispose);
      assertTrue(screen.contains(at), at + " inside " + screen);
    }
    Rectangle screen = new Rectangle(0, 0, 1280, 1024);
    Dimension size = new Dimension(500, 400);
    assertEquals(
        new java.awt.Point(1000 - WindowPlacement.GAP - 500, 100),
        MovieDialog.placement(new Rectangle(1000, 100, 280, 600), size, screen),
        "left of a window at the right edge");
  }

  private static Window dialogOf(WindowHarness h) {
    for (Window w : h.window.getOwnedWindows()) {
      if (w instanceof JDialog) {
        return w;
      }
    }
    throw new AssertionError("no dialog");
  }

  private static AbstractButton find(java.awt.Container c, String name) {
    for (Component k : c.getComponents()) {
      if (k instanceof AbstractButton b && name.equals(b.getName())) {
        return b;
      }
      if (k instanceof java.awt.Container inner) {
        AbstractButton b = find(inner, name);
        if (b != null) {
          return b;
        }
      }
    }
    return null;
  }

  @Test
  void keyframesThatDifferOnlyInRotationReadDifferently() throws Exception {
    try (WindowHarness h = new WindowHarness(160, 120)) {
      FigureState s = h.figure.state();
      double[] turned = Mat3.rotation(0, 1, 0, Math.toRadians(30)).toColumnMajor4x4();
      Keyframe straight = Keyframe.of(s, 2);
      Keyframe rotated = Keyframe.of(s.withView(s.view().withWorldRot(turned)), 2);
      String a = MoviePanel.describe(0, straight);
      String b = MoviePanel.describe(0, rotated);
      assertNotEquals(a, b);
      assertTrue(a.endsWith("not turned"), a);
      assertTrue(b.contains("turned 30.0° about ("), b);
      String axis = b.substring(b.indexOf('(') + 1, b.indexOf(')'));
      assertTrue(axis.equals("0.00, 1.00, 0.00") || axis.equals("0.00, -1.00, 0.00"), b);
    }
    double[] about = Mat3.rotation(1, 0, 0, Math.toRadians(-90)).toColumnMajor4x4();
    assertEquals("turned 90.0° about (-1.00, 0.00, 0.00)", MoviePanel.rotation(about));
    assertEquals(
        "turned 180.0° about (0.00, 0.00, 1.00)",
        MoviePanel.rotation(Mat3.rotation(0, 0, 1, Math.PI).toColumnMajor4x4()));
  }

  @Test
  void theReadoutFollowsAReplacedImageAfterThePointerLeft() throws Exception {
    try (WindowHarness h = new WindowHarness(160, 120)) {
      h.figure.model().updateView(v -> v.withZoom(0.4));
      WindowHarness.settle();
      h.mouse(MouseEvent.MOUSE_MOVED, h.cx(), h.cy(), 0, MouseEvent.NOBUTTON, 0);
      h.mouse(MouseEvent.MOUSE_EXITED, h.cx(), h.cy(), 0, MouseEvent.NOBUTTON, 0);
      String before = h.window.renderArea().readoutText();
      String oldName = h.figure.volume().channelInfo().get(0).name();
      assertTrue(before.contains(oldName), before);
      h.figure.show(new ManyChannels(1)); // a script replaces the image
      WindowHarness.settle();
      String after = h.window.renderArea().readoutText();
      assertFalse(after.contains(oldName), "stale: " + after);
      // the readout speaks of the last point the mouse was at, in the new image
      assertTrue(after.contains("A rather long channel name 1"), after);
      assertTrue(h.window.renderArea().readoutLabel().isVisible());
    }
  }

  @Test
  void theWindowSaysWhichResolutionLevelTheViewIsDrawnFrom() throws Exception {
    try (WindowHarness h = new WindowHarness(64, 48)) {
      WindowHarness.settle();
      assertFalse(h.window.level.isVisible(), "an in-core image has one level: nothing to say");
      int[] d = {64, 64, 32};
      float[][] level0 = new float[1][d[0] * d[1] * d[2]];
      for (int i = 0; i < level0[0].length; i++) {
        level0[0][i] = i % 89;
      }
      var image =
          org.leversc.fiji.volume.multires.MultiResolutionImage.open(
              org.leversc.fiji.volume.multires.InMemoryLevels.pyramid(
                  "levels", d, new double[] {1, 1, 1}, 1, 1, level0, 3, true, null),
              new org.leversc.fiji.volume.multires.CacheBudgets(16L << 20, 16L << 20));
      h.figure.show(image, FigureState.ImageLink.NONE);
      h.figure.model().update(s -> s.withView(s.view().withLevel(1)));
      WindowHarness.settle();
      assertTrue(h.window.level.isVisible());
      assertEquals("Level 1 of 0–2 (fixed)", h.window.level.getText().trim());
      // auto: seen from far away a coarse level does; zoomed in, the finest
      h.figure
          .model()
          .update(
              s ->
                  s.withView(
                      s.view()
                          .withLevel(org.leversc.fiji.params.ViewParams.LEVEL_AUTO)
                          .withZoom(-8)));
      String far = awaitLevelText(h);
      h.figure.model().update(s -> s.withView(s.view().withZoom(0.9)));
      String near = awaitLevelTextOtherThan(h, far);
      assertTrue(far.matches("Level [12] of 0–2 \\(auto\\)"), far);
      assertEquals("Level 0 of 0–2 (auto)", near);
    }
  }

  private static String awaitLevelText(WindowHarness h) throws Exception {
    return awaitLevelTextOtherThan(h, "Level 1 of 0–2 (fixed)");
  }

  /** The level label's text once it says something else than {@code old} (auto is found late). */
  private static String awaitLevelTextOtherThan(WindowHarness h, String old) throws Exception {
    long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(30);
    String[] text = new String[1];
    do {
      WindowHarness.settle();
      SwingUtilities.invokeAndWait(() -> text[0] = h.window.level.getText().trim());
    } while (text[0].equals(old) && System.nanoTime() < deadline);
    return text[0];
  }

  /** A CPU renderer that draws a frame only once the test lets it (one permit each). */
  private static final class HeldRenderer implements Renderer {
    final CpuRenderer cpu = new CpuRenderer(1);
    final Semaphore permits = new Semaphore(0);
    final BlockingQueue<Integer> drawnTimes = new LinkedBlockingQueue<>();

    public String description() {
      return "held cpu";
    }

    public RenderLimits limits() {
      return cpu.limits();
    }

    public Frame render(Scene scene) {
      try {
        if (!permits.tryAcquire(60, TimeUnit.SECONDS)) {
          throw new IllegalStateException("the test released no frame");
        }
      } catch (InterruptedException e) {
        Thread.currentThread().interrupt();
        throw new IllegalStateException(e);
      }
      Frame f = cpu.render(scene);
      drawnTimes.add(scene.view().time());
      return f;
    }

    public void close() {
      permits.release(1000);
      cpu.close();
    }
  }

  /** Four time points of the sample. */
  private static VoxelSource series() {
    SampleSpheroid s = new SampleSpheroid(16, 16, 8);
    return new VoxelSource() {
      public int sizeX() {
        return s.sizeX();
      }

      public int sizeY() {
        return s.sizeY();
      }

      public int sizeZ() {
        return s.sizeZ();
      }

      public int channels() {
        return 1;
      }

      public int frames() {
        return 4;
      }

      public double[] voxelSize() {
        return s.voxelSize();
      }

      public void readPlane(int t, int c, int z, float[] dest) {
        s.readPlane(0, 0, z, dest);
        for (int i = 0; i < dest.length; i++) {
          dest[i] *= 1 + t;
        }
      }

      public String channelName(int c) {
        return "nuclei";
      }
    };
  }

  @Test
  void playStepsOnlyOnceEachTimePointIsShownAtTheChosenRate() throws Exception {
    HeldRenderer held = new HeldRenderer();
    held.permits.release(1000); // the window's first frames come freely
    try (WindowHarness h = new WindowHarness(48, 36, series(), p -> {}, held)) {
      h.shown(); // the first frame is on screen
      held.permits.drainPermits();
      held.drawnTimes.clear();
      BlockingQueue<Integer> times = new LinkedBlockingQueue<>();
      h.figure.model().addListener((b, n, c) -> times.add(n.view().time()));
      SwingUtilities.invokeAndWait(
          () -> {
            h.window.playRate.setValue(60.0); // a step each 17 ms where frames keep up
            h.window.play.doClick();
          });
      for (int step = 1; step <= 5; step++) {
        int expected = step % 4;
        Integer t = times.poll(30, TimeUnit.SECONDS);
        assertEquals(expected, t, "Play stepped to the next time point");
        // its frame is held back: at 60/s a timer would have stepped a dozen times by now
        assertNull(times.poll(300, TimeUnit.MILLISECONDS), "no step past an undrawn frame");
        // let frames through one at a time (one still queued from before may come first)
        Integer drawn;
        do {
          held.permits.release();
          drawn = held.drawnTimes.poll(30, TimeUnit.SECONDS);
        } while (drawn != null && drawn != expected);
        assertEquals(expected, drawn, "its frame drawn");
      }
      SwingUtilities.invokeAndWait(h.window.play::doClick); // pause
      held.permits.release(1000);
      WindowHarness.settle();
      int at = h.figure.state().view().time();
      h.shown();
      assertEquals(at, h.figure.state().view().time(), "paused: no more steps");
      assertFalse(h.window.play.isSelected());
    }
  }
}
