package org.leversc.fiji.volume.cache;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.util.List;
import java.util.Map;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicInteger;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;

/** The generic weighed, single-flight loader cache that chunks and bricks are kept in. */
class LoaderCacheTest {

  private LoaderCache<String, byte[]> cache;

  @AfterEach
  void close() {
    if (cache != null) {
      cache.close();
    }
  }

  /** Values of the key's length in bytes; each load counted per key. */
  private final Map<String, AtomicInteger> loads = new ConcurrentHashMap<>();

  private byte[] value(String key) {
    loads.computeIfAbsent(key, k -> new AtomicInteger()).incrementAndGet();
    return new byte[Integer.parseInt(key.substring(1))];
  }

  private LoaderCache<String, byte[]> cache(long budget, int threads, long retryMillis) {
    cache =
        new LoaderCache<>(
            "test-loader",
            this::value,
            (k, v) -> v.length,
            k -> "value " + k,
            budget,
            0,
            threads,
            retryMillis);
    return cache;
  }

  private static void awaitLoaded(LoaderCache<String, ?> c, String key) throws Exception {
    CountDownLatch done = new CountDownLatch(1);
    c.addListener(k -> done.countDown());
    if (c.state(key) != LoaderCache.State.LOADED) {
      assertTrue(done.await(10, TimeUnit.SECONDS), key + " loads");
    }
  }

  @Test
  void entriesWeighWhatTheWeigherSaysAndTheLeastRecentlyUsedGoFirst() throws IOException {
    LoaderCache<String, byte[]> c = cache(100, 0, 0);
    c.get("a40");
    c.get("b30");
    c.get("c20");
    assertEquals(90, c.stats().loadedBytes());
    c.get("a40"); // a is now the most recently used
    c.get("d30"); // 120 > 100: the least recently used (b) goes
    assertEquals(List.of("c20", "a40", "d30"), c.loadedKeys());
    assertNull(c.peek("b30"));
    assertEquals(90, c.stats().loadedBytes());
    assertEquals(1, c.stats().evictions());
    assertEquals(150, c.get("e150").length, "heavier than the budget: returned, not kept");
    assertEquals(LoaderCache.State.ABSENT, c.state("e150"));
    assertEquals(List.of("c20", "a40", "d30"), c.loadedKeys(), "and nothing evicted for it");
  }

  @Test
  void oneKeyIsLoadedOnceWhateverTheNumberOfThreadsAskingForIt() throws Exception {
    LoaderCache<String, byte[]> c = cache(1000, 0, 0);
    CountDownLatch inLoad = new CountDownLatch(1);
    CountDownLatch release = new CountDownLatch(1);
    AtomicInteger calls = new AtomicInteger();
    LoaderCache.Loader<String, byte[]> slow =
        k -> {
          calls.incrementAndGet();
          inLoad.countDown();
          try {
            release.await(10, TimeUnit.SECONDS);
          } catch (InterruptedException e) {
            throw new IOException(e);
          }
          return new byte[7];
        };
    byte[][] got = new byte[4][];
    Thread[] threads = new Thread[4];
    for (int i = 0; i < threads.length; i++) {
      int n = i;
      threads[i] =
          new Thread(
              () -> {
                try {
                  got[n] = c.get("k7", slow);
                } catch (IOException e) {
                  throw new IllegalStateException(e);
                }
              });
      threads[i].start();
      if (i == 0) {
        assertTrue(inLoad.await(10, TimeUnit.SECONDS));
        assertEquals(LoaderCache.State.LOADING, c.state("k7"));
      }
    }
    release.countDown();
    for (Thread t : threads) {
      t.join(10_000);
    }
    assertEquals(1, calls.get(), "loaded once");
    for (byte[] g : got) {
      assertSame(got[0], g, "every caller got the one value");
    }
    assertEquals(1, c.stats().reads());
  }

