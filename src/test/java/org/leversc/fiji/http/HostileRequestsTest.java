package org.leversc.fiji.http;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Random;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.leversc.fiji.Awaiting;
import org.leversc.fiji.figure.Figure;
import org.leversc.fiji.render.CpuRenderer;
import org.leversc.fiji.render.Frame;
import org.leversc.fiji.render.RenderLimits;
import org.leversc.fiji.render.Renderer;
import org.leversc.fiji.render.Scene;
import org.leversc.fiji.volume.Volume;

/** Requests a web page, a broken client or a crowd of scripts could send; nothing may break. */
class HostileRequestsTest {

  private static final long UPLOAD_LIMIT = 1 << 20;

  private ServerFixture f;
  private String viewBefore;
  private String renderBefore;
  private String uiBefore;
  private Volume volumeBefore;

  @BeforeEach
  void start() throws Exception {
    f =
        new ServerFixture(
            ServerOptions.fromEnvironment().withToken(null).withMaxUploadBytes(UPLOAD_LIMIT));
    assertEquals(200, f.postFixture("two").status());
    remember();
  }

  private void remember() throws Exception {
    viewBefore = RawHttp.get(f.port, "/viewParams").text();
    renderBefore = RawHttp.get(f.port, "/renderParams").text();
    uiBefore = RawHttp.get(f.port, "/uiParams").text();
    volumeBefore = f.figure.volume();
  }

  @AfterEach
  void stop() {
    f.close();
  }

  /** The figure still serves and shows exactly what it showed. */
  private void assertUnchanged() throws Exception {
    assertEquals(viewBefore, RawHttp.get(f.port, "/viewParams").text());
    assertEquals(renderBefore, RawHttp.get(f.port, "/renderParams").text());
    assertEquals(uiBefore, RawHttp.get(f.port, "/uiParams").text());
    assertTrue(volumeBefore == f.figure.volume(), "the image shown before stays");
    RawHttp.Response cap = RawHttp.get(f.port, "/screenCap");
    assertEquals(200, cap.status());
  }

  private static Map<String, String> headers(String... kv) {
    Map<String, String> m = new java.util.LinkedHashMap<>();
    for (int i = 0; i < kv.length; i += 2) {
      m.put(kv[i], kv[i + 1]);
    }
    return m;
  }

  @Test
  void foreignHostsAreRefused() throws Exception {
    for (String host :
        List.of(
            "evil.example",
            "evil.example:" + f.port,
            "10.0.0.1",
            "localhost.evil.example",
            "127.0.0.2")) {
      RawHttp.Response r =
          RawHttp.request(
              f.port,
              "POST",
              "/viewParams",
              headers("Host", host, "Content-Type", "application/json"),
              "{\"zoom\": 0.5}".getBytes(StandardCharsets.UTF_8));
      assertEquals(403, r.status(), host);
      assertTrue(ServerFixture.json(r).get("error").asText().contains("localhost"));
    }
    for (String host : List.of("127.0.0.1:" + f.port, "[::1]:" + f.port, "LOCALHOST")) {
      assertEquals(
          200, RawHttp.request(f.port, "GET", "/info", headers("Host", host), null).status(), host);
    }
    // HTTP/1.0 without Host
    RawHttp.Response r =
        RawHttp.raw(
            f.port, "GET /info HTTP/1.0\r\n\r\n".getBytes(StandardCharsets.ISO_8859_1), false);
    assertEquals(403, r.status());
    assertUnchanged();
  }

