package org.leversc.fiji.volume.zarr;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.sun.net.httpserver.HttpServer;
import java.io.IOException;
import java.io.OutputStream;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.time.Duration;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicInteger;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;

/**
 * An http store takes bodies whole, and its requests of one open together within a {@link
 * FetchBudget}.
 */
class FetchBudgetTest {

  HttpServer server;
  String base;
  final AtomicInteger requests = new AtomicInteger();
  final CountDownLatch slowAsked = new CountDownLatch(1);
  final CountDownLatch stop = new CountDownLatch(1);

  @BeforeEach
  void serve() throws IOException {
    server = HttpServer.create(new InetSocketAddress(InetAddress.getLoopbackAddress(), 0), 0);
    server.createContext(
        "/",
        exchange -> {
          requests.incrementAndGet();
          try (exchange) {
            if (exchange.getRequestURI().getPath().endsWith("/slow")) {
              // A body that never finishes: sent a byte at a time until the test ends.
              exchange.sendResponseHeaders(200, 1 << 20);
              slowAsked.countDown();
              try (OutputStream out = exchange.getResponseBody()) {
                while (!stop.await(20, TimeUnit.MILLISECONDS)) {
                  out.write('x');
                  out.flush();
                }
              } catch (IOException | InterruptedException e) {
                // the reader hung up
              }
              return;
            }
            String path = exchange.getRequestURI().getPath();
            if (path.contains("/large")) {
              // 20 MiB of a pattern, declared or (chunked) not.
              byte[] large = new byte[20 << 20];
              for (int i = 0; i < large.length; i++) {
                large[i] = (byte) (i * 31 + (i >> 16));
              }
              exchange.sendResponseHeaders(200, path.endsWith("chunked") ? 0 : large.length);
              try (OutputStream out = exchange.getResponseBody()) {
                out.write(large);
              }
              return;
            }
            byte[] body = new byte[10_000];
            exchange.sendResponseHeaders(200, body.length);
            try (OutputStream out = exchange.getResponseBody()) {
              out.write(body);
            }
          }
        });
    server.start();
    base = "http://127.0.0.1:" + server.getAddress().getPort() + "/store";
  }

  @AfterEach
  void close() {
    stop.countDown();
    server.stop(0);
  }

  private static ZarrAccess access(FetchBudget budget) {
    return ZarrAccess.unrestricted(
            ZarrLimits.DEFAULT.withTimeouts(Duration.ofSeconds(5), Duration.ofSeconds(30)))
        .withBudget(budget);
  }

  @Test
  void requestsThatTogetherExceedTheBudgetAreRefusedAndLaterOnesNotSent() throws IOException {
    FetchBudget budget = new FetchBudget(25_000, Duration.ofMinutes(1), "the flag");
    try (HttpStore store = new HttpStore(base, access(budget))) {
      store.get("a");
      store.get("b");
      FetchBudget.Exceeded e = assertThrows(FetchBudget.Exceeded.class, () -> store.get("c"));
      assertTrue(
          e.getMessage().contains("budget of 25000 bytes (the flag changes it)"), e.getMessage());
      int sent = requests.get();
      assertThrows(FetchBudget.Exceeded.class, () -> store.get("d"));
      assertThrows(FetchBudget.Exceeded.class, store::finishOpen);
      assertEquals(sent, requests.get(), "a request was sent past the budget");
      // Released (the image is shown): reads are bounded per request only.
      budget.release();
      for (int i = 0; i < 5; i++) {
        assertEquals(10_000, store.get("v" + i).length);
      }
      store.finishOpen();
    }
  }

  @Test
  void largeBodiesArriveWholeDeclaredOrNot() throws IOException {
    try (HttpStore store = new HttpStore(base, access(FetchBudget.NONE))) {
      for (String key : new String[] {"large", "large-chunked"}) {
        byte[] b = store.get(key, 32 << 20);
        assertEquals(20 << 20, b.length, key);
        for (int i = 0; i < b.length; i += 4093) {
          assertEquals((byte) (i * 31 + (i >> 16)), b[i], key + " at " + i);
        }
        assertEquals((byte) ((b.length - 1) * 31 + ((b.length - 1) >> 16)), b[b.length - 1], key);
      }
    }
  }

  @Test
  void cancellingTheBudgetAbortsAFetchInFlight() throws Exception {
    FetchBudget budget = new FetchBudget(1 << 30, Duration.ofMinutes(1), "");
    try (HttpStore store = new HttpStore(base, access(budget))) {
      CompletableFuture<byte[]> slow =
          CompletableFuture.supplyAsync(
              () -> {
                try {
                  return store.get("slow");
                } catch (IOException e) {
                  throw new java.io.UncheckedIOException(e);
                }
              });
      assertTrue(slowAsked.await(20, TimeUnit.SECONDS));
      long t0 = System.nanoTime();
      budget.cancel("superseded");
      ExecutionException e =
          assertThrows(ExecutionException.class, () -> slow.get(20, TimeUnit.SECONDS));
      long ms = (System.nanoTime() - t0) / 1_000_000;
      assertTrue(e.getCause().getMessage().contains("superseded"), e.getCause().getMessage());
      assertTrue(ms < 5_000, "the fetch ran on for " + ms + " ms");
      assertThrows(FetchBudget.Exceeded.class, () -> store.get("after"));
    }
  }

  @Test
  void aRequestGivenWhatIsLeftEndsNoEarlierThanTheOpensDeadline() {
    // Rounded down, what is left would end a request up to a millisecond before the open's time
    // is up, and its timeout would read as the request's own rather than the open's.
    for (int i = 0; i < 20; i++) {
      long t0 = System.nanoTime();
      FetchBudget budget = new FetchBudget(1 << 30, Duration.ofMillis(300), "");
      long left = budget.millisLeft();
      long after = System.nanoTime();
      assertTrue(
          after + left * 1_000_000 - (t0 + 300_000_000) >= 0,
          left + " ms left ends " + (t0 + 300_000_000 - after - left * 1_000_000) + " ns early");
    }
  }

  @Test
  void anOpensTimeBoundsItsRequests() throws IOException {
    // Several opens: the request's timeout and the open's deadline end within a millisecond of
    // each other, and the answer must name the open's time every time, not the request's.
    for (int i = 0; i < 6; i++) {
      FetchBudget budget = new FetchBudget(1 << 30, Duration.ofMillis(150), "");
      try (HttpStore store = new HttpStore(base, access(budget))) {
        long t0 = System.nanoTime();
        IOException e = assertThrows(IOException.class, () -> store.get("slow"));
        long ms = (System.nanoTime() - t0) / 1_000_000;
        assertInstanceOf(FetchBudget.Exceeded.class, e, e.getMessage());
        assertTrue(e.getMessage().contains("longer than its 150 ms"), e.getMessage());
        assertTrue(ms < 10_000, ms + " ms (the read timeout is 30 s)");
      }
    }
  }
}
