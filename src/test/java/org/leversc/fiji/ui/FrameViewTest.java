package org.leversc.fiji.ui;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;

import java.awt.Dimension;
import java.awt.GraphicsEnvironment;
import java.awt.Point;
import java.awt.Rectangle;
import java.awt.Robot;
import java.awt.image.BufferedImage;
import java.util.concurrent.TimeUnit;
import javax.swing.JFrame;
import javax.swing.SwingUtilities;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;
import org.leversc.fiji.Awaiting;
import org.leversc.fiji.figure.Figure;
import org.leversc.fiji.math.Mat3;
import org.leversc.fiji.params.UiElement;
import org.leversc.fiji.render.Frame;
import org.leversc.fiji.render.gl.GlRenderer;
import org.leversc.fiji.volume.SampleSpheroid;

/** The window shows the figure's own GL frames: the frame captured is the frame on screen. */
class FrameViewTest {

  /** What the screen shows at {@code at}, the size of {@code like}. */
  private static Frame screenAt(Robot robot, Point at, Frame like) {
    BufferedImage screen =
        robot.createScreenCapture(new Rectangle(at.x, at.y, like.width(), like.height()));
    int[] rgb = screen.getRGB(0, 0, like.width(), like.height(), null, 0, like.width());
    for (int i = 0; i < rgb.length; i++) {
      rgb[i] &= 0xffffff;
    }
    return new Frame(like.width(), like.height(), rgb);
  }

  @Test
  void theScreenShowsExactlyTheFigureFrameAndPreviewsAreCoarserCopies() throws Exception {
    if (GraphicsEnvironment.isHeadless()) {
      if (Boolean.getBoolean("leversc.requireGL")) {
        fail("a display is required for the window tests");
      }
      Assumptions.abort("no display");
    }
    Figure figure = new Figure(6, "view test", new GlRenderer(), 96, 72, m -> {});
    figure.show(new SampleSpheroid(40, 40, 20));
    // Previews are compared to full frames: no overlay text, which does not scale.
    figure
        .model()
        .update(
            s ->
                s.withUi(
                    s.ui().withShown(UiElement.SCALE_BAR, false).withShown(UiElement.AXES, false)));
    // The plane grid's lines are a pixel wide at any resolution: left out of the comparison.
    figure.model().update(s -> s.withUi(s.ui().withShown(UiElement.PLANE_GRID, false)));
    figure
        .model()
        .updateView(
            v -> v.withWorldRot(Mat3.rotation(1, 1, 0, Math.toRadians(30)).toColumnMajor4x4()));
    RenderArea[] area = new RenderArea[1];
    JFrame[] window = new JFrame[1];
    SwingUtilities.invokeAndWait(
        () -> {
          area[0] = new RenderArea(figure, p -> {});
          area[0].setPreferredSize(new Dimension(96, 72));
          window[0] = new JFrame("view test");
          window[0].add(area[0]);
          window[0].pack();
          window[0].setVisible(true);
        });
    try {
      FrameView view = area[0].surface();
      Frame painted = view.nextPaintedFrame().get(30, TimeUnit.SECONDS);
      assertEquals(figure.viewWidth(), painted.width());
      assertTrue(painted.countDifferentFrom(0) > 500, "the spheroid is drawn");
      // The capture a script asks for is the very frame shown.
      assertArrayEquals(painted.rgb(), figure.capture().rgb());
      Point[] at = new Point[1];
      SwingUtilities.invokeAndWait(() -> at[0] = view.getLocationOnScreen());
      Robot robot = new Robot();
      double[] ds = new double[1];
      // The X server shows what was painted in its own time.
      Awaiting.until(
          "the screen shows the painted frame",
          () -> (ds[0] = screenAt(robot, at[0], painted).difference(painted)[0]) < 1,
          () -> "on screen vs drawn: mean " + ds[0]);
      // While the user drags: half-resolution frames, scaled up, the same picture.
      Frame[] preview = new Frame[1];
      java.util.concurrent.CountDownLatch got = new java.util.concurrent.CountDownLatch(1);
      figure.addFrameListener(
          (f, v, coarse) -> {
            if (coarse) {
              preview[0] = f;
              got.countDown();
            }
          });
      figure.setPreviewScale(0.5);
      figure.model().updateView(v -> v.withZoom(0.05));
      assertTrue(got.await(30, TimeUnit.SECONDS), "a preview frame is drawn");
      assertEquals(48, preview[0].width());
      assertEquals(36, preview[0].height());
      assertFalse(figure.drawComplete(), "a preview is not the finished frame");
      figure.setPreviewScale(1);
      Frame refined = view.nextPaintedFrame().get(30, TimeUnit.SECONDS);
      assertEquals(96, refined.width());
      assertTrue(figure.drawComplete(1000), "the refined frame is the finished one");
      BufferedImage up = new BufferedImage(96, 72, BufferedImage.TYPE_INT_RGB);
      java.awt.Graphics2D g = up.createGraphics();
      g.setRenderingHint(
          java.awt.RenderingHints.KEY_INTERPOLATION,
          java.awt.RenderingHints.VALUE_INTERPOLATION_BILINEAR);
      g.drawImage(preview[0].toImage(), 0, 0, 96, 72, null); // as the view paints it
      g.dispose();
      int[] upPx = up.getRGB(0, 0, 96, 72, null, 0, 96);
      for (int i = 0; i < upPx.length; i++) {
        upPx[i] &= 0xffffff;
      }
      double[] dc = new Frame(96, 72, upPx).difference(refined);
      assertTrue(dc[0] > 0 && dc[0] < 6, "half resolution: mean difference " + dc[0]);
      // A new background shows on the next frame.
      figure.model().updateView(v -> v.withBgColor(new double[] {0, 0, 1}));
      assertEquals(0x0000ff, view.nextPaintedFrame().get(30, TimeUnit.SECONDS).pixel(0, 0));
    } finally {
      SwingUtilities.invokeAndWait(
          () -> {
            area[0].dispose();
            window[0].dispose();
          });
      figure.close();
    }
  }
}