  @Test
  void foreignOriginsAreRefusedAndNoCorsHeadersAreSent() throws Exception {
    for (String origin :
        List.of("http://evil.example", "null", "https://localhost.evil.example", "file://")) {
      RawHttp.Response r =
          RawHttp.request(
              f.port,
              "POST",
              "/viewParams",
              headers("Origin", origin, "Content-Type", "application/json"),
              "{\"zoom\": 0.5}".getBytes(StandardCharsets.UTF_8));
      assertEquals(403, r.status(), origin);
    }
    RawHttp.Response ok =
        RawHttp.request(f.port, "GET", "/info", headers("Origin", "http://localhost:8080"), null);
    assertEquals(200, ok.status());
    RawHttp.Response preflight =
        RawHttp.request(
            f.port,
            "OPTIONS",
            "/viewParams",
            headers("Origin", "http://evil.example", "Access-Control-Request-Method", "POST"),
            null);
    for (RawHttp.Response r : List.of(ok, preflight)) {
      for (String h : r.headers().keySet()) {
        assertTrue(!h.startsWith("access-control-"), "CORS header sent: " + h);
      }
    }
    assertUnchanged();
  }

  @Test
  void oversizedBodiesAreRefusedBeforeTheyAreRead() throws Exception {
    // Only the headers are sent: the answer must come without the body.
    String head =
        "POST /loadfig HTTP/1.1\r\nHost: localhost\r\nContent-Type: "
            + Multipart.CONTENT_TYPE
            + "\r\nContent-Length: 1000000000\r\nConnection: close\r\n\r\n";
    RawHttp.Response r = RawHttp.raw(f.port, head.getBytes(StandardCharsets.ISO_8859_1), false);
    assertEquals(413, r.status());
    String json =
        "POST /viewParams HTTP/1.1\r\nHost: localhost\r\nContent-Type: application/json"
            + "\r\nContent-Length: 5000000\r\nConnection: close\r\n\r\n";
    assertEquals(
        413, RawHttp.raw(f.port, json.getBytes(StandardCharsets.ISO_8859_1), false).status());
    assertUnchanged();
  }

  @Test
  void chunkedUploadsOverTheLimitAreCutOff() throws Exception {
    int[] dims = {128, 128, 80}; // 1.3 MB of voxels, over the 1 MiB limit
    byte[] body =
        Multipart.loadfig(
            dims, ServerFixture.randomChannels(1, 128 * 128 * 80, 9), new double[] {1, 1, 1});
    // The header part alone is small: the size check must come from counting the stream.
    StringBuilder sb =
        new StringBuilder(
            "POST /loadfig HTTP/1.1\r\nHost: localhost\r\n"
                + "Content-Type: "
                + Multipart.CONTENT_TYPE
                + "\r\nTransfer-Encoding: chunked\r\n"
                + "Connection: close\r\n\r\n");
    java.io.ByteArrayOutputStream out = new java.io.ByteArrayOutputStream();
    out.writeBytes(sb.toString().getBytes(StandardCharsets.ISO_8859_1));
    for (int p = 0; p < body.length; p += 65536) {
      int n = Math.min(65536, body.length - p);
      out.writeBytes((Integer.toHexString(n) + "\r\n").getBytes(StandardCharsets.ISO_8859_1));
      out.write(body, p, n);
      out.writeBytes("\r\n".getBytes(StandardCharsets.ISO_8859_1));
    }
    out.writeBytes("0\r\n\r\n".getBytes(StandardCharsets.ISO_8859_1));
    RawHttp.Response r = RawHttp.raw(f.port, out.toByteArray(), false);
    assertEquals(413, r.status(), r.text());
    assertUnchanged();
  }

  @Test
  void truncatedUploadsLeaveTheImageShown() throws Exception {
    byte[] body =
        Multipart.loadfig(
            new int[] {20, 20, 20},
            ServerFixture.randomChannels(2, 8000, 3),
            new double[] {1, 1, 1});
    String head =
        "POST /loadfig HTTP/1.1\r\nHost: localhost\r\nContent-Type: "
            + Multipart.CONTENT_TYPE
            + "\r\nContent-Length: "
            + body.length
            + "\r\nConnection: close\r\n\r\n";
    java.io.ByteArrayOutputStream out = new java.io.ByteArrayOutputStream();
    out.writeBytes(head.getBytes(StandardCharsets.ISO_8859_1));
    out.write(body, 0, body.length / 2);
    RawHttp.Response r = RawHttp.raw(f.port, out.toByteArray(), true);
    assertEquals(400, r.status(), r.text());
    // A well-formed but inconsistent upload is refused just the same.
    byte[] lying =
        new Multipart()
            .header("{\"Dimensions\": [9, 7, 5], \"NumberOfChannels\": 3}")
            .lbin(0, Multipart.lbin(new int[] {9, 7, 5}, ServerFixture.randomChannels(2, 315, 1)))
            .close();
    assertEquals(400, RawHttp.post(f.port, "/loadfig", Multipart.CONTENT_TYPE, lying).status());
    assertUnchanged();
  }

