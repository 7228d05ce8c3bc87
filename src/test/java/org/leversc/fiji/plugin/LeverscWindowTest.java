package org.leversc.fiji.plugin;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;

import ij.IJ;
import ij.ImagePlus;
import ij.gui.PointRoi;
import java.awt.GraphicsEnvironment;
import java.awt.event.InputEvent;
import java.awt.event.MouseEvent;
import javax.swing.SwingUtilities;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.leversc.fiji.figure.PickResult;
import org.scijava.Context;

/** A figure with its window: clicking a voxel moves the source image there. */
class LeverscWindowTest {

  private Context context;

  @BeforeEach
  void start() {
    if (GraphicsEnvironment.isHeadless()) {
      if (Boolean.getBoolean("leversc.requireGL")) {
        fail("a display is required for the window tests");
      }
      Assumptions.abort("no display");
    }
    context = new Context(LeverscService.class);
  }

  @AfterEach
  void stop() {
    if (context != null) {
      context.dispose();
    }
  }

  @Test
  void clickingAVoxelMovesTheImageToItsSliceAndMarksIt() throws Exception {
    ImagePlus imp = IJ.createImage("stack", "8-bit ramp", 40, 30, 12);
    LeverscService lsc = context.service(LeverscService.class);
    LeverscFigure f = lsc.show(imp);
    assertNotNull(f.window(), "a window opens where there is a display");
    assertTrue(f.window().getTitle().contains("stack"), f.window().getTitle());
    f.setViewParams("{\"zoom\": 0.4, \"planeCenter\": [19.5, 14.5, 8]}");
    var surface = f.window().renderArea().surface();
    int x = surface.getWidth() / 2;
    int y = surface.getHeight() / 2;
    SwingUtilities.invokeAndWait(
        () -> {
          surface.dispatchEvent(
              new MouseEvent(
                  surface,
                  MouseEvent.MOUSE_PRESSED,
                  0,
                  InputEvent.BUTTON1_DOWN_MASK,
                  x,
                  y,
                  1,
                  false,
                  MouseEvent.BUTTON1));
          surface.dispatchEvent(
              new MouseEvent(
                  surface, MouseEvent.MOUSE_RELEASED, 0, 0, x, y, 1, false, MouseEvent.BUTTON1));
        });
    PickResult p = f.figure().pick(x, y);
    assertEquals(8, p.voxel()[2]);
    assertEquals(9, imp.getZ(), "moved to slice z + 1");
    assertTrue(imp.getRoi() instanceof PointRoi);
    var bounds = imp.getRoi().getBounds();
    assertEquals(p.voxel()[0], bounds.x);
    assertEquals(p.voxel()[1], bounds.y);
    // Closing the window closes the figure.
    SwingUtilities.invokeAndWait(
        () ->
            f.window()
                .dispatchEvent(
                    new java.awt.event.WindowEvent(
                        f.window(), java.awt.event.WindowEvent.WINDOW_CLOSING)));
    long deadline = System.currentTimeMillis() + 10_000;
    while (!f.figure().isClosed() && System.currentTimeMillis() < deadline) {
      Thread.sleep(20);
    }
    assertEquals(null, lsc.figure(f.number()));
    assertTrue(f.figure().isClosed());
  }

  @Test
  void closingTheImageClosesItsFigureAndFreesThePort() throws Exception {
    LeverscService lsc = context.service(LeverscService.class);
    ImagePlus imp = IJ.createImage("closing", "8-bit ramp", 20, 20, 4);
    imp.show();
    LeverscFigure f = lsc.show(imp);
    int port = f.port();
    imp.close();
    long deadline = System.currentTimeMillis() + 10_000;
    while (!f.figure().isClosed() && System.currentTimeMillis() < deadline) {
      Thread.sleep(20);
    }
    assertEquals(null, lsc.figure(f.number()));
    assertTrue(f.figure().isClosed());
    // The figure number and its port can be used again at once.
    ImagePlus other = IJ.createImage("again", "8-bit ramp", 20, 20, 4);
    LeverscFigure again = lsc.show(other, f.number());
    assertEquals(port, again.port());
    lsc.close(again.number());
  }
}