  @Test
  void requestsLoadInTheBackgroundInTheirOrderAndProtectWhatTheyName() throws Exception {
    LoaderCache<String, byte[]> c = cache(100, 1, 0);
    c.get("x60");
    c.request(List.of("x60", "y30"));
    awaitLoaded(c, "y30");
    assertEquals(LoaderCache.State.LOADED, c.state("y30"));
    // z needs room: x and y are wanted by the latest request, so z cannot be kept.
    c.get("z20");
    assertEquals(LoaderCache.State.LOADED, c.state("x60"));
    assertEquals(LoaderCache.State.LOADED, c.state("y30"));
    assertEquals(LoaderCache.State.ABSENT, c.state("z20"));
    c.request(List.of("y30"));
    c.get("z20"); // x is no longer protected
    assertEquals(LoaderCache.State.ABSENT, c.state("x60"));
    assertEquals(LoaderCache.State.LOADED, c.state("z20"));
  }

  @Test
  void aFailureBacksOffRequestsButIsNotKeptForEver() throws Exception {
    AtomicInteger attempts = new AtomicInteger();
    cache =
        new LoaderCache<>(
            "test-loader",
            k -> {
              if (attempts.incrementAndGet() < 3) {
                throw new IOException("chunk " + k + " is damaged (test)");
              }
              return new byte[5];
            },
            (k, v) -> v.length,
            k -> "value " + k,
            100,
            0,
            1,
            60_000);
    LoaderCache<String, byte[]> c = cache;
    IOException e = assertThrows(IOException.class, () -> c.get("bad"));
    assertTrue(e.getMessage().contains("damaged"), e.getMessage());
    assertEquals(LoaderCache.State.FAILED, c.state("bad"));
    assertEquals(1, c.errors().size());
    assertTrue(c.errors().get(0).message().contains("damaged"));
    c.request(List.of("bad"));
    assertEquals(LoaderCache.State.FAILED, c.state("bad"), "not queued within its back-off");
    assertThrows(IOException.class, () -> c.get("bad"), "a get tries again");
    assertEquals(2, c.errors().get(0).attempts());
    assertArrayEquals(new byte[5], c.get("bad"), "and once it reads, it is kept");
    assertEquals(LoaderCache.State.LOADED, c.state("bad"));
    assertTrue(c.errors().isEmpty(), "the failure is forgotten");
  }

  @Test
  void aFailedBackgroundLoadIsQueuedAgainOnceItsBackOffHasPassed() throws Exception {
    AtomicInteger attempts = new AtomicInteger();
    cache =
        new LoaderCache<>(
            "test-loader",
            k -> {
              if (attempts.incrementAndGet() == 1) {
                throw new IOException("first read fails (test)");
              }
              return new byte[5];
            },
            (k, v) -> v.length,
            k -> "value " + k,
            100,
            10,
            1,
            0);
    LoaderCache<String, byte[]> c = cache;
    CountDownLatch heard = new CountDownLatch(1);
    c.addListener(k -> heard.countDown());
    c.request(List.of("k"));
    assertTrue(heard.await(10, TimeUnit.SECONDS));
    assertEquals(LoaderCache.State.FAILED, c.state("k"));
    c.request(List.of("k")); // the back-off (0 ms) has passed
    awaitLoaded(c, "k");
    assertEquals(LoaderCache.State.LOADED, c.state("k"));
  }

  @Test
  void closeStopsTheLoaderThreadsAndDropsEveryValue() throws Exception {
    LoaderCache<String, byte[]> c = cache(1000, 3, 0);
    c.request(List.of("a10", "b20"));
    awaitLoaded(c, "b20");
    c.close();
    assertTrue(c.stopped(), "every loader thread ended");
    assertNull(c.peek("a10"));
    assertEquals(0, c.stats().loadedBytes());
    assertThrows(IllegalStateException.class, () -> c.get("a10"));
    c.request(List.of("c30")); // does nothing
    assertEquals(LoaderCache.State.ABSENT, c.state("c30"));
  }
}