  @Test
  void aTokenIsRequiredWhenConfigured() throws Exception {
    try (ServerFixture t = new ServerFixture(ServerOptions.fromEnvironment().withToken("s3cret"))) {
      assertEquals(401, RawHttp.get(t.port, "/info").status());
      assertEquals(
          401,
          RawHttp.request(t.port, "GET", "/info", headers("Authorization", "Bearer wrong"), null)
              .status());
      assertEquals(
          200,
          RawHttp.request(t.port, "GET", "/info", headers("Authorization", "Bearer s3cret"), null)
              .status());
    }
  }

  @Test
  void randomJunkNeverCausesA5xxOrAChange() throws Exception {
    Random rnd = new Random(1234);
    String[] paths = {
      "/viewParams",
      "/renderParams",
      "/uiParams",
      "/loadfig",
      "/info",
      "/screenCap",
      "/pick",
      "/drawComplete",
      "/x%00y",
      "/viewParams/..",
      "/%zz"
    };
    String[] jsonJunk = {
      "{\"zoom\": \"x\"}",
      "{\"worldRot\": [1, 2]}",
      "[1, {}]",
      "42",
      "null",
      "{\"pan\": [1e400, 0]}",
      "[{\"alpha\": -0.1}]",
      "{\"time\": 0.5}",
      "\"str\"",
      "{\"clipMode\": null}",
      "[[[]]]",
      "{\"bgColor\": [0, 0, 0, 0]}",
      "{\"sidebar\": []}",
      viewBefore.substring(0, viewBefore.length() / 2)
    };
    String[] queries = {
      "",
      "?width=1e9",
      "?width=&height=",
      "?x=NaN&y=1",
      "?x=1&y=Infinity",
      "?width=5&height=5&width=6",
      "?x=%41"
    };
    long deadline = System.currentTimeMillis() + 60_000;
    for (int i = 0; i < 200 && System.currentTimeMillis() < deadline; i++) {
      String path = paths[rnd.nextInt(paths.length)] + queries[rnd.nextInt(queries.length)];
      String method = rnd.nextInt(3) == 0 ? "GET" : "POST";
      byte[] body;
      String type;
      switch (rnd.nextInt(4)) {
        case 0 -> {
          body = new byte[rnd.nextInt(300)];
          rnd.nextBytes(body);
          type = rnd.nextBoolean() ? "application/json" : Multipart.CONTENT_TYPE;
        }
        case 1 -> {
          body = jsonJunk[rnd.nextInt(jsonJunk.length)].getBytes(StandardCharsets.UTF_8);
          type = "application/json";
        }
        case 2 -> {
          byte[] good =
              new Multipart()
                  .header("{\"Dimensions\": [2, 2, 2], " + "\"NumberOfChannels\": 1}")
                  .lbin(0, Multipart.lbin(new int[] {2, 2, 2}, List.of(new byte[8])))
                  .close();
          body = java.util.Arrays.copyOf(good, rnd.nextInt(good.length - 1));
          type = Multipart.CONTENT_TYPE;
        }
        default -> {
          body = null;
          type = null;
        }
      }
      Map<String, String> h = type == null ? Map.of() : Map.of("Content-Type", type);
      RawHttp.Response r =
          RawHttp.request(f.port, method, path, h, "GET".equals(method) ? null : body);
      assertTrue(r.status() < 500, method + " " + path + " → " + r.status() + " " + r.text());
    }
    assertUnchanged();
  }

