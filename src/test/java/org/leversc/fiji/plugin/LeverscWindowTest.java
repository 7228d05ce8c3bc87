package org.leversc.fiji.plugin;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;

import ij.IJ;
import ij.ImagePlus;
import ij.gui.PointRoi;
import java.awt.GraphicsEnvironment;
import java.awt.event.InputEvent;
import java.awt.event.MouseEvent;
import java.util.concurrent.TimeUnit;
import javax.swing.SwingUtilities;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.leversc.fiji.Awaiting;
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
  void theWindowOpensBesideTheSourceImagesWindowNotAtTheOrigin() throws Exception {
    ImagePlus imp = IJ.createImage("placed", "8-bit ramp", 60, 40, 4);
    imp.show();
    try {
      Awaiting.until(
          "the source image's window shows",
          () -> imp.getWindow() != null && imp.getWindow().isShowing());
      java.awt.Window source = imp.getWindow();
      SwingUtilities.invokeAndWait(() -> source.setLocation(0, 100)); // room to its right
      // The X server moves and maps windows in its own time.
      Awaiting.until("the source window is moved", () -> boundsOf(source).y == 100);
      java.awt.Rectangle src = boundsOf(source);
      LeverscFigure f = context.service(LeverscService.class).show(imp);
      java.awt.Rectangle[] w = new java.awt.Rectangle[1];
      Awaiting.until(
          "the figure's window is mapped right of the source",
          () -> (w[0] = boundsOf(f.window())).x >= src.x + src.width,
          () -> w[0] + " beside " + src);
      assertFalse(w[0].intersects(src), w[0] + " over " + src);
      assertTrue(w[0].x >= src.x + src.width, w[0] + " right of " + src);
      assertEquals(src.y, w[0].y, "level with it");
    } finally {
      imp.changes = false;
      imp.close();
    }
  }

  @Test
  void theMovieButtonOpensTheMoviePanel() throws Exception {
    LeverscFigure f =
        context.service(LeverscService.class).show(IJ.createImage("m", "8-bit ramp", 20, 20, 4));
    SwingUtilities.invokeAndWait(
        () -> {
          for (java.awt.Component c : f.window().toolbar().getComponents()) {
            if ("movie".equals(c.getName())) {
              ((javax.swing.AbstractButton) c).doClick();
            }
          }
        });
    SwingUtilities.invokeAndWait(() -> {});
    assertTrue(f.window().moviePanel().isShowing(), "the panel is on screen");
    assertNotNull(SwingUtilities.getWindowAncestor(f.window().moviePanel()));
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
    clickCentre(f);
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
    Awaiting.until("the figure closes", () -> f.figure().isClosed());
    assertEquals(null, lsc.figure(f.number()));
  }

  @Test
  void closingTheImageClosesItsFigureAndFreesThePort() throws Exception {
    LeverscService lsc = context.service(LeverscService.class);
    ImagePlus imp = IJ.createImage("closing", "8-bit ramp", 20, 20, 4);
    imp.show();
    LeverscFigure f = lsc.show(imp);
    int port = f.port();
    imp.close();
    Awaiting.until("the figure closes", () -> f.figure().isClosed());
    assertEquals(null, lsc.figure(f.number()));
    // The figure number and its port can be used again at once.
    ImagePlus other = IJ.createImage("again", "8-bit ramp", 20, 20, 4);
    LeverscFigure again = lsc.show(other, f.number());
    assertEquals(port, again.port());
    lsc.close(again.number());
  }

  /** A window's bounds, read on the event thread. */
  private static java.awt.Rectangle boundsOf(java.awt.Window w) {
    java.awt.Rectangle[] b = new java.awt.Rectangle[1];
    try {
      SwingUtilities.invokeAndWait(() -> b[0] = w.getBounds());
    } catch (InterruptedException | java.lang.reflect.InvocationTargetException e) {
      throw new IllegalStateException(e);
    }
    return b[0];
  }

  /** Clicks the middle of the render area, as a user does. */
  private static void clickCentre(LeverscFigure f) throws Exception {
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
  }

  @Test
  void aScriptsUploadDetachesTheWindowFromItsImagePlus() throws Exception {
    ImagePlus imp = IJ.createImage("fiji stack", "8-bit ramp", 40, 30, 12);
    LeverscService lsc = context.service(LeverscService.class);
    LeverscFigure f = lsc.show(imp);
    assertTrue(f.window().getTitle().contains("fiji stack"), f.window().getTitle());
    assertEquals(imp, f.source());
    // A script (e.g. the Python client) shows its own array in the same figure.
    int[] dims = {16, 12, 6};
    byte[] body =
        org.leversc.fiji.http.Multipart.loadfig(
            dims, java.util.List.of(new byte[16 * 12 * 6]), new double[] {1, 1, 1});
    var r =
        java.net.http.HttpClient.newHttpClient()
            .send(
                java.net.http.HttpRequest.newBuilder(
                        java.net.URI.create("http://127.0.0.1:" + f.port() + "/loadfig"))
                    .header("Content-Type", org.leversc.fiji.http.Multipart.CONTENT_TYPE)
                    .POST(java.net.http.HttpRequest.BodyPublishers.ofByteArray(body))
                    .build(),
                java.net.http.HttpResponse.BodyHandlers.ofString());
    assertEquals(200, r.statusCode(), r.body());
    assertEquals(null, f.source(), "the window no longer follows the ImagePlus");
    flushEvents();
    assertFalse(f.window().getTitle().contains("fiji stack"), f.window().getTitle());
    imp.setPosition(1, 3, 1);
    imp.deleteRoi();
    f.setViewParams("{\"zoom\": 0.4}");
    clickCentre(f);
    assertEquals(3, imp.getZ(), "a click no longer moves the unrelated image");
    assertNull(imp.getRoi(), "nor marks it");
  }

  @Test
  void drawingOnASnapshotLeavesTheWindowAndScreenCapAlone() throws Exception {
    ImagePlus imp = IJ.createImage("snap", "8-bit ramp", 40, 30, 12);
    LeverscFigure f = context.service(LeverscService.class).show(imp);
    org.leversc.fiji.render.Frame painted =
        f.window().renderArea().surface().nextPaintedFrame().get(60, TimeUnit.SECONDS);
    int[] before = painted.rgb().clone();
    ImagePlus shot = f.capture();
    shot.getProcessor().setColor(java.awt.Color.MAGENTA);
    shot.getProcessor().fill();
    assertArrayEquals(before, painted.rgb(), "the frame on screen is not the script's image");
    assertArrayEquals(before, f.figure().capture().rgb(), "nor what /screenCap serves");
  }

  private static void flushEvents() throws Exception {
    SwingUtilities.invokeAndWait(() -> {});
    SwingUtilities.invokeAndWait(() -> {});
  }
}
