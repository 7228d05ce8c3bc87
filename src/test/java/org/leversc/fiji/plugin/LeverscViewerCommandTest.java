package org.leversc.fiji.plugin;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import ij.IJ;
import ij.ImagePlus;
import ij.WindowManager;
import java.net.URI;
import java.net.http.HttpClient;
import java.net.http.HttpRequest;
import java.net.http.HttpResponse;
import java.nio.file.Path;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.leversc.fiji.params.ParamsJson;
import org.scijava.Context;
import org.scijava.command.CommandInfo;
import org.scijava.command.CommandService;

/** The command as Fiji finds it: through a SciJava context, on the current image. */
class LeverscViewerCommandTest {

  private Context context;

  @BeforeEach
  void start() {
    System.setProperty(DefaultLeverscService.HEADLESS_PROPERTY, "true");
    context = new Context(CommandService.class, LeverscService.class);
  }

  @AfterEach
  void stop() {
    context.dispose();
    System.clearProperty(DefaultLeverscService.HEADLESS_PROPERTY);
  }

  private static ImagePlus hyperstack16() {
    // 3 channels, 6 slices, 4 time points of 16-bit data.
    ImagePlus imp = IJ.createImage("cells", "16-bit", 20, 16, 3, 6, 4);
    for (int i = 1; i <= imp.getStackSize(); i++) {
      var ip = imp.getStack().getProcessor(i);
      for (int p = 0; p < 20 * 16; p++) {
        ip.set(p, (p * 37 + i * 101) % 4000);
      }
    }
    return imp;
  }

  @Test
  void theCommandIsInThePluginsMenu() {
    CommandInfo info = context.service(CommandService.class).getCommand(LeverscViewerCommand.class);
    assertNotNull(info, "the context finds the command");
    assertEquals("Plugins > Leversc Viewer", info.getMenuPath().getMenuString());
  }

  @Test
  void itShowsTheCurrentHyperstackInAWorkingFigure() throws Exception {
    ImagePlus imp = hyperstack16();
    // As Fiji's ImageJ 1 layer does: the current image fills the command's image input.
    context.service(CommandService.class).run(LeverscViewerCommand.class, true, "image", imp).get();
    LeverscService lsc = context.service(LeverscService.class);
    assertEquals(1, lsc.figures().size());
    LeverscFigure f = lsc.figures().get(0);
    assertEquals(3, f.figure().volume().channels());
    assertEquals(4, f.figure().volume().frames());
    assertEquals(imp, f.source());
    HttpResponse<String> r =
        HttpClient.newHttpClient()
            .send(
                HttpRequest.newBuilder(URI.create("http://localhost:" + f.port() + "/info"))
                    .build(),
                HttpResponse.BodyHandlers.ofString());
    JsonNode img = ParamsJson.parse(r.body()).get("image");
    assertEquals("[20,16,6]", img.get("Dimensions").toString());
    assertEquals(4, img.get("NumberOfFrames").asInt());
    f.setViewParams("{\"time\": 3}");
    assertEquals(3, f.getViewParams().get("time"));
    ImagePlus frame = f.capture(40, 30);
    assertEquals(40, frame.getWidth());
    assertEquals(ImagePlus.COLOR_RGB, frame.getType());
  }

  @Test
  void withoutAnImageNothingOpens() throws Exception {
    WindowManager.setTempCurrentImage(null);
    context.service(CommandService.class).run(LeverscViewerCommand.class, true).get();
    assertTrue(context.service(LeverscService.class).figures().isEmpty());
  }

  @Test
  void scriptsSetParametersWithMapsAndReadThemBack() {
    LeverscService lsc = context.service(LeverscService.class);
    LeverscFigure f = lsc.show(hyperstack16());
    f.setRenderParams(java.util.List.of(java.util.Map.of("alpha", 0.5)));
    assertEquals(0.5, f.getRenderParams().get(0).get("alpha"));
    f.setViewParams(java.util.Map.of("renderMode", "mip"));
    assertEquals("mip", f.getViewParams().get("renderMode"));
    f.setUiParams(java.util.Map.of("sidebar", "none"));
    assertEquals("none", f.getUiParams().get("sidebar"));
    var e =
        org.junit.jupiter.api.Assertions.assertThrows(
            org.leversc.fiji.params.InvalidParameterException.class,
            () -> f.setViewParams(java.util.Map.of("zoom", 3)));
    assertEquals("viewParams.zoom", e.field());
  }

  @Test
  void savedParamsReproduceTheViewInAnotherFigure(@org.junit.jupiter.api.io.TempDir Path dir)
      throws Exception {
    LeverscService lsc = context.service(LeverscService.class);
    ImagePlus imp = hyperstack16();
    LeverscFigure a = lsc.show(imp);
    a.setViewParams(java.util.Map.of("zoom", 0.3, "clipMode", 1, "time", 2, "renderMode", "mip"));
    a.setRenderParams(java.util.List.of(java.util.Map.of("alpha", 0.4, "medium", 0.7)));
    String file = dir.resolve("view.json").toString();
    a.saveParams(file);
    LeverscFigure b = lsc.show(imp);
    b.loadParams(file);
    assertEquals(a.getViewParams(), b.getViewParams());
    assertEquals("mip", b.getViewParams().get("renderMode"));
    assertEquals(a.getRenderParams(), b.getRenderParams());
    assertTrue(
        java.util.Arrays.equals(
            (int[]) a.capture(32, 24).getProcessor().getPixels(),
            (int[]) b.capture(32, 24).getProcessor().getPixels()),
        "the same frame");
  }
}
