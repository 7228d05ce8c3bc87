package org.leversc.fiji.plugin;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import ij.IJ;
import ij.ImagePlus;
import java.net.URI;
import java.net.http.HttpClient;
import java.net.http.HttpRequest;
import java.net.http.HttpResponse;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.leversc.fiji.http.OpenPolicy;
import org.scijava.Context;
import org.scijava.command.CommandService;
import org.scijava.prefs.PrefService;

/**
 * Fiji figures take what {@code POST /open} may open from Leversc's settings (default: the user's
 * home, no URLs), as Fiji has no {@code --open-roots}; Plugins › Leversc Open Settings… sets them.
 */
class OpenSettingsTest {

  @TempDir Path tmp;

  private String home;
  private Context context;

  @BeforeEach
  void start() {
    home = System.getProperty("user.home");
    SavedSettings.forget();
    System.setProperty(DefaultLeverscService.HEADLESS_PROPERTY, "true");
  }

  @AfterEach
  void stop() {
    if (context != null) {
      context.dispose();
    }
    System.clearProperty(DefaultLeverscService.HEADLESS_PROPERTY);
    System.setProperty("user.home", home);
    SavedSettings.forget();
  }

  private PrefService prefs() {
    return context.service(PrefService.class);
  }

  private LeverscService service() {
    context = new Context(CommandService.class, LeverscService.class);
    return context.service(LeverscService.class);
  }

  @Test
  void aFijiFigureOpensUnderTheUsersHomeByDefaultAndNoUrls() throws Exception {
    Path myHome = Files.createDirectories(tmp.resolve("home"));
    Path inside = Files.createDirectories(myHome.resolve("data/plain"));
    System.setProperty("user.home", myHome.toString());
    LeverscService lsc = service();
    assertEquals(new OpenPolicy(List.of(myHome), false), lsc.openPolicy());
    LeverscFigure f = lsc.show(IJ.createImage("gray", "8-bit ramp", 16, 12, 4));
    HttpResponse<String> r = post(f.port(), inside.toString());
    assertEquals(422, r.statusCode(), r.body()); // allowed; no multiresolution image there
    HttpResponse<String> outside = post(f.port(), tmp.toString());
    assertEquals(403, outside.statusCode(), outside.body());
    HttpResponse<String> url = post(f.port(), "http://127.0.0.1:9/x.zarr");
    assertEquals(403, url.statusCode(), url.body());
    assertTrue(url.body().contains("Leversc Open Settings"), url.body());
  }

  @Test
  void theSettingsCommandSetsRootsAndUrlsForNewFiguresAndKeepsThem() throws Exception {
    Path a = Files.createDirectories(tmp.resolve("a"));
    Path b = Files.createDirectories(tmp.resolve("b"));
    LeverscService lsc = service();
    CommandService cs = context.service(CommandService.class);
    cs.run(OpenSettingsCommand.class, true, "roots", a + "," + b, "urls", "true").get();
    OpenPolicy set = new OpenPolicy(List.of(a, b), true);
    assertEquals(set, lsc.openPolicy());
    assertEquals(set, OpenSettings.load(prefs(), m -> {}), "kept in the preferences");
    ImagePlus imp = IJ.createImage("gray", "8-bit ramp", 16, 12, 4);
    LeverscFigure f = lsc.show(imp);
    HttpResponse<String> r = post(f.port(), Files.createDirectories(b.resolve("x")).toString());
    assertEquals(422, r.statusCode(), r.body());
    // a bad value changes nothing and says which
    cs.run(OpenSettingsCommand.class, true, "roots", tmp.resolve("missing").toString()).get();
    assertEquals(set, lsc.openPolicy());
    cs.run(OpenSettingsCommand.class, true, "urls", "maybe").get();
    assertEquals(set, lsc.openPolicy());
    // one at a time; empty roots open no paths
    cs.run(OpenSettingsCommand.class, true, "roots", "").get();
    assertEquals(new OpenPolicy(List.of(), true), lsc.openPolicy());
    LeverscFigure none = lsc.show(imp);
    HttpResponse<String> refused = post(none.port(), a.toString());
    assertEquals(403, refused.statusCode());
    assertTrue(refused.body().contains("Leversc Open Settings"), refused.body());
  }

  @Test
  void aSavedRootThatIsGoneIsLeftOutWithAWarning() throws Exception {
    Path kept = Files.createDirectories(tmp.resolve("kept"));
    Path gone = Files.createDirectories(tmp.resolve("gone"));
    service();
    OpenSettings.save(prefs(), new OpenPolicy(List.of(kept, gone), false));
    Files.delete(gone);
    List<String> warnings = new ArrayList<>();
    OpenPolicy p = OpenSettings.load(prefs(), warnings::add);
    assertEquals(List.of(kept), p.roots());
    assertFalse(p.urls());
    assertEquals(1, warnings.size(), warnings.toString());
    assertTrue(warnings.get(0).contains(gone.toString()), warnings.get(0));
  }

  @Test
  void theCommandIsBesideTheOthersInThePluginsMenu() {
    service();
    assertEquals(
        "Plugins > Leversc Open Settings...",
        context
            .service(CommandService.class)
            .getCommand(OpenSettingsCommand.class)
            .getMenuPath()
            .getMenuString());
  }

  private static HttpResponse<String> post(int port, String location) throws Exception {
    String body = "{\"path\": " + new com.fasterxml.jackson.databind.node.TextNode(location) + "}";
    return HttpClient.newHttpClient()
        .send(
            HttpRequest.newBuilder(URI.create("http://127.0.0.1:" + port + "/open"))
                .POST(HttpRequest.BodyPublishers.ofString(body))
                .build(),
            HttpResponse.BodyHandlers.ofString());
  }
}