  @Test
  void manyClientsAtOnceAreServedSafely() throws Exception {
    ExecutorService pool = Executors.newFixedThreadPool(8);
    List<Future<List<String>>> results = new ArrayList<>();
    for (int t = 0; t < 8; t++) {
      int id = t;
      results.add(
          pool.submit(
              () -> {
                List<String> failures = new ArrayList<>();
                Random rnd = new Random(id);
                for (int i = 0; i < 25; i++) {
                  RawHttp.Response r =
                      switch ((id + i) % 5) {
                        case 0 ->
                            RawHttp.postJson(
                                f.port,
                                "/viewParams",
                                "{\"zoom\": " + (rnd.nextDouble() * 0.5) + "}");
                        case 1 ->
                            RawHttp.postJson(
                                f.port, "/renderParams", "[{\"alpha\": " + rnd.nextDouble() + "}]");
                        case 2 -> RawHttp.get(f.port, "/screenCap?width=24&height=16");
                        case 3 -> RawHttp.get(f.port, "/screenCap");
                        default -> RawHttp.get(f.port, "/drawComplete");
                      };
                  if (r.status() != 200) {
                    failures.add(r.status() + " " + r.text());
                  }
                }
                return failures;
              }));
    }
    for (Future<List<String>> r : results) {
      assertEquals(List.of(), r.get(120, TimeUnit.SECONDS));
    }
    pool.shutdown();
    // Everything drawn eventually, and the last write is what is read back.
    RawHttp.postJson(f.port, "/viewParams", "{\"zoom\": 0.125}");
    assertEquals(
        0.125, ServerFixture.json(RawHttp.get(f.port, "/viewParams")).get("zoom").asDouble());
    Awaiting.until("everything is drawn", f.figure::drawComplete);
    assertArrayEquals(volumeBefore.channelBytes(0, 0), f.figure.volume().channelBytes(0, 0));
  }

  private RawHttp.Response postView(Map<String, String> h, String json) throws Exception {
    Map<String, String> all = new java.util.LinkedHashMap<>(h);
    all.put("Content-Type", "application/json");
    return RawHttp.request(
        f.port, "POST", "/viewParams", all, json.getBytes(StandardCharsets.UTF_8));
  }

  @Test
  void originsAreParsedAsUrlsNotMatchedAsText() throws Exception {
    for (String origin :
        List.of(
            "http://localhost:80@evil.com",
            "http://[::1]evil.com",
            "http://127.0.0.1@evil.com:3001",
            "http://localhost:3001/../@evil.com",
            "http://localhost:99999",
            "ftp://localhost",
            "http://localhost%2e")) {
      RawHttp.Response r = postView(headers("Origin", origin), "{\"zoom\": 0.5}");
      assertEquals(403, r.status(), origin);
      assertTrue(ServerFixture.json(r).get("error").asText().contains("Origin"), r.text());
    }
    for (String origin :
        List.of("http://LOCALHOST:8080", "https://127.0.0.1", "http://[::1]:3001")) {
      assertEquals(
          200,
          RawHttp.request(f.port, "GET", "/info", headers("Origin", origin), null).status(),
          origin);
    }
    // A Host header is an authority too: user info in it is not loopback (Jetty itself refuses
    // it as a bad Host, 400, before the server's check would, 403).
    RawHttp.Response h =
        RawHttp.request(f.port, "GET", "/info", headers("Host", "localhost:80@evil.com"), null);
    assertTrue(h.status() == 400 || h.status() == 403, h.status() + " " + h.text());
    assertTrue(ServerFixture.json(h).has("error"));
    assertUnchanged();
  }

