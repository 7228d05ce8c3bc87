package org.leversc.fiji.http;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.leversc.fiji.figure.Figure;
import org.leversc.fiji.render.CpuRenderer;

/**
 * States a renderer cannot draw are refused when they are set (400 or 422 naming the field), never
 * discovered at draw time: the image shown stays and the next capture still answers.
 */
class UndrawableStatesTest {

  @TempDir Path root;
  Figure figure;
  FigureServer server;
  int port;

  @BeforeEach
  void start() throws IOException {
    figure = new Figure(6, "undrawable", new CpuRenderer(2), 32, 24, msg -> {});
    ServerOptions o =
        ServerOptions.fromEnvironment()
            .withToken(null)
            .withOpenPolicy(new OpenPolicy(List.of(root), false));
    server = FigureServer.start(figure, 0, o);
    port = server.port();
    RawHttp.Response r =
        open(HostileStoresTest.store(root.resolve("good"), new int[] {4, 5, 6}, 9));
    assertEquals(200, r.status(), r.text());
  }

  @AfterEach
  void stop() {
    server.close();
    figure.close();
  }

  private RawHttp.Response open(Path p) throws IOException {
    return RawHttp.open(port, p.toString());
  }

  private void assertStillDrawn() throws IOException {
    assertEquals("[6,5,4]", ServerFixture.dimensions(port));
    RawHttp.Response cap = RawHttp.get(port, "/screenCap?width=32&height=24");
    assertEquals(200, cap.status(), cap.text());
  }

  @Test
  void moreChannelsThanTheRendererDrawsAreRefusedAtOpen() throws IOException {
    Path many = Files.createDirectories(root.resolve("many"));
    Files.writeString(
        many.resolve(".zarray"),
        "{\"zarr_format\": 2, \"shape\": [100000, 1, 1, 1], \"chunks\": [100000, 1, 1, 1],"
            + " \"dtype\": \"|u1\", \"compressor\": null, \"fill_value\": 0, \"order\": \"C\","
            + " \"filters\": null}");
    Files.write(many.resolve("0.0.0.0"), new byte[100000]);
    RawHttp.Response r = open(many);
    assertEquals(400, r.status(), r.text());
    assertTrue(r.text().contains("100000 channels"), r.text());
    assertStillDrawn();
  }

  @Test
  void aPlaneCenterNoFrameCanUseIsRefusedWhenSet() throws IOException {
    RawHttp.Response r =
        RawHttp.postJson(port, "/viewParams", "{\"planeCenter\": [1e308, 1e308, 1e308]}");
    assertEquals(400, r.status(), r.text());
    assertTrue(r.text().contains("planeCenter"), r.text());
    RawHttp.Response far =
        RawHttp.postJson(
            port, "/viewParams", "{\"planeCenter\": [1e7, -1e7, 1e7], \"clipMode\": 1}");
    assertEquals(200, far.status(), far.text());
    assertStillDrawn();
  }

  @Test
  void aChunkTruncatedWhileShownMakesPickAnswerTheCoarseValueNamingTheChunk() throws Exception {
    // Two levels: the coarsest (shown in core) is read at open, level 0 only when picked.
    Path p = root.resolve("pyramid");
    HostileStoresTest.store(p.resolve("0"), new int[] {4, 4, 4}, 9);
    HostileStoresTest.store(p.resolve("1"), new int[] {2, 2, 2}, 9);
    Files.writeString(
        p.resolve(".zattrs"),
        "{\"multiscales\": [{\"version\": \"0.4\", \"axes\": [\"z\", \"y\", \"x\"],"
            + " \"datasets\": [{\"path\": \"0\"}, {\"path\": \"1\"}]}]}");
    // Truncated before it is ever read (so no decoded copy of it is cached): the open reads level
    // 1 only, and the damage shows once level 0 is read.
    Files.write(p.resolve("0/0.0.0"), new byte[] {9, 9, 9});
    assertEquals(200, open(p).status());
    RawHttp.Response r = RawHttp.get(port, "/pick?x=16&y=12");
    assertEquals(200, r.status(), r.text());
    com.fasterxml.jackson.databind.JsonNode j = ServerFixture.json(r);
    assertTrue(j.get("inside").asBoolean(), r.text());
    assertEquals(9, j.get("raw").get(0).asDouble(), r.text());
    assertTrue(j.get("failed").asText().contains("0/0.0.0"), r.text());
    assertFalse(r.text().contains("Exception"), r.text());
  }

