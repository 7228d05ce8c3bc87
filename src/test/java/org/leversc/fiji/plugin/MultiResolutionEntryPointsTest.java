package org.leversc.fiji.plugin;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import ij.IJ;
import ij.ImagePlus;
import java.net.URI;
import java.net.http.HttpClient;
import java.net.http.HttpRequest;
import java.net.http.HttpResponse;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import net.imglib2.img.array.ArrayImgs;
import net.imglib2.type.numeric.integer.UnsignedShortType;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.leversc.fiji.http.OpenPolicy;
import org.leversc.fiji.volume.multires.CacheBudgets;
import org.leversc.fiji.volume.multires.FakePyramid;
import org.scijava.Context;
import org.scijava.command.CommandService;
import org.scijava.prefs.PrefService;

/** The service's and commands' ways to multiresolution images (SPEC §2a, §7). */
class MultiResolutionEntryPointsTest {

  @TempDir Path tmp;

  private Context context;
  private LeverscService lsc;

  @BeforeEach
  void start() {
    SavedSettings.forget();
    System.setProperty(DefaultLeverscService.HEADLESS_PROPERTY, "true");
    context = new Context(CommandService.class, LeverscService.class);
    lsc = context.service(LeverscService.class);
  }

  @AfterEach
  void stop() {
    context.dispose();
    System.clearProperty(DefaultLeverscService.HEADLESS_PROPERTY);
    SavedSettings.forget();
  }

  @Test
  void theCommandsAreBesideTheViewerInThePluginsMenu() {
    CommandService cs = context.service(CommandService.class);
    assertEquals(
        "Plugins > Leversc Open OME-Zarr...",
        cs.getCommand(OpenOmeZarrCommand.class).getMenuPath().getMenuString());
    assertEquals(
        "Plugins > Leversc Cache Settings...",
        cs.getCommand(CacheSettingsCommand.class).getMenuPath().getMenuString());
  }

  @Test
  void aSourceThatCannotBeShownIsClosedAndLeavesNoFigure() {
    FakePyramid p = new FakePyramid("p", 64, 64, 16, 3);
    try {
      LeverscFigure f = lsc.show(p, 0);
      // Figures show multiresolution images: the source is theirs now, with its levels.
      assertEquals(3, org.leversc.fiji.params.ImageLevels.of(f.figure().state()).size());
      assertTrue(!p.closed(), "the figure keeps the source it shows");
    } catch (UnsupportedOperationException e) {
      assertTrue(p.closed(), "nobody shows it, so it is closed");
      assertEquals(List.of(), lsc.figures(), "the figure opened for it is closed again");
    }
  }

  @Test
  void openingWhatIsNoImageSaysWhyAndLeavesNoFigure() throws Exception {
    Path empty = Files.createDirectories(tmp.resolve("empty"));
    assertThrows(java.io.IOException.class, () -> lsc.open(empty.toString()));
    assertEquals(List.of(), lsc.figures());
  }

  @Test
  void imglib2LevelsAreCheckedBeforeAnythingIsRead() {
    var a = ArrayImgs.unsignedShorts(8, 8, 4);
    var b = ArrayImgs.unsignedShorts(4, 4, 2);
    List<net.imglib2.RandomAccessibleInterval<UnsignedShortType>> levels = List.of(a, b);
    IllegalArgumentException e =
        assertThrows(
            IllegalArgumentException.class,
            () -> lsc.show(levels, "XYZC", new double[] {1, 1, 1}, "t"));
    assertTrue(e.getMessage().contains("axes"), e.getMessage());
    e =
        assertThrows(
            IllegalArgumentException.class,
            () -> lsc.show(levels, "XYZ", new double[] {1, 0, 1}, "t"));
    assertTrue(e.getMessage().startsWith("voxelSize"), e.getMessage());
    e =
        assertThrows(
            IllegalArgumentException.class,
            () ->
                lsc.show(
                    List.<net.imglib2.RandomAccessibleInterval<UnsignedShortType>>of(),
                    "XYZ",
                    new double[] {1, 1, 1},
                    "t"));
    assertTrue(e.getMessage().startsWith("levels"), e.getMessage());
  }

