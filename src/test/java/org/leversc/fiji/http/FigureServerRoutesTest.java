package org.leversc.fiji.http;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import java.awt.image.BufferedImage;
import java.io.ByteArrayInputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.leversc.fiji.Awaiting;
import org.leversc.fiji.volume.Volume;

class FigureServerRoutesTest {

  private ServerFixture f;

  @BeforeEach
  void start() {
    f = new ServerFixture();
  }

  @AfterEach
  void stop() {
    f.close();
  }

  @Test
  void infoDescribesAnEmptyFigureThenTheImage() throws Exception {
    JsonNode info = ServerFixture.json(RawHttp.get(f.port, "/info"));
    assertEquals("Leversc Viewer for Fiji", info.get("name").asText());
    assertEquals(7, info.get("figure").asInt());
    assertEquals("test figure", info.get("title").asText());
    assertEquals(f.port, info.get("port").asInt());
    assertEquals("cpu", info.get("renderer").asText());
    assertTrue(info.get("image").isNull());
    assertEquals(200, f.postFixture("two").status());
    JsonNode img = ServerFixture.json(RawHttp.get(f.port, "/info")).get("image");
    assertEquals("[9,7,5]", img.get("Dimensions").toString());
    assertEquals(2, img.get("NumberOfChannels").asInt());
    assertEquals("[\"ramp\",\"noise\"]", img.get("ChannelNames").toString());
    assertEquals("[0.5,0.5,2.0]", img.get("PixelPhysicalSize").toString());
    assertEquals(1, img.get("NumberOfFrames").asInt());
  }

  @Test
  void capturedClientRequestsDecodeByteForByte() throws Exception {
    for (String folder : List.of("two", "gray")) {
      RawHttp.Response r = f.postFixture(folder);
      assertEquals(200, r.status(), r.text());
      Path dir = ServerFixture.LBIN.resolve(folder);
      JsonNode expected =
          ServerFixture.json(
              new RawHttp.Response(200, null, Files.readAllBytes(dir.resolve("expected.json"))));
      Volume v = f.figure.volume();
      assertEquals(
          expected.get("Dimensions").toString(),
          "[" + v.sizeX() + "," + v.sizeY() + "," + v.sizeZ() + "]");
      assertEquals(expected.get("NumberOfChannels").asInt(), v.channels());
      for (int c = 0; c < v.channels(); c++) {
        byte[] want = Files.readAllBytes(dir.resolve(expected.get("files").get(c).asText()));
        assertArrayEquals(want, v.channelBytes(0, c), folder + " channel " + c);
      }
    }
    // gray was sent without metadata: the client's defaults arrive.
    JsonNode img = ServerFixture.json(RawHttp.get(f.port, "/info")).get("image");
    assertEquals("[\"Channel 1\"]", img.get("ChannelNames").toString());
    assertEquals("[1.0,1.0,1.0]", img.get("PixelPhysicalSize").toString());
  }

  @Test
  void theRampFixtureTellsEachVoxelsPosition() throws Exception {
    f.postFixture("two");
    Volume v = f.figure.volume();
    // channel 0 was x + 10y + 100z, scaled by 255 / max and truncated
    double max = 8 + 60 + 400;
    for (int[] p : new int[][] {{0, 0, 0}, {8, 6, 4}, {3, 2, 1}}) {
      int value = p[0] + 10 * p[1] + 100 * p[2];
      assertEquals((int) (255 * value / max), v.raw(0, 0, p[0] + 9 * (p[1] + 7 * p[2])));
    }
  }

  @Test
  void fiveOrMoreChannelsArriveAsSeveralParts() throws Exception {
    int[] dims = {6, 5, 4};
    List<byte[]> ch = ServerFixture.randomChannels(6, 120, 42);
    byte[] body = Multipart.loadfig(dims, ch, new double[] {1, 1, 2});
    RawHttp.Response r = RawHttp.post(f.port, "/loadfig", Multipart.CONTENT_TYPE, body);
    assertEquals(200, r.status(), r.text());
    assertEquals(6, ServerFixture.json(r).get("NumberOfChannels").asInt());
    Volume v = f.figure.volume();
    for (int c = 0; c < 6; c++) {
      assertArrayEquals(ch.get(c), v.channelBytes(0, c), "channel " + c);
    }
  }

