package org.leversc.fiji.volume.zarr;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.sun.net.httpserver.HttpExchange;
import com.sun.net.httpserver.HttpServer;
import java.io.IOException;
import java.io.OutputStream;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.time.Duration;
import java.util.concurrent.Executors;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;

/**
 * Range reads take the part they ask for and read no more: a 206 longer than the part is refused as
 * soon as it is, and of a server's whole value (a 200 answering a range request) only the part is
 * kept, the body read no further than the part's end.
 */
class HttpStoreRangesTest {

  /** What the large answers send (more than the tests may read of them). */
  static final int LARGE = 64 << 20;

  /** How many body bytes a read may take beyond what it asked for (a few socket reads). */
  static final long SLACK = 4 << 20;

  HttpServer server;
  String base;

  /** Byte {@code i} of every value served. */
  static byte at(long i) {
    return (byte) (i % 251);
  }

  static byte[] values(long from, int length) {
    byte[] out = new byte[length];
    for (int i = 0; i < length; i++) {
      out[i] = at(from + i);
    }
    return out;
  }

  /** Sends {@code total} bytes of the values, in blocks, until done or the reader hangs up. */
  private static void send(HttpExchange ex, int status, int total, boolean declared)
      throws IOException {
    ex.sendResponseHeaders(status, declared ? total : 0);
    try (OutputStream out = ex.getResponseBody()) {
      for (int at = 0; at < total; at += 1 << 16) {
        out.write(values(at, Math.min(1 << 16, total - at)));
      }
    } catch (IOException e) {
      // the reader hung up
    }
  }

  @BeforeEach
  void serve() throws IOException {
    server = HttpServer.create(new InetSocketAddress(InetAddress.getLoopbackAddress(), 0), 0);
    server.setExecutor(Executors.newCachedThreadPool());
    server.createContext(
        "/",
        ex -> {
          try (ex) {
            switch (ex.getRequestURI().getPath()) {
              case "/img/whole" -> send(ex, 200, LARGE, false); // ignores the Range header
              case "/img/whole-declared" -> send(ex, 200, LARGE, true);
              case "/img/small" -> send(ex, 200, 1000, true);
              case "/img/long-206" -> send(ex, 206, LARGE, false);
              case "/img/long-206-declared" -> send(ex, 206, LARGE, true);
              case "/img/short-206" -> send(ex, 206, 4, true);
              default -> ex.sendResponseHeaders(404, -1);
            }
          }
        });
    server.start();
    base = "http://127.0.0.1:" + server.getAddress().getPort() + "/img";
  }

  @AfterEach
  void stop() {
    server.stop(0);
  }

  /** A store whose reads are counted by {@code budget} (large enough never to refuse them). */
  private HttpStore store(FetchBudget budget) {
    ZarrLimits limits =
        ZarrLimits.DEFAULT.withTimeouts(Duration.ofSeconds(5), Duration.ofSeconds(30));
    return new HttpStore(base, ZarrAccess.unrestricted(limits).withBudget(budget));
  }

  private static FetchBudget counting() {
    return new FetchBudget(1L << 40, Duration.ofMinutes(5), "");
  }

  @Test
  void ofAWholeValueAnsweringARangeOnlyThePartIsKeptAndNoMoreRead() throws IOException {
    for (String key : new String[] {"whole", "whole-declared"}) {
      FetchBudget budget = counting();
      try (HttpStore store = store(budget)) {
        assertArrayEquals(values(100_000, 10), store.getRange(key, 100_000, 10), key);
      }
      assertTrue(budget.used() < 100_010 + SLACK, key + ": read " + budget.used() + " bytes");
    }
  }

  @Test
  void ofAWholeValueAnsweringASuffixTheLastBytesAreKept() throws IOException {
    try (HttpStore store = store(counting())) {
      assertArrayEquals(values(1000 - 37, 37), store.getSuffix("small", 37));
      assertArrayEquals(values(0, 1000), store.getSuffix("small", 1000));
      assertArrayEquals(values(990, 10), store.getRange("small", 990, 10));
    }
  }

  @Test
  void aWholeValueShorterThanTheRangeIsAnError() throws IOException {
    try (HttpStore store = store(counting())) {
      IOException range = assertThrows(IOException.class, () -> store.getRange("small", 995, 10));
      assertTrue(
          range.getMessage().contains("holds 1000 bytes, not the range bytes=995-1004"),
          range.getMessage());
      IOException suffix = assertThrows(IOException.class, () -> store.getSuffix("small", 1001));
      assertTrue(
          suffix.getMessage().contains("holds 1000 bytes, not the range bytes=-1001"),
          suffix.getMessage());
    }
  }

  @Test
  void aPartialAnswerLongerThanTheRangeIsRefusedAsSoonAsItIs() throws IOException {
    for (String key : new String[] {"long-206", "long-206-declared"}) {
      FetchBudget budget = counting();
      try (HttpStore store = store(budget)) {
        IOException e = assertThrows(IOException.class, () -> store.getRange(key, 0, 10));
        assertTrue(
            e.getMessage().contains("answered more than 10 bytes for the range bytes=0-9"),
            e.getMessage());
        assertTrue(e.getMessage().contains(base + "/" + key), e.getMessage());
      }
      assertTrue(budget.used() < SLACK, key + ": read " + budget.used() + " bytes");
    }
  }

  @Test
  void aPartialAnswerShorterThanTheRangeIsAnError() throws IOException {
    try (HttpStore store = store(counting())) {
      IOException e = assertThrows(IOException.class, () -> store.getRange("short-206", 0, 10));
      assertTrue(
          e.getMessage().contains("answered 4 bytes for the range bytes=0-9 (10)"), e.getMessage());
    }
  }
}
