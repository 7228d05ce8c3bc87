package org.leversc.fiji.http;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import java.util.concurrent.atomic.AtomicReference;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.leversc.fiji.figure.Figure;
import org.leversc.fiji.figure.MultiResolutionShower;
import org.leversc.fiji.params.FigureState;
import org.leversc.fiji.render.CpuRenderer;
import org.leversc.fiji.volume.Volume;
import org.leversc.fiji.volume.multires.CacheBudgets;
import org.leversc.fiji.volume.multires.FakePyramid;
import org.leversc.fiji.volume.multires.MultiResolutionSource;

/** {@code POST /open} (SPEC §2a, §6) with a fake source and a fake way of showing it. */
class OpenRouteTest {

  @TempDir Path tmp;

  private Figure figure;
  private FigureServer server;
  private final AtomicReference<FakePyramid> opened = new AtomicReference<>();

  /** Opens directories named *.zarr as a 3-level fake; anything else is unreadable. */
  private MultiResolutionSource open(String location) throws IOException {
    if (!location.endsWith(".zarr")) {
      throw new IOException("no .zattrs with multiscales in " + location);
    }
    FakePyramid p = new FakePyramid(Path.of(location).getFileName().toString(), 40, 24, 12, 3);
    opened.set(p);
    return p;
  }

  /** Shows the source as every entry point does, with small caches. */
  private static Volume showCoarsest(Figure f, MultiResolutionSource s, FigureState.ImageLink l) {
    return MultiResolutionShower.standard(new CacheBudgets(8L << 20, 8L << 20)).show(f, s, l);
  }

  private int start(OpenPolicy policy, MultiResolutionShower shower) {
    figure = new Figure(7, "test figure", new CpuRenderer(2), 64, 48, msg -> {});
    ServerOptions o = ServerOptions.fromEnvironment().withToken(null).withOpenPolicy(policy);
    server = FigureServer.start(figure, 0, o, shower, this::open);
    return server.port();
  }

  @AfterEach
  void stop() {
    if (server != null) {
      server.close();
      figure.close();
    }
  }

  private static String body(Path p) {
    return "{\"path\": " + new com.fasterxml.jackson.databind.node.TextNode(p.toString()) + "}";
  }

  private JsonNode info(int port) throws IOException {
    return ServerFixture.json(RawHttp.get(port, "/info")).get("image");
  }

  private static void upload(int port) throws IOException {
    // The captured two-channel request: a 9×7×5 image to be kept through refusals.
    Path dir = ServerFixture.LBIN.resolve("two");
    JsonNode h = org.leversc.fiji.params.ParamsJson.parse(dir.resolve("loadfig.headers.json"));
    RawHttp.Response r =
        RawHttp.post(
            port,
            "/loadfig",
            h.get("Content-Type").asText(),
            Files.readAllBytes(dir.resolve("loadfig.body")));
    assertEquals(200, r.status(), r.text());
  }

  @Test
  void withoutRootsOpenIsRefusedAndTheImageStays() throws Exception {
    int port = start(OpenPolicy.NONE, OpenRouteTest::showCoarsest);
    upload(port);
    Path img = Files.createDirectories(tmp.resolve("img.zarr"));
    RawHttp.Response r = RawHttp.postJson(port, "/open", body(img));
    assertEquals(403, r.status(), r.text());
    assertTrue(ServerFixture.json(r).get("error").asText().contains("--open-roots"));
    assertEquals("[9,7,5]", info(port).get("Dimensions").toString());
    assertEquals(null, opened.get(), "nothing was opened");
  }

