package org.leversc.fiji.http;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import java.awt.image.BufferedImage;
import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.net.Socket;
import java.nio.charset.StandardCharsets;
import java.util.Map;
import java.util.concurrent.atomic.AtomicInteger;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Test;
import org.leversc.fiji.Awaiting;
import org.leversc.fiji.params.ParamsJson;

/** The browser view's routes: the page, the event stream and the page-sized frames (SPEC §8). */
class BrowserViewTest {

  @Test
  void thePageIsServedWithAPolicyThatKeepsItToItsOwnOriginAndLoopbackFrames() throws Exception {
    try (ServerFixture f = new ServerFixture()) {
      RawHttp.Response r = RawHttp.get(f.port, "/");
      assertEquals(200, r.status(), r.text());
      assertTrue(r.headers().get("content-type").startsWith("text/html"));
      String html = r.text();
      assertTrue(html.contains("test figure"), "the figure's title");
      assertTrue(html.contains("/events") && html.contains("/frame"), "the script is inlined");
      assertFalse(html.contains("/*VIEW_JS*/") || html.contains("/*VIEW_CSS*/"));
      String csp = r.headers().get("content-security-policy");
      assertNotNull(csp);
      assertTrue(csp.contains("connect-src 'self'"), csp);
      assertTrue(csp.contains("frame-ancestors 'self' http://localhost:*"), csp);
      assertTrue(csp.contains("script-src 'sha256-"), csp);
      assertEquals("no-referrer", r.headers().get("referrer-policy"));
    }
  }

  @Test
  void theTokenGuardsEverythingButThePageItself() throws Exception {
    ServerOptions withToken = ServerOptions.fromEnvironment().withToken("s3cret");
    try (ServerFixture f = new ServerFixture(withToken)) {
      assertEquals(200, RawHttp.get(f.port, "/").status());
      // The page is opened once with the token in its address; the server does not need it
      // there, and it is no key to anything else.
      assertEquals(200, RawHttp.get(f.port, "/?token=wrong").status());
      assertEquals(401, RawHttp.get(f.port, "/frame?width=8&height=8").status());
      assertEquals(
          401,
          RawHttp.request(f.port, "GET", "/events", Map.of("Accept", "text/event-stream"), null)
              .status());
      assertEquals(401, RawHttp.get(f.port, "/frame?width=8&height=8&token=s3cret").status());
      Map<String, String> auth = Map.of("Authorization", "Bearer s3cret");
      // With the token the request gets through to the route (no image yet: 409).
      RawHttp.Response frame =
          RawHttp.request(f.port, "GET", "/frame?width=8&height=6", auth, null);
      assertEquals(409, frame.status(), frame.text());
    }
  }

  @Test
  void aForeignHostOrOriginIsRefusedEvenThePage() throws Exception {
    try (ServerFixture f = new ServerFixture()) {
      assertEquals(
          403, RawHttp.request(f.port, "GET", "/", Map.of("Host", "evil.example"), null).status());
      assertEquals(
          403,
          RawHttp.request(f.port, "GET", "/", Map.of("Origin", "http://evil.example"), null)
              .status());
      // Another site's page cannot make the viewer draw (an <img> of /frame) ...
      assertEquals(
          403,
          RawHttp.request(
                  f.port,
                  "GET",
                  "/frame?width=8&height=8",
                  Map.of("Sec-Fetch-Site", "cross-site"),
                  null)
              .status());
      // ... but the page's own requests, same-origin, pass.
      f.postFixture("two");
      assertEquals(
          200,
          RawHttp.request(
                  f.port,
                  "GET",
                  "/frame?width=8&height=8",
                  Map.of("Sec-Fetch-Site", "same-origin", "Origin", "http://127.0.0.1:" + f.port),
                  null)
              .status());
    }
  }