  /** A one-level uint8 array of a shape and chunks with no chunk written (all fill value). */
  private Path singleLevel(String shape, String chunks) throws IOException {
    Path s = Files.createDirectories(root.resolve("huge" + shape.hashCode()));
    Files.writeString(
        s.resolve(".zarray"),
        "{\"zarr_format\": 2, \"shape\": "
            + shape
            + ", \"chunks\": "
            + chunks
            + ", \"dtype\": \"|u1\", \"compressor\": null, \"fill_value\": 0,"
            + " \"order\": \"C\", \"filters\": null}");
    return s;
  }

  @Test
  void aSingleLevelWhosePreviewCannotFinishIsRefusedAtOnce() throws IOException {
    String[][] cases = {
      {"[65535, 65535, 65535]", "[64, 64, 64]"}, {"[20000000, 1, 1, 1, 1]", "[100000, 1, 1, 1, 1]"}
    };
    for (String[] c : cases) {
      long t0 = System.nanoTime();
      RawHttp.Response r = open(singleLevel(c[0], c[1]));
      long ms = (System.nanoTime() - t0) / 1_000_000;
      assertEquals(400, r.status(), c[0] + ": " + r.text());
      assertTrue(r.text().contains("time points") || r.text().contains("pyramid"), r.text());
      assertTrue(ms < 10_000, c[0] + " took " + ms + " ms");
    }
    assertStillDrawn();
  }

  @Test
  void aSingleLevel2048CubedOpensAtOnceItsPreviewFillingBehind() throws IOException {
    long t0 = System.nanoTime();
    RawHttp.Response r = open(singleLevel("[2048, 2048, 2048]", "[64, 64, 64]"));
    long ms = (System.nanoTime() - t0) / 1_000_000;
    assertEquals(200, r.status(), r.text());
    assertTrue(ms < 10_000, "took " + ms + " ms");
    RawHttp.Response info = RawHttp.get(port, "/info");
    assertEquals(200, info.status(), info.text());
    assertEquals(
        "[2048,2048,2048]", ServerFixture.json(info).get("image").get("Dimensions").toString());
    double filled = ServerFixture.json(info).get("image").get("PreviewFilled").asDouble();
    assertTrue(filled >= 0 && filled < 1, "the preview fills behind: " + filled);
    // 2³³ voxels to average: the preview is still filling, and the frames say so.
    RawHttp.Response done = RawHttp.get(port, "/drawComplete");
    assertEquals(200, done.status(), done.text());
    assertTrue(done.text().contains("false"), done.text());
    assertFalse(figure.multiResolution().previewFilled());
  }

  @Test
  void aScaleNoFrameCanUseIsRefusedAtOpen() throws IOException {
    for (String scale : new String[] {"4.9e-324", "1e-300", "1e300"}) {
      Path s = root.resolve("scale" + scale.replace('-', 'm'));
      HostileStoresTest.store(s.resolve("0"), new int[] {2, 2, 2}, 1);
      Files.writeString(
          s.resolve(".zattrs"),
          "{\"multiscales\": [{\"version\": \"0.4\", \"axes\": [\"z\", \"y\", \"x\"],"
              + " \"datasets\": [{\"path\": \"0\", \"coordinateTransformations\":"
              + " [{\"type\": \"scale\", \"scale\": ["
              + scale
              + ", 1, 1]}]}]}]}");
      RawHttp.Response r = open(s);
      assertEquals(422, r.status(), scale + ": " + r.text());
      assertTrue(r.text().contains("voxel size"), r.text());
    }
    assertStillDrawn();
  }
}
