package org.leversc.fiji.volume.multires;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import java.util.Set;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.CountDownLatch;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;
import org.leversc.fiji.Awaiting;

class BrickCacheTest {

  private final List<AutoCloseable> open = new ArrayList<>();

  @AfterEach
  void closeAll() throws Exception {
    for (AutoCloseable c : open) {
      c.close();
    }
  }

  /** A 4-level pyramid of 160×128×64 (level 0: 5×4×2 bricks), full bricks left of x = 120. */
  private static TestPyramids.Instrumented source() {
    return new TestPyramids.Instrumented(
        TestPyramids.pyramid(new int[] {160, 128, 64}, 1, 1, 4, true));
  }

  private BrickCache cache(TestPyramids.Instrumented src, long budget, int threads, long retry)
      throws IOException {
    MultiResolutionImage img = MultiResolutionImage.open(src, new CacheBudgets(1 << 20, 64L << 20));
    open.add(img);
    BrickCache c = new BrickCache(img.cache().reader(), budget, threads, retry);
    open.add(c);
    src.reads.set(0);
    src.readsByBox.clear();
    src.order.clear();
    return c;
  }

  /** Level-0 bricks with data (x < 96), in a fixed order. */
  private static List<BrickKey> fullBricks() {
    List<BrickKey> out = new ArrayList<>();
    for (int bz = 0; bz < 2; bz++) {
      for (int by = 0; by < 4; by++) {
        for (int bx = 0; bx < 3; bx++) {
          out.add(new BrickKey(0, 0, bx, by, bz));
        }
      }
    }
    return out;
  }

  private static void awaitLoaded(BrickCache c, List<BrickKey> keys) {
    for (BrickKey k : keys) {
      Awaiting.until(
          k + " arrives",
          () -> c.state(k) == BrickCache.State.LOADED || c.state(k) == BrickCache.State.FAILED,
          () -> c.state(k) + ", " + c.stats());
    }
  }

  private static void awaitIdle(BrickCache c) {
    Awaiting.until(
        "the cache settles",
        () -> c.stats().loading() == 0 && (c.stats().queued() == 0 || c.budgetBinds()),
        () -> "" + c.stats());
  }

  @Test
  void requestedBricksLoadInTheBackgroundAndPeekNeverReads() throws Exception {
    TestPyramids.Instrumented src = source();
    BrickCache c = cache(src, 64L << 20, 2, 1000);
    List<BrickKey> keys = fullBricks();
    for (BrickKey k : keys) {
      assertNull(c.peek(k));
    }
    assertEquals(0, src.reads.get(), "peek does no I/O");
    Set<BrickKey> heard = ConcurrentHashMap.newKeySet();
    c.addListener(heard::add);
    c.request(keys);
    awaitLoaded(c, keys);
    for (BrickKey k : keys) {
      Brick b = c.peek(k);
      assertNotNull(b);
      assertEquals(k, b.key());
      assertEquals(1, src.readsOf(k), "each brick read once");
    }
    Awaiting.until("listeners hear every brick", () -> heard.size() >= keys.size());
    assertEquals(Set.copyOf(keys), heard, "listeners hear every brick that arrives");
    c.request(keys);
    assertEquals(0, c.stats().queued(), "nothing queued for loaded bricks");
    awaitIdle(c);
    assertEquals(keys.size(), src.reads.get(), "loaded bricks are not read again");
  }

  @Test
  void loadsGoNearestFirstInRequestOrder() throws Exception {
    TestPyramids.Instrumented src = source();
    BrickCache c = cache(src, 64L << 20, 1, 1000);
    CountDownLatch gate = new CountDownLatch(1);
    src.gate = gate;
    BrickKey first = new BrickKey(3, 0, 0, 0, 0);
    c.request(List.of(first));
    awaitState(c, first, BrickCache.State.LOADING);
    List<BrickKey> keys = new ArrayList<>(fullBricks());
    java.util.Collections.shuffle(keys, new Random(3));
    c.request(keys);
    src.gate = null;
    gate.countDown();
    awaitLoaded(c, keys);
    List<String> want = new ArrayList<>();
    want.add(TestPyramids.Instrumented.box(first));
    for (BrickKey k : keys) {
      want.add(TestPyramids.Instrumented.box(k));
    }
    assertEquals(want, src.order, "one loader reads in request order");
  }