  @Test
  void theFullFrameEqualsScreenCapAtTheSameSizeAndThePreviewIsHalfOfIt() throws Exception {
    try (ServerFixture f = new ServerFixture()) {
      assertEquals(409, RawHttp.get(f.port, "/frame?width=40&height=30").status());
      f.postFixture("two");
      RawHttp.postJson(f.port, "/viewParams", "{\"zoom\": 0.3}");
      RawHttp.Response frame = RawHttp.get(f.port, "/frame?width=40&height=30");
      assertEquals(200, frame.status(), frame.text());
      assertEquals("image/png", frame.headers().get("content-type"));
      assertEquals(
          Long.toString(f.figure.state().version()), frame.headers().get("x-leversc-version"));
      BufferedImage page = image(frame);
      BufferedImage cap = image(RawHttp.get(f.port, "/screenCap?width=40&height=30"));
      assertEquals(40, page.getWidth());
      assertEquals(30, page.getHeight());
      for (int y = 0; y < 30; y++) {
        for (int x = 0; x < 40; x++) {
          assertEquals(cap.getRGB(x, y), page.getRGB(x, y), "pixel " + x + "," + y);
        }
      }
      RawHttp.Response preview = RawHttp.get(f.port, "/frame?width=40&height=30&preview=1");
      assertEquals(200, preview.status());
      assertEquals("image/png", preview.headers().get("content-type"));
      BufferedImage p = image(preview);
      assertEquals(20, p.getWidth());
      assertEquals(15, p.getHeight());
      assertEquals(400, RawHttp.get(f.port, "/frame?width=0&height=30").status());
      assertEquals(400, RawHttp.get(f.port, "/frame?width=40").status());
    }
  }

  @Test
  void thePagesFramesNeverMakeTheHeadlessViewDrawOnChanges() throws Exception {
    try (ServerFixture f = new ServerFixture()) {
      f.postFixture("two");
      AtomicInteger viewFrames = new AtomicInteger();
      f.figure.addFrameListener((frame, version, preview) -> viewFrames.incrementAndGet());
      // At the view's own size (64×48) and at a preview's: neither is the view's frame.
      assertEquals(200, RawHttp.get(f.port, "/frame?width=64&height=48").status());
      assertEquals(200, RawHttp.get(f.port, "/frame?width=64&height=48&preview=1").status());
      RawHttp.postJson(f.port, "/viewParams", "{\"zoom\": 0.1}");
      // The view's frames go before captures: had the change asked for one, it would be drawn
      // before this capture answers.
      assertEquals(200, RawHttp.get(f.port, "/frame?width=64&height=48").status());
      assertEquals(0, viewFrames.get(), "a view frame nobody looks at was drawn");
      // A client that polls the view (as scripts do) still gets its frames drawn at once.
      assertEquals("true", RawHttp.get(f.port, "/drawComplete").text());
      // Listeners hear of a frame just after it counts as drawn.
      Awaiting.until("the polled view frame reaches the listener", () -> viewFrames.get() > 0);
    }
  }

  @Test
  void pickTakesThePagesFrameSize() throws Exception {
    try (ServerFixture f = new ServerFixture()) {
      f.postFixture("two");
      // The view is 64×48; a page of 200×100 picks in its own frame: its centre sees the
      // volume's centre, where the view's (100, 50) would be outside the view.
      JsonNode p = ServerFixture.json(RawHttp.get(f.port, "/pick?x=100&y=50&width=200&height=100"));
      assertTrue(p.get("inside").asBoolean(), p.toString());
      assertEquals(400, RawHttp.get(f.port, "/pick?x=100&y=50").status());
      assertEquals(400, RawHttp.get(f.port, "/pick?x=1&y=1&width=0&height=5").status());
    }
  }

  @Test
  void theEventStreamCarriesTheStateAndEveryLaterChange() throws Exception {
    try (ServerFixture f = new ServerFixture();
        Socket s = new Socket("127.0.0.1", f.port)) {
      f.postFixture("two");
      s.setSoTimeout(20_000);
      OutputStream out = s.getOutputStream();
      out.write(
          ("GET /events HTTP/1.1\r\nHost: localhost:"
                  + f.port
                  + "\r\nAccept: text/event-stream\r\n\r\n")
              .getBytes(StandardCharsets.ISO_8859_1));
      out.flush();
      EventReader events = new EventReader(s.getInputStream());
      assertTrue(events.head().startsWith("HTTP/1.1 200"), events.head());
      assertTrue(events.head().toLowerCase().contains("text/event-stream"), events.head());
      JsonNode first = events.next();
      assertEquals(f.figure.state().version(), first.get("version").asLong());
      assertEquals(2, first.get("image").get("NumberOfChannels").asInt());
      assertEquals(0.0, first.get("viewParams").get("zoom").asDouble());
      assertEquals(2, first.get("renderParams").size());
      RawHttp.postJson(f.port, "/viewParams", "{\"zoom\": 0.25}");
      JsonNode next = events.next();
      while (next.get("viewParams").get("zoom").asDouble() != 0.25) {
        next = events.next();
      }
      assertTrue(next.get("version").asLong() > first.get("version").asLong());
      assertEquals(f.figure.state().version(), next.get("version").asLong());
    }
  }