  @Test
  void parameterSetsReadAndWritePartially() throws Exception {
    f.postFixture("two");
    RawHttp.Response r = RawHttp.postJson(f.port, "/viewParams", "{\"zoom\": 0.4}");
    assertEquals(200, r.status(), r.text());
    JsonNode view = ServerFixture.json(RawHttp.get(f.port, "/viewParams"));
    assertEquals(0.4, view.get("zoom").asDouble());
    assertEquals("[4.0,3.0,2.0]", view.get("planeCenter").toString());
    assertEquals(16, view.get("worldRot").size());

    r = RawHttp.postJson(f.port, "/renderParams", "[{\"alpha\": 0.25}]");
    assertEquals(200, r.status(), r.text());
    JsonNode render = ServerFixture.json(RawHttp.get(f.port, "/renderParams"));
    assertEquals(2, render.size());
    assertEquals(0.25, render.get(0).get("alpha").asDouble());
    // the second channel keeps its first-look opacity (SPEC §2)
    assertEquals(
        f.figure.state().volume().channelInfo().get(1).alpha(),
        render.get(1).get("alpha").asDouble());

    r = RawHttp.postJson(f.port, "/uiParams", "{\"sidebar\": \"none\"}");
    assertEquals(200, r.status(), r.text());
    JsonNode ui = ServerFixture.json(RawHttp.get(f.port, "/uiParams"));
    assertEquals("none", ui.get("sidebar").asText());
    assertEquals("block", ui.get("planeGrid").asText());
  }

  @Test
  void invalidParametersAre400NamingTheFieldAndChangeNothing() throws Exception {
    f.postFixture("two");
    String before = RawHttp.get(f.port, "/viewParams").text();
    String[][] cases = {
      {"/viewParams", "{\"zoom\": 0.3, \"clipMode\": 7}", "viewParams.clipMode"},
      {"/viewParams", "{\"time\": 1}", "viewParams.time"},
      {"/viewParams", "not json", "not valid JSON"},
      {"/viewParams", "", "empty body"},
      {"/renderParams", "[{}, {}, {}]", "2 channels"},
      {"/renderParams", "[{\"alpha\": 2}]", "renderParams[0].alpha"},
      {"/uiParams", "{\"sidebar\": 1}", "uiParams.sidebar"},
    };
    for (String[] c : cases) {
      RawHttp.Response r = RawHttp.postJson(f.port, c[0], c[1]);
      assertEquals(400, r.status(), c[1]);
      assertEquals("application/json", r.headers().get("content-type"));
      String msg = ServerFixture.json(r).get("error").asText();
      assertTrue(msg.contains(c[2]), c[1] + " → " + msg);
    }
    assertEquals(before, RawHttp.get(f.port, "/viewParams").text());
  }

  @Test
  void drawCompleteTurnsTrueOnceTheChangeIsDrawn() throws Exception {
    f.postFixture("two");
    RawHttp.postJson(f.port, "/viewParams", "{\"zoom\": 0.2}");
    Awaiting.until(
        "/drawComplete answers true",
        () -> {
          try {
            return RawHttp.get(f.port, "/drawComplete").text().equals("true");
          } catch (java.io.IOException e) {
            throw new java.io.UncheckedIOException(e);
          }
        });
    assertEquals("true", RawHttp.get(f.port, "/drawComplete").text());
  }

  private static BufferedImage png(RawHttp.Response r) throws Exception {
    assertEquals(200, r.status(), r.text());
    assertEquals("image/png", r.headers().get("content-type"));
    return ImageIO.read(new ByteArrayInputStream(r.body()));
  }

  @Test
  void screenCapReflectsTheLastAcceptedChange() throws Exception {
    f.postFixture("two");
    BufferedImage a = png(RawHttp.get(f.port, "/screenCap"));
    assertEquals(64, a.getWidth());
    assertEquals(48, a.getHeight());
    assertEquals(0x000000, a.getRGB(0, 0) & 0xffffff);
    RawHttp.postJson(f.port, "/viewParams", "{\"bgColor\": [0, 0, 1]}");
    BufferedImage b = png(RawHttp.get(f.port, "/screenCap"));
    assertEquals(0x0000ff, b.getRGB(0, 0) & 0xffffff);
    BufferedImage sized = png(RawHttp.get(f.port, "/screenCap?width=33&height=21"));
    assertEquals(33, sized.getWidth());
    assertEquals(21, sized.getHeight());
    assertEquals(0x0000ff, sized.getRGB(0, 0) & 0xffffff);
  }

