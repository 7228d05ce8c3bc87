package org.leversc.fiji.http;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.io.OutputStream;
import java.io.UncheckedIOException;
import java.lang.management.ManagementFactory;
import java.net.Socket;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicInteger;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.leversc.fiji.Awaiting;

/**
 * SPEC §6: no request buys unbounded memory or threads. Bounded in count and time, loopback only;
 * every sender stops by itself.
 */
class ResourceLimitsTest {

  private ServerFixture f;

  @BeforeEach
  void start() throws Exception {
    f = new ServerFixture(ServerOptions.fromEnvironment().withToken(null));
    assertEquals(200, f.postFixture("two").status());
  }

  @AfterEach
  void stop() {
    f.close();
  }

  /** Bytes allocated so far by every live thread of this JVM. */
  private static long allocatedBytes() {
    com.sun.management.ThreadMXBean t =
        (com.sun.management.ThreadMXBean) ManagementFactory.getThreadMXBean();
    long[] ids = t.getAllThreadIds();
    return Arrays.stream(t.getThreadAllocatedBytes(ids)).filter(b -> b > 0).sum();
  }

  private static byte[] ascii(String s) {
    return s.getBytes(StandardCharsets.ISO_8859_1);
  }

  private String head(String path, String length) {
    return "POST "
        + path
        + " HTTP/1.1\r\nHost: localhost:"
        + f.port
        + "\r\nContent-Type: application/json\r\n"
        + (length == null ? "Transfer-Encoding: chunked\r\n" : "Content-Length: " + length + "\r\n")
        + "Connection: close\r\n\r\n";
  }

  @Test
  void aChunked64MegabyteJsonBodyIsRefusedWithoutBeingRead() throws Exception {
    long cap = ServerOptions.fromEnvironment().maxJsonBytes();
    long total = 64L << 20;
    // Whitespace is valid JSON padding: only the size can make the server refuse this body.
    byte[] chunk = new byte[64 << 10];
    Arrays.fill(chunk, (byte) ' ');
    byte[] chunkHead = ascii(Integer.toHexString(chunk.length) + "\r\n");
    byte[] crlf = ascii("\r\n");
    long before = allocatedBytes();
    RawHttp.Response r;
    long sent = 0;
    try (Socket s = new Socket("127.0.0.1", f.port)) {
      s.setSoTimeout(30_000);
      OutputStream out = s.getOutputStream();
      out.write(ascii(head("/viewParams", null)));
      CompletableFuture<Long> writer =
          CompletableFuture.supplyAsync(
              () -> {
                long n = 0;
                try {
                  while (n < total) {
                    out.write(chunkHead);
                    out.write(chunk);
                    out.write(crlf);
                    n += chunk.length;
                  }
                  out.write(ascii("0\r\n\r\n"));
                } catch (IOException e) {
                  // the server answered and closed: what it refused is not sent
                }
                return n;
              });
      r = RawHttp.read(s.getInputStream());
      sent = writer.get(30, TimeUnit.SECONDS);
    }
    long allocated = allocatedBytes() - before;
    // The cap is 1 MiB: the server may hold the capped buffer (twice, while it grows) and
    // Jetty's buffers; reading the body whole would cost 64 MB at least.
    long bound = 8L << 20;
    assertTrue(
        allocated < bound,
        "serving the refused body allocated "
            + (allocated >> 10)
            + " KiB (bound "
            + (bound >> 10)
            + " KiB, cap "
            + (cap >> 10)
            + " KiB); the client sent "
            + (sent >> 10)
            + " KiB");
    assertEquals(413, r.status(), r.text());
    assertTrue(ServerFixture.json(r).get("error").asText().contains("limit"), r.text());
    assertEquals(200, RawHttp.get(f.port, "/info").status());
  }