  @Test
  void anIdleStreamOutlivesTheServersIdleTimeout() throws Exception {
    // Connections without traffic for 1.8 s are closed; the stream's comments (every 0.6 s, a
    // third of it, so a busy machine may hold one back for a second) keep it open.
    ServerOptions quick =
        ServerOptions.fromEnvironment().withToken(null).withBodyLimits(16, 1_800, 1);
    try (ServerFixture f = new ServerFixture(quick);
        Socket s = new Socket("127.0.0.1", f.port)) {
      f.postFixture("two");
      s.setSoTimeout(20_000);
      s.getOutputStream()
          .write(
              ("GET /events HTTP/1.1\r\nHost: localhost:"
                      + f.port
                      + "\r\nAccept: text/event-stream\r\n\r\n")
                  .getBytes(StandardCharsets.ISO_8859_1));
      EventReader events = new EventReader(s.getInputStream());
      events.next();
      int comments = 0;
      while (comments < 6) { // six heartbeats: twice the idle timeout of silence otherwise
        comments += events.nextComment() ? 1 : 0;
      }
      RawHttp.postJson(f.port, "/viewParams", "{\"zoom\": 0.5}");
      JsonNode next = events.next();
      while (next.get("viewParams").get("zoom").asDouble() != 0.5) {
        next = events.next();
      }
    }
  }

  private static BufferedImage image(RawHttp.Response r) throws IOException {
    return ImageIO.read(new ByteArrayInputStream(r.body()));
  }

  /**
   * Reads a server-sent event stream (chunked or not), one {@code state} event's data at a time.
   */
  private static final class EventReader {
    private final InputStream in;
    private final String head;
    private final StringBuilder text = new StringBuilder();

    EventReader(InputStream in) throws IOException {
      this.in = in;
      this.head = line(true);
      StringBuilder h = new StringBuilder(head);
      for (String l = line(true); !l.isEmpty(); l = line(true)) {
        h.append('\n').append(l);
      }
      this.headers = h.toString();
      this.chunked = headers.toLowerCase().contains("transfer-encoding: chunked");
    }

    private final String headers;
    private final boolean chunked;

    String head() {
      return headers;
    }

    /** Reads the next line; true where it was a comment (a heartbeat). */
    boolean nextComment() throws IOException {
      return nextLine().startsWith(":");
    }

    /** The data of the next {@code state} event, skipping comments. */
    JsonNode next() throws IOException {
      StringBuilder data = new StringBuilder();
      boolean state = false;
      for (; ; ) {
        String l = nextLine();
        if (l.isEmpty()) {
          if (state && data.length() > 0) {
            return ParamsJson.parse(data.toString().getBytes(StandardCharsets.UTF_8));
          }
          data.setLength(0);
          state = false;
        } else if (l.startsWith("event:")) {
          state = l.substring(6).trim().equals("state");
        } else if (l.startsWith("data:")) {
          data.append(l.substring(5).trim());
        }
      }
    }

    private String nextLine() throws IOException {
      for (int end = text.indexOf("\n"); ; end = text.indexOf("\n")) {
        if (end >= 0) {
          String l = text.substring(0, end);
          text.delete(0, end + 1);
          return l;
        }
        fill();
      }
    }

    private void fill() throws IOException {
      if (!chunked) { // the stream ends with the connection
        text.append(line(false)).append('\n');
        return;
      }
      int size = Integer.parseInt(line(true).trim(), 16);
      if (size == 0) {
        throw new IOException("the stream ended");
      }
      text.append(new String(in.readNBytes(size), StandardCharsets.UTF_8));
      line(true); // the chunk's CRLF
    }

    private String line(boolean crlf) throws IOException {
      ByteArrayOutputStream b = new ByteArrayOutputStream();
      for (int c = in.read(); c != '\n'; c = in.read()) {
        if (c < 0) {
          throw new IOException("the stream ended");
        }
        if (c != '\r' || !crlf) {
          b.write(c);
        }
      }
      return b.toString(StandardCharsets.ISO_8859_1);
    }
  }
}