  private static void awaitState(BrickCache c, BrickKey k, BrickCache.State s) {
    Awaiting.until(k + " is " + s, () -> c.state(k) == s, () -> "" + c.state(k));
  }

  @Test
  void aSupersededRequestDropsItsQueuedLoadsButNotTheOneLoading() throws Exception {
    TestPyramids.Instrumented src = source();
    BrickCache c = cache(src, 64L << 20, 1, 1000);
    CountDownLatch gate = new CountDownLatch(1);
    src.gate = gate;
    List<BrickKey> a = fullBricks().subList(0, 12);
    List<BrickKey> b = fullBricks().subList(12, 24);
    c.request(a);
    awaitState(c, a.get(0), BrickCache.State.LOADING);
    assertEquals(BrickCache.State.QUEUED, c.state(a.get(1)));
    c.request(b);
    assertEquals(BrickCache.State.LOADING, c.state(a.get(0)), "a load in progress goes on");
    assertEquals(BrickCache.State.ABSENT, c.state(a.get(1)), "queued loads of A are dropped");
    src.gate = null;
    gate.countDown();
    awaitLoaded(c, b);
    awaitIdle(c);
    assertNotNull(c.peek(a.get(0)), "the brick that was loading is kept");
    for (BrickKey k : a.subList(1, a.size())) {
      assertEquals(0, src.readsOf(k), k + " was dropped before it was read");
    }
  }

  @Test
  void noBrickOfTheLatestRequestIsLostUnderFastViewChanges() throws Exception {
    TestPyramids.Instrumented src = source();
    BrickCache c = cache(src, 64L << 20, 3, 1000);
    // Every brick of every level, in random views of 20 bricks.
    List<BrickKey> all = new ArrayList<>();
    BrickGrid g = c.reader().grid();
    for (int l = 0; l < g.levels(); l++) {
      for (int bz = 0; bz < g.bricks(l, 2); bz++) {
        for (int by = 0; by < g.bricks(l, 1); by++) {
          for (int bx = 0; bx < g.bricks(l, 0); bx++) {
            all.add(new BrickKey(l, 0, bx, by, bz));
          }
        }
      }
    }
    Random r = new Random(11);
    List<BrickKey> last = null;
    long end = System.nanoTime() + 3_000_000_000L;
    for (int i = 0; i < 400 && System.nanoTime() < end; i++) {
      List<BrickKey> view = new ArrayList<>(all);
      java.util.Collections.shuffle(view, r);
      view = view.subList(0, 20);
      c.request(view);
      for (BrickKey k : view) {
        assertFalse(c.state(k) == BrickCache.State.ABSENT, k + " of the latest request was lost");
      }
      last = view;
      if (i % 3 == 0) {
        Thread.sleep(1); // the view changes fast, but lets the loaders run: the behaviour tested
      }
    }
    awaitLoaded(c, last);
    for (BrickKey k : last) {
      assertEquals(BrickCache.State.LOADED, c.state(k));
    }
    assertTrue(c.errors().isEmpty());
  }

  @Test
  void leastRecentlyUsedBricksAreEvictedUnderTheBudget() throws Exception {
    TestPyramids.Instrumented src = source();
    long brick = BrickCache.EMPTY_COST * 0 + 34L * 34 * 34 * 2 + 64 + 128;
    BrickCache c = cache(src, 3 * brick, 1, 1000);
    List<BrickKey> keys = fullBricks();
    for (int i = 0; i < 5; i++) {
      c.request(List.of(keys.get(i)));
      awaitLoaded(c, List.of(keys.get(i)));
      assertTrue(c.stats().loadedBytes() <= c.budgetBytes(), "never over the budget");
    }
    assertNull(c.peek(keys.get(0)));
    assertNull(c.peek(keys.get(1)));
    for (int i = 2; i < 5; i++) {
      assertNotNull(c.peek(keys.get(i)), "the three most recent stay");
    }
    assertEquals(2, c.stats().evictions());
    assertEquals(List.of(keys.get(2), keys.get(3), keys.get(4)), c.loadedKeys());
  }