  @Test
  void requestsAnotherSiteMadeABrowserSendAreRefused() throws Exception {
    // An <img src=http://localhost:3001/screenCap> carries no Origin, but fetch metadata.
    for (String site : List.of("cross-site", "same-site", "Cross-Site")) {
      RawHttp.Response r =
          RawHttp.request(f.port, "GET", "/screenCap", headers("Sec-Fetch-Site", site), null);
      assertEquals(403, r.status(), site);
      assertTrue(ServerFixture.json(r).get("error").asText().contains("Sec-Fetch-Site"));
      assertEquals(403, postView(headers("Sec-Fetch-Site", site), "{\"zoom\": 0.5}").status());
    }
    for (String site : List.of("same-origin", "none")) {
      assertEquals(
          200,
          RawHttp.request(f.port, "GET", "/screenCap", headers("Sec-Fetch-Site", site), null)
              .status(),
          site);
    }
    assertUnchanged();
  }

  @Test
  void trailingContentAfterTheJsonIsRefused() throws Exception {
    for (String json :
        List.of("{\"zoom\":0.15}{\"clipMode\":9}", "{\"zoom\":0.15} x", "{\"zoom\":0.15}]")) {
      RawHttp.Response r = postView(Map.of(), json);
      assertEquals(400, r.status(), json);
      assertTrue(ServerFixture.json(r).has("error"));
    }
    // The same holds for the upload's header part.
    byte[] upload =
        new Multipart()
            .header("{\"Dimensions\": [2, 2, 2], \"NumberOfChannels\": 1}{\"Dimensions\": 0}")
            .lbin(0, Multipart.lbin(new int[] {2, 2, 2}, List.of(new byte[8])))
            .close();
    RawHttp.Response u = RawHttp.post(f.port, "/loadfig", Multipart.CONTENT_TYPE, upload);
    assertEquals(400, u.status(), u.text());
    assertTrue(ServerFixture.json(u).get("error").asText().contains("header"), u.text());
    // Whitespace after the value is not content.
    assertEquals(200, postView(Map.of(), "{\"zoom\": 0.15}\n\n").status());
    RawHttp.postJson(f.port, "/viewParams", viewBefore);
    assertUnchanged();
  }

  @Test
  void jettysOwnErrorsAreJson() throws Exception {
    String longPath = "/info?" + "x".repeat(20_000);
    String bigHeader = "X-Big: " + "y".repeat(20_000) + "\r\n";
    String[][] cases = {
      {"400", "NONSENSE\r\n\r\n"},
      {"400", "GET /info HTTP/1.1\r\nHost: localhost\r\nContent-Length: x\r\n\r\n"},
      {"414", "GET " + longPath + " HTTP/1.1\r\nHost: localhost\r\n\r\n"},
      {"431", "GET /info HTTP/1.1\r\nHost: localhost\r\n" + bigHeader + "\r\n"},
    };
    for (String[] c : cases) {
      RawHttp.Response r = RawHttp.raw(f.port, c[1].getBytes(StandardCharsets.ISO_8859_1), false);
      assertEquals(Integer.parseInt(c[0]), r.status(), r.text());
      assertTrue(
          r.headers().getOrDefault("content-type", "").startsWith("application/json"),
          c[0] + ": " + r.headers());
      assertTrue(ServerFixture.json(r).get("error").asText().length() > 0, r.text());
    }
    assertUnchanged();
  }

  /** A renderer that runs out of memory when asked what it can hold, as a huge upload would. */
  private static final class OutOfMemoryRenderer implements Renderer {
    private final CpuRenderer cpu = new CpuRenderer(1);

    public String description() {
      return "out of memory";
    }

    public RenderLimits limits() {
      throw new OutOfMemoryError("Java heap space");
    }

    public Frame render(Scene scene) {
      return cpu.render(scene);
    }

    public void close() {
      cpu.close();
    }
  }