  @Test
  void aChunkedJsonBodyWithinTheCapIsRead() throws Exception {
    String json = "{\"zoom\": 0.3}";
    String body = Integer.toHexString(json.length()) + "\r\n" + json + "\r\n0\r\n\r\n";
    RawHttp.Response r = RawHttp.raw(f.port, ascii(head("/viewParams", null) + body), false);
    assertEquals(200, r.status(), r.text());
    assertEquals(0.3, ServerFixture.json(r).get("zoom").asDouble());
  }

  @Test
  void slowBodiesCannotStarveOtherClients() throws Exception {
    // 260 connections trickle a POST body, one byte per connection every 200 ms, for 6 s; a
    // connection the server closes is replaced (at most 1500 connections in all).
    int crowd = 260;
    long windowNanos = TimeUnit.SECONDS.toNanos(6);
    long start = System.nanoTime();
    AtomicInteger inPlace = new AtomicInteger();
    CompletableFuture<Integer> trickle =
        CompletableFuture.supplyAsync(
            () -> {
              List<Socket> open = new ArrayList<>();
              int opened = 0;
              try {
                while (System.nanoTime() - start < windowNanos) {
                  while (open.size() < crowd && opened < 1500) {
                    Socket s = new Socket("127.0.0.1", f.port);
                    s.getOutputStream().write(ascii(head("/viewParams", "100000")));
                    open.add(s);
                    opened++;
                  }
                  inPlace.set(open.size());
                  for (int i = open.size() - 1; i >= 0; i--) {
                    try {
                      open.get(i).getOutputStream().write(' ');
                    } catch (IOException e) {
                      open.remove(i).close();
                    }
                  }
                  Thread.sleep(200); // the trickle's pace is the behaviour under test
                }
              } catch (IOException | InterruptedException e) {
                throw new IllegalStateException(e);
              } finally {
                for (Socket s : open) {
                  try {
                    s.close();
                  } catch (IOException e) {
                    // closing anyway
                  }
                }
              }
              return opened;
            });
    Awaiting.until("the crowd is in place", () -> inPlace.get() >= crowd || trickle.isDone());
    long worst = 0;
    int served = 0;
    while (System.nanoTime() - start < windowNanos - TimeUnit.MILLISECONDS.toNanos(500)) {
      long t0 = System.nanoTime();
      RawHttp.Response r =
          served % 4 == 3
              ? RawHttp.get(f.port, "/screenCap?width=32&height=24")
              : RawHttp.get(f.port, "/info");
      long ms = (System.nanoTime() - t0) / 1_000_000;
      assertEquals(200, r.status(), r.text());
      worst = Math.max(worst, ms);
      served++;
      Thread.sleep(100); // the other clients' pace, not a wait for anything
    }
    int opened = trickle.get(30, TimeUnit.SECONDS);
    System.out.printf(
        "%d slow bodies (%d connections): %d requests served, the slowest in %d ms%n",
        crowd, opened, served, worst);
    assertTrue(served >= 10, "only " + served + " requests served in the window");
    // Served as they should be, the slowest took 0.3-0.8 s on a loaded 2-core machine; starved
    // (no lane bound and no rate floor), one request was served in the window, after 4.7 s.
    assertTrue(
        worst < 3_000,
        "a request took "
            + worst
            + " ms while "
            + crowd
            + " slow bodies trickled ("
            + opened
            + ")");
  }