  @Test
  void aRequestLargerThanTheBudgetLoadsItsNearestBricksAndSaysTheBudgetBinds() throws Exception {
    TestPyramids.Instrumented src = source();
    long brick = 34L * 34 * 34 * 2 + 64 + 128;
    BrickCache c = cache(src, 2 * brick + 100, 2, 1000);
    assertEquals(2, c.fullBricksWithin(), "what a frame may request and still complete");
    List<BrickKey> keys = fullBricks().subList(0, 6);
    c.request(keys);
    awaitLoaded(c, keys.subList(0, 2));
    awaitIdle(c);
    assertTrue(c.budgetBinds());
    assertNotNull(c.peek(keys.get(0)));
    assertNotNull(c.peek(keys.get(1)));
    for (BrickKey k : keys.subList(2, 6)) {
      assertEquals(BrickCache.State.QUEUED, c.state(k), "not loaded, but still queued");
    }
    assertTrue(c.stats().loadedBytes() <= c.budgetBytes());
    // The view moves on: the new request evicts the old bricks.
    c.request(keys.subList(4, 6));
    awaitLoaded(c, keys.subList(4, 6));
    assertFalse(c.budgetBinds());
    assertNull(c.peek(keys.get(0)));
  }

  @Test
  void emptyBricksCostAlmostNothingAndAreRemembered() throws Exception {
    TestPyramids.Instrumented src = source();
    long brick = 34L * 34 * 34 * 2 + 64 + 128;
    BrickCache c = cache(src, brick + 40 * BrickCache.EMPTY_COST, 2, 1000);
    List<BrickKey> empty = new ArrayList<>();
    for (int bz = 0; bz < 2; bz++) {
      for (int by = 0; by < 4; by++) {
        empty.add(new BrickKey(0, 0, 4, by, bz)); // x 128…159: no data
      }
    }
    c.request(empty);
    awaitLoaded(c, empty);
    for (BrickKey k : empty) {
      assertTrue(c.peek(k).empty());
    }
    assertEquals(8 * BrickCache.EMPTY_COST, c.stats().loadedBytes());
    c.request(empty);
    assertEquals(0, c.stats().queued(), "nothing queued for remembered empty bricks");
    awaitIdle(c);
    assertEquals(8, src.reads.get(), "empty bricks are not read again");
  }

  @Test
  void aFailedBrickIsReportedAndNotRetriedInAHotLoop() throws Exception {
    TestPyramids.Instrumented src = source();
    BrickCache c = cache(src, 64L << 20, 2, 60_000);
    BrickKey bad = new BrickKey(0, 0, 1, 1, 0);
    BrickKey good = new BrickKey(0, 0, 0, 0, 0);
    src.failing.add(TestPyramids.Instrumented.box(bad));
    Set<BrickKey> heard = ConcurrentHashMap.newKeySet();
    c.addListener(heard::add);
    long end = System.nanoTime() + 500_000_000L;
    int requests = 0;
    while (System.nanoTime() < end && requests < 500) {
      c.request(List.of(bad, good));
      requests++;
      Thread.sleep(1); // a frame's requests, repeated over half a second: the behaviour tested
    }
    awaitLoaded(c, List.of(bad, good));
    assertEquals(1, src.readsOf(bad), requests + " requests, one read");
    assertEquals(BrickCache.State.FAILED, c.state(bad));
    assertNull(c.peek(bad));
    assertNotNull(c.peek(good), "the rest still loads");
    assertTrue(heard.contains(bad), "listeners hear failures too");
    assertEquals(1, c.errors().size());
    String msg = c.errors().get(0).message();
    assertTrue(msg.contains("level 0") && msg.contains("corrupt"), msg);
    assertThrows(IOException.class, () -> c.load(bad), "an explicit load tries again and says why");
    assertEquals(2, c.errors().get(0).attempts());
  }