  @Test
  void cacheSettingsSetTheBudgetsAndRefuseBadSizes() throws Exception {
    CommandService cs = context.service(CommandService.class);
    cs.run(CacheSettingsCommand.class, true, "gpu", "256m", "ram", "1g").get();
    assertEquals(new CacheBudgets(256L << 20, 1L << 30), lsc.cacheBudgets());
    cs.run(CacheSettingsCommand.class, true, "gpu", "lots", "ram", "2g").get();
    assertEquals(new CacheBudgets(256L << 20, 1L << 30), lsc.cacheBudgets(), "nothing changes");
    cs.run(CacheSettingsCommand.class, true, "ram", "512m").get();
    assertEquals(new CacheBudgets(256L << 20, 512L << 20), lsc.cacheBudgets(), "one at a time");
    assertEquals("256m", CacheSettings.format(256L << 20));
    assertEquals("3k", CacheSettings.format(3072));
    assertEquals("1000", CacheSettings.format(1000));
    assertEquals(
        new CacheBudgets(256L << 20, 512L << 20),
        CacheSettings.load(context.service(PrefService.class), m -> {}),
        "kept in the preferences");
  }

  @Test
  void theOpenCommandWithoutALocationOpensNothingHeadless() throws Exception {
    var m = context.service(CommandService.class).run(OpenOmeZarrCommand.class, true).get();
    assertNull(((OpenOmeZarrCommand) m.getDelegateObject()).shown());
    assertEquals(List.of(), lsc.figures());
  }

  @Test
  void theMacroFunctionOpensInTheMacrosFigureOrSaysWhyNot() throws Exception {
    ImagePlus imp = IJ.createImage("gray", "8-bit ramp", 16, 12, 4);
    LeverscFigure f = lsc.show(imp);
    LeverscMacroFunctions ext = new LeverscMacroFunctions(lsc, f.number());
    LeverscMacroFunctions.takeLastError();
    Path empty = Files.createDirectories(tmp.resolve("empty"));
    ext.handleExtension("leverscOpen", new Object[] {empty.toString()});
    String error = LeverscMacroFunctions.takeLastError();
    assertNotNull(error, "an image that cannot be opened stops the macro");
    assertTrue(error.startsWith("Ext.leverscOpen: "), error);
    assertEquals(imp, f.source(), "the image shown stays");
  }

  @Test
  void figuresServeOpenUnderTheServicesPolicy() throws Exception {
    Path root = Files.createDirectories(tmp.resolve("root"));
    Path notAnImage = Files.createDirectories(root.resolve("plain"));
    ImagePlus imp = IJ.createImage("gray", "8-bit ramp", 16, 12, 4);
    LeverscFigure before = lsc.show(imp);
    assertEquals(403, post(before.port(), notAnImage).statusCode(), "no roots: nothing opens");
    lsc.setOpenPolicy(new OpenPolicy(List.of(root), false));
    LeverscFigure after = lsc.show(imp);
    HttpResponse<String> r = post(after.port(), notAnImage);
    assertEquals(422, r.statusCode(), r.body()); // allowed, but no multiresolution image there
    assertEquals(403, post(after.port(), tmp).statusCode(), r.body());
    assertNotNull(after.figure().volume(), "the image shown stays");
  }

  private static HttpResponse<String> post(int port, Path p) throws Exception {
    String body =
        "{\"path\": " + new com.fasterxml.jackson.databind.node.TextNode(p.toString()) + "}";
    return HttpClient.newHttpClient()
        .send(
            HttpRequest.newBuilder(URI.create("http://127.0.0.1:" + port + "/open"))
                .POST(HttpRequest.BodyPublishers.ofString(body))
                .build(),
            HttpResponse.BodyHandlers.ofString());
  }
}
