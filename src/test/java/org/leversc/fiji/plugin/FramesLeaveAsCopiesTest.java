package org.leversc.fiji.plugin;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;

import ij.IJ;
import ij.ImagePlus;
import ij.WindowManager;
import java.net.URI;
import java.net.http.HttpClient;
import java.net.http.HttpRequest;
import java.net.http.HttpResponse;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.scijava.Context;

/** Every frame that leaves a figure is the receiver's own: drawing on it changes nothing shown. */
class FramesLeaveAsCopiesTest {

  private Context context;
  private LeverscFigure figure;

  @BeforeEach
  void start() {
    System.setProperty(DefaultLeverscService.HEADLESS_PROPERTY, "true");
    context = new Context(LeverscService.class);
    ImagePlus imp = IJ.createImage("copies", "8-bit ramp", 32, 24, 8);
    figure = context.service(LeverscService.class).show(imp);
    figure.setViewParams("{\"zoom\": 0.3}");
  }

  @AfterEach
  void stop() {
    context.dispose();
    System.clearProperty(DefaultLeverscService.HEADLESS_PROPERTY);
  }

  private byte[] screenCapRaw() throws Exception {
    var r =
        HttpClient.newHttpClient()
            .send(
                HttpRequest.newBuilder(
                        URI.create("http://127.0.0.1:" + figure.port() + "/screenCap?format=rgb"))
                    .build(),
                HttpResponse.BodyHandlers.ofByteArray());
    assertEquals(200, r.statusCode());
    return r.body();
  }

  private static void paint(ImagePlus imp) {
    imp.getProcessor().setColor(java.awt.Color.GREEN);
    imp.getProcessor().fill();
  }

  @Test
  void drawingOnACapturedImageLeavesTheFigureAlone() throws Exception {
    int[] shown = figure.figure().capture().rgb();
    byte[] served = screenCapRaw();
    ImagePlus a = figure.capture();
    ImagePlus b = figure.capture();
    ImagePlus big = figure.capture(50, 40);
    int[] bigBefore = ((int[]) big.getProcessor().getPixels()).clone();
    paint(a);
    assertArrayEquals(shown, figure.figure().capture().rgb());
    assertArrayEquals(served, screenCapRaw());
    assertArrayEquals(shown, (int[]) b.getProcessor().getPixels(), "two captures share nothing");
    paint(big);
    assertArrayEquals(bigBefore, (int[]) figure.capture(50, 40).getProcessor().getPixels());
  }

  @Test
  void drawingOnAStackSliceAddedByAMacroLeavesTheFigureAndTheOtherSlicesAlone() throws Exception {
    LeverscMacroFunctions ext =
        new LeverscMacroFunctions(context.service(LeverscService.class), figure.number());
    int[] shown = figure.figure().capture().rgb();
    try {
      assertEquals(null, ext.handleExtension("leverscAddFrame", new Object[] {"movie", 0d, 0d}));
      assertEquals(null, ext.handleExtension("leverscAddFrame", new Object[] {"movie", 0d, 0d}));
      ImagePlus stack = WindowManager.getImage("movie");
      assertNotNull(stack, LeverscMacroFunctions.takeLastError());
      assertEquals(2, stack.getStackSize());
      stack.setSlice(1);
      paint(stack);
      assertArrayEquals(shown, figure.figure().capture().rgb());
      assertArrayEquals(shown, (int[]) stack.getStack().getProcessor(2).getPixels());
    } finally {
      ImagePlus stack = WindowManager.getImage("movie");
      if (stack != null) {
        stack.changes = false;
        stack.close();
      }
    }
  }

  @Test
  void aMacroRendersTheWindowsKeyframesToAnAvi(
      @org.junit.jupiter.api.io.TempDir java.nio.file.Path dir) throws Exception {
    LeverscMacroFunctions ext =
        new LeverscMacroFunctions(context.service(LeverscService.class), figure.number());
    java.nio.file.Path json = dir.resolve("keys.json");
    java.nio.file.Files.writeString(
        json,
        "{\"fps\": 5, \"keyframes\": [{\"seconds\": 1, \"viewParams\": {\"zoom\": 0}},"
            + " {\"seconds\": 1, \"viewParams\": {\"zoom\": 0.5}}]}");
    java.nio.file.Path avi = dir.resolve("keys.avi");
    Object frames =
        ext.handleExtension(
            "leverscRenderKeyframes", new Object[] {json.toString(), avi.toString(), 40d, 30d});
    assertEquals("6", frames, LeverscMacroFunctions.takeLastError());
    ImagePlus back = ij.plugin.AVI_Reader.open(avi.toString(), false);
    assertEquals(6, back.getStackSize());
    assertEquals(40, back.getWidth());
    assertEquals(0.3, figure.figure().state().view().zoom(), 1e-12, "the view is restored");
    figure.setViewParams("{\"zoom\": 0.5}");
    int[] last = figure.figure().capture(40, 30).rgb();
    int[] read = ((int[]) back.getStack().getProcessor(6).getPixels()).clone();
    for (int i = 0; i < read.length; i++) {
      read[i] &= 0xffffff;
    }
    assertArrayEquals(last, read);
  }
}