  @Test
  void aFailedBrickIsRetriedAfterItsBackOff() throws Exception {
    TestPyramids.Instrumented src = source();
    BrickCache c = cache(src, 64L << 20, 1, 50);
    BrickKey k = new BrickKey(0, 0, 0, 0, 0);
    src.failing.add(TestPyramids.Instrumented.box(k));
    long t0 = System.nanoTime();
    c.request(List.of(k));
    awaitLoaded(c, List.of(k));
    assertEquals(BrickCache.State.FAILED, c.state(k));
    src.failing.clear(); // the chunk is back (a network error passed)
    Awaiting.until(
        "a request retries the brick",
        () -> {
          c.request(List.of(k));
          return c.state(k) != BrickCache.State.FAILED;
        });
    assertTrue((System.nanoTime() - t0) / 1e6 >= 50, "retried only after its back-off");
    awaitState(c, k, BrickCache.State.LOADED);
    assertTrue(c.errors().isEmpty(), "a brick that loads is no longer an error");
  }

  @Test
  void aFailedBrickCountsAsFailedWhileItsRetryRunsUntilItLoads() throws Exception {
    TestPyramids.Instrumented src = source();
    BrickCache c = cache(src, 64L << 20, 1, 0);
    BrickKey k = new BrickKey(0, 0, 0, 0, 0);
    src.failing.add(TestPyramids.Instrumented.box(k));
    c.request(List.of(k));
    awaitLoaded(c, List.of(k));
    assertTrue(c.hasFailed(k));
    src.failing.clear();
    CountDownLatch gate = new CountDownLatch(1);
    src.gate = gate; // the retry's read holds
    c.request(List.of(k));
    assertTrue(c.state(k) != BrickCache.State.FAILED, "retried: " + c.state(k));
    assertTrue(c.hasFailed(k), "a frame still counts it as settled");
    gate.countDown();
    awaitState(c, k, BrickCache.State.LOADED);
    assertFalse(c.hasFailed(k));
  }

  @Test
  void loadBlocksAndReturnsWhatTheReaderReads() throws Exception {
    TestPyramids.Instrumented src = source();
    BrickCache c = cache(src, 64L << 20, 1, 1000);
    BrickKey k = new BrickKey(1, 0, 1, 1, 0);
    Brick b = c.load(k);
    Brick direct = c.reader().read(k);
    assertEquals(direct.maxStored()[0], b.maxStored()[0]);
    assertTrue(java.util.Arrays.equals(direct.data()[0], b.data()[0]));
    assertEquals(b, c.peek(k));
    assertEquals(b, c.load(k), "loaded: no second read");
  }

  @Test
  void closeStopsTheLoaderThreads() throws Exception {
    TestPyramids.Instrumented src = source();
    BrickCache c = cache(src, 64L << 20, 3, 1000);
    CountDownLatch gate = new CountDownLatch(1);
    src.gate = gate;
    c.request(fullBricks());
    Awaiting.until(
        "the three loaders are held in their reads",
        () -> c.stats().loading() == 3,
        () -> "" + c.stats());
    assertFalse(c.stopped());
    c.close();
    gate.countDown();
    assertTrue(c.stopped(), "close waits for the loaders to end");
    assertEquals(0, c.stats().loaded());
    c.request(fullBricks());
    assertThrows(IllegalStateException.class, () -> c.load(fullBricks().get(0)));
    for (Thread t : Thread.getAllStackTraces().keySet()) {
      assertFalse(
          t.getName().startsWith("leversc-brick-loader-") && t.isAlive() && !t.isDaemon(),
          "loader threads are daemons");
    }
  }
}