  @Test
  void runningOutOfMemoryIsAJsonErrorAndTheServerGoesOn() throws Exception {
    Figure fig = new Figure(9, "oom", new OutOfMemoryRenderer(), 32, 24, msg -> {});
    try (FigureServer s = FigureServer.start(fig, 0, ServerOptions.fromEnvironment())) {
      byte[] body =
          Multipart.loadfig(
              new int[] {4, 4, 4}, ServerFixture.randomChannels(1, 64, 2), new double[] {1, 1, 1});
      RawHttp.Response r = RawHttp.post(s.port(), "/loadfig", Multipart.CONTENT_TYPE, body);
      assertEquals(500, r.status(), r.text());
      assertTrue(r.headers().get("content-type").startsWith("application/json"));
      assertTrue(ServerFixture.json(r).get("error").asText().contains("out of memory"), r.text());
      assertEquals(200, RawHttp.get(s.port(), "/info").status());
    } finally {
      fig.close();
    }
  }

  @Test
  void a401SaysBearerAndTheSchemeIsCaseInsensitive() throws Exception {
    try (ServerFixture t = new ServerFixture(ServerOptions.fromEnvironment().withToken("s3cret"))) {
      RawHttp.Response r = RawHttp.get(t.port, "/info");
      assertEquals(401, r.status());
      assertTrue(
          r.headers().getOrDefault("www-authenticate", "").startsWith("Bearer"),
          r.headers().toString());
      for (String auth : List.of("bearer s3cret", "BEARER s3cret", "Bearer  s3cret")) {
        assertEquals(
            200,
            RawHttp.request(t.port, "GET", "/info", headers("Authorization", auth), null).status(),
            auth);
      }
      for (String auth : List.of("Bearer S3CRET", "Basic s3cret", "Bearers3cret", "s3cret")) {
        assertEquals(
            401,
            RawHttp.request(t.port, "GET", "/info", headers("Authorization", auth), null).status(),
            auth);
      }
    }
  }

  @Test
  void panIsBoundedAndPickNeverReportsInfiniteVoxels() throws Exception {
    RawHttp.Response r = postView(Map.of(), "{\"pan\": [1e308, -1e308]}");
    assertEquals(400, r.status(), r.text());
    assertTrue(ServerFixture.json(r).get("error").asText().contains("pan"), r.text());
    assertUnchanged();
    // A plane no frame can use is refused when set.
    assertEquals(400, postView(Map.of(), "{\"planeCenter\": [0, 0, 1e300]}").status());
    // The farthest pan and the farthest plane: what /pick says is finite or null.
    assertEquals(
        200, postView(Map.of(), "{\"pan\": [1000, -1000], \"planeCenter\": [0, 0, 1e7]}").status());
    for (String q : List.of("?x=0&y=0", "?x=63.9&y=47.9", "?x=32&y=24")) {
      RawHttp.Response p = RawHttp.get(f.port, "/pick" + q);
      assertEquals(200, p.status(), p.text());
      String text = p.text();
      assertTrue(!text.contains("Infinity") && !text.contains("NaN"), text);
      assertTrue(!text.contains(Integer.toString(Integer.MIN_VALUE)), text);
      assertTrue(!text.contains(Integer.toString(Integer.MAX_VALUE)), text);
      com.fasterxml.jackson.databind.JsonNode j = ServerFixture.json(p);
      if (j.get("voxel").isNull()) {
        assertTrue(!j.get("inside").asBoolean());
      }
    }
  }

  @Test
  void absurdlyAnisotropicVoxelsAreRefusedOnUpload() throws Exception {
    byte[] body =
        Multipart.loadfig(
            new int[] {4, 4, 4},
            ServerFixture.randomChannels(1, 64, 5),
            new double[] {1, 1, 1e-300});
    RawHttp.Response r = RawHttp.post(f.port, "/loadfig", Multipart.CONTENT_TYPE, body);
    assertEquals(400, r.status(), r.text());
    assertTrue(ServerFixture.json(r).get("error").asText().contains("PixelPhysicalSize"), r.text());
    assertUnchanged();
  }
}