  @Test
  void screenCapCanAnswerRawRgbForScripts() throws Exception {
    f.postFixture("two");
    RawHttp.postJson(f.port, "/viewParams", "{\"bgColor\": [1, 0, 0.5]}");
    RawHttp.Response r = RawHttp.get(f.port, "/screenCap?format=rgb&width=10&height=4");
    assertEquals(200, r.status());
    assertEquals("application/octet-stream", r.headers().get("content-type"));
    assertEquals("10", r.headers().get("x-frame-width"));
    assertEquals("4", r.headers().get("x-frame-height"));
    assertEquals(120, r.body().length);
    BufferedImage png = png(RawHttp.get(f.port, "/screenCap?width=10&height=4"));
    for (int i = 0; i < 40; i++) {
      int rgb = png.getRGB(i % 10, i / 10) & 0xffffff;
      int raw =
          (r.body()[3 * i] & 0xff) << 16
              | (r.body()[3 * i + 1] & 0xff) << 8
              | (r.body()[3 * i + 2] & 0xff);
      assertEquals(rgb, raw, "pixel " + i);
    }
    assertEquals(400, RawHttp.get(f.port, "/screenCap?format=jpeg").status());
  }

  @Test
  void capturesGoOutUncompressedWithTheirExactLength() throws Exception {
    // The Python client asks for gzip; a loopback server gains nothing by it, and the declared
    // length must be that of the bytes sent.
    f.postFixture("two");
    for (String q : List.of("?format=rgb&width=40&height=30", "?width=40&height=30")) {
      RawHttp.Response r =
          RawHttp.request(
              f.port,
              "GET",
              "/screenCap" + q,
              java.util.Map.of("Accept-Encoding", "gzip, deflate"),
              null);
      assertEquals(200, r.status());
      assertEquals(null, r.headers().get("content-encoding"), q);
      assertEquals(Integer.toString(r.body().length), r.headers().get("content-length"), q);
    }
  }

  @Test
  void screenCapRefusesImpossibleSizes() throws Exception {
    for (String q :
        List.of(
            "width=0&height=10",
            "width=10&height=9000",
            "width=abc&height=3",
            "width=-5&height=5")) {
      RawHttp.Response r = RawHttp.get(f.port, "/screenCap?" + q);
      assertEquals(400, r.status(), q);
      assertNotNull(ServerFixture.json(r).get("error"));
    }
  }

  @Test
  void pickReportsTheVoxelOnThePlaneAndItsValues() throws Exception {
    assertEquals(409, RawHttp.get(f.port, "/pick?x=32&y=24").status());
    f.postFixture("two");
    RawHttp.postJson(f.port, "/viewParams", "{\"zoom\": 0.6, \"planeCenter\": [4, 3, 1]}");
    JsonNode p = ServerFixture.json(RawHttp.get(f.port, "/pick?x=31.5&y=23.5"));
    assertEquals("[4,3,1]", p.get("voxel").toString());
    assertTrue(p.get("inside").asBoolean());
    Volume v = f.figure.volume();
    assertEquals(
        v.raw(0, 0, 4 + 9 * (3 + 7 * 1)) / 255.0, p.get("values").get(0).asDouble(), 1e-12);
    JsonNode corner = ServerFixture.json(RawHttp.get(f.port, "/pick?x=0&y=0"));
    assertFalse(corner.get("inside").asBoolean());
    assertTrue(corner.get("values").isNull());
    for (String q : List.of("x=64&y=0", "x=1", "x=a&y=2", "x=-1&y=2")) {
      assertEquals(400, RawHttp.get(f.port, "/pick?" + q).status(), q);
    }
  }

  @Test
  void unknownRoutesAndMethodsAnswerJsonErrors() throws Exception {
    RawHttp.Response r = RawHttp.get(f.port, "/nothing");
    assertEquals(404, r.status());
    assertNotNull(ServerFixture.json(r).get("error"));
    r = RawHttp.request(f.port, "DELETE", "/viewParams", java.util.Map.of(), null);
    assertEquals(405, r.status());
    assertNotNull(ServerFixture.json(r).get("error"));
  }
}