  @Test
  void aStalledOrTricklingBodyIsDroppedAndSaysWhy() throws Exception {
    try (ServerFixture t =
        new ServerFixture(
            ServerOptions.fromEnvironment().withToken(null).withBodyLimits(16, 500, 1024))) {
      // Stalled: half a body, then nothing.
      long t0 = System.nanoTime();
      try (Socket s = new Socket("127.0.0.1", t.port)) {
        s.setSoTimeout(10_000);
        String h =
            "POST /viewParams HTTP/1.1\r\nHost: localhost\r\nContent-Type: application/json\r\n"
                + "Content-Length: 20\r\nConnection: close\r\n\r\n{\"zoom\":";
        s.getOutputStream().write(ascii(h));
        RawHttp.Response r = RawHttp.read(s.getInputStream());
        assertEquals(408, r.status(), r.text());
        assertTrue(ServerFixture.json(r).has("error"));
      }
      assertTrue((System.nanoTime() - t0) / 1e9 < 5, "answered after the idle timeout");
      assertEquals(200, RawHttp.get(t.port, "/info").status());
    }
    // Trickling: a byte every 100 ms is 10 bytes/s, under 1024. The idle timeout is longer here,
    // so that a writer a busy machine holds back for half a second is not dropped as stalled.
    try (ServerFixture t =
        new ServerFixture(
            ServerOptions.fromEnvironment().withToken(null).withBodyLimits(16, 5_000, 1024))) {
      long t0 = System.nanoTime();
      try (Socket s = new Socket("127.0.0.1", t.port)) {
        s.setSoTimeout(10_000);
        String h =
            "POST /viewParams HTTP/1.1\r\nHost: localhost\r\nContent-Type: application/json\r\n"
                + "Content-Length: 5000\r\nConnection: close\r\n\r\n";
        s.getOutputStream().write(ascii(h));
        CompletableFuture<Void> w =
            CompletableFuture.runAsync(
                () -> {
                  try {
                    for (int i = 0; i < 100; i++) {
                      s.getOutputStream().write(' ');
                      Thread.sleep(100); // the trickle's pace is the behaviour under test
                    }
                  } catch (IOException | InterruptedException e) {
                    // refused: stop
                  }
                });
        RawHttp.Response r = RawHttp.read(s.getInputStream());
        double seconds = (System.nanoTime() - t0) / 1e9;
        assertEquals(408, r.status(), r.text());
        assertTrue(ServerFixture.json(r).get("error").asText().contains("slower"), r.text());
        assertTrue(seconds < 5, "a trickle was refused after " + seconds + " s");
        s.close();
        w.get(15, TimeUnit.SECONDS);
      }
      assertEquals(200, RawHttp.get(t.port, "/info").status());
    }
  }

  @Test
  void bodiesBeyondTheBoundAreRefusedAtOnceAndOthersServed() throws Exception {
    try (ServerFixture t =
        new ServerFixture(
            ServerOptions.fromEnvironment().withToken(null).withBodyLimits(2, 5000, 0))) {
      List<Socket> slow = new ArrayList<>();
      try {
        for (int i = 0; i < 2; i++) {
          Socket s = new Socket("127.0.0.1", t.port);
          s.getOutputStream()
              .write(
                  ascii(
                      "POST /viewParams HTTP/1.1\r\nHost: localhost\r\nContent-Type:"
                          + " application/json\r\nContent-Length: 100\r\n\r\n{"));
          slow.add(s);
        }
        // Both hold their lane before another body is sent: one sent earlier would take the lane
        // of a slow one not read yet, which would then be refused in its place.
        Awaiting.until("both slow bodies are being read", () -> t.server.jsonBodiesReading() == 2);
        long t0 = System.nanoTime();
        RawHttp.Response r = postZoom(t.port);
        assertEquals(503, r.status(), r.text());
        assertTrue(ServerFixture.json(r).get("error").asText().contains("request bodies"));
        // A body waiting for a lane would wait for the 5 s idle timeout to free one.
        assertTrue((System.nanoTime() - t0) / 1e6 < 2_500, "refused at once");
        assertEquals(200, RawHttp.get(t.port, "/info").status());
      } finally {
        for (Socket s : slow) {
          s.close();
        }
      }
      // Once they are gone, bodies are read again.
      Awaiting.until("bodies are read again", () -> postZoom(t.port).status() == 200);
    }
  }

  /** A small parameter change; an {@link IOException} is a test failure. */
  private static RawHttp.Response postZoom(int port) {
    try {
      return RawHttp.postJson(port, "/viewParams", "{\"zoom\": 0.2}");
    } catch (IOException e) {
      throw new UncheckedIOException(e);
    }
  }
}