  @Test
  void anAllowedPathShowsTheSourceAndAnswersItsInfoWithItsLevels() throws Exception {
    int port = start(new OpenPolicy(List.of(tmp), false), OpenRouteTest::showCoarsest);
    Path img = Files.createDirectories(tmp.resolve("img.zarr"));
    RawHttp.Response r = RawHttp.postJson(port, "/open", body(img));
    assertEquals(200, r.status(), r.text());
    JsonNode answered = ServerFixture.json(r);
    assertEquals("[[40,24,12],[20,12,6],[10,6,3]]", answered.get("ResolutionLevels").toString());
    assertEquals(1, answered.get("NumberOfChannels").asInt());
    assertEquals(answered, info(port), "the answer is the new /info image");
    assertEquals("img.zarr", figure.state().link().title());
    assertFalse(opened.get().closed(), "the figure keeps the source it shows");
    // Where the path goes through a link into the root, the real path is what is opened.
    Path link = Files.createSymbolicLink(tmp.resolve("again.zarr"), img);
    assertEquals(200, RawHttp.postJson(port, "/open", body(link)).status());
  }

  @Test
  void anUnreadableSourceIsRefusedWithItsReasonAndTheImageStays() throws Exception {
    int port = start(new OpenPolicy(List.of(tmp), false), OpenRouteTest::showCoarsest);
    upload(port);
    Path notZarr = Files.createDirectories(tmp.resolve("plain"));
    RawHttp.Response r = RawHttp.postJson(port, "/open", body(notZarr));
    assertEquals(422, r.status(), r.text());
    assertTrue(ServerFixture.json(r).get("error").asText().contains("multiscales"), r.text());
    assertEquals("[9,7,5]", info(port).get("Dimensions").toString());
    r = RawHttp.postJson(port, "/open", body(tmp.resolve("missing.zarr")));
    assertEquals(404, r.status(), r.text());
    assertEquals("[9,7,5]", info(port).get("Dimensions").toString());
  }

  @Test
  void whereFiguresCannotShowSourcesTheSourceIsClosedAndTheImageStays() throws Exception {
    int port =
        start(
            new OpenPolicy(List.of(tmp), false),
            MultiResolutionShower.standard(
                org.leversc.fiji.volume.multires.CacheBudgets.defaults()));
    upload(port);
    Path img = Files.createDirectories(tmp.resolve("img.zarr"));
    RawHttp.Response r = RawHttp.postJson(port, "/open", body(img));
    if (r.status() == 200) {
      return; // figures show multiresolution images: nothing to refuse
    }
    assertEquals(501, r.status(), r.text());
    assertTrue(opened.get().closed(), "a source nobody shows is closed");
    assertEquals("[9,7,5]", info(port).get("Dimensions").toString());
  }

  @Test
  void badBodiesAreRefusedAsJsonBodiesAre() throws Exception {
    int port = start(new OpenPolicy(List.of(tmp), true), OpenRouteTest::showCoarsest);
    for (String bad : new String[] {"{}", "{\"path\": 3}", "[\"/x\"]", "\"/x\"", "{\"path\":"}) {
      RawHttp.Response r = RawHttp.postJson(port, "/open", bad);
      assertEquals(400, r.status(), bad + ": " + r.text());
    }
    assertEquals(400, RawHttp.postJson(port, "/open", "{\"path\": \"rel.zarr\"}").status());
    assertEquals(
        400, RawHttp.postJson(port, "/open", "{\"path\": \"ftp://example.org/a\"}").status());
    RawHttp.Response big =
        RawHttp.request(
            port,
            "POST",
            "/open",
            Map.of("Content-Type", "application/json", "Content-Length", "999999999"),
            new byte[0]);
    assertEquals(413, big.status(), big.text());
    assertEquals(405, RawHttp.get(port, "/open").status());
  }

  @Test
  void inCoreImagesHaveOneLevel() throws Exception {
    int port = start(OpenPolicy.NONE, OpenRouteTest::showCoarsest);
    upload(port);
    assertEquals("[[9,7,5]]", info(port).get("ResolutionLevels").toString());
    assertEquals(
        400, RawHttp.postJson(port, "/viewParams", "{\"level\": 1}").status(), "one level only");
    assertEquals(200, RawHttp.postJson(port, "/viewParams", "{\"level\": 0}").status());
  }
}
