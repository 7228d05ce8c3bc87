package org.leversc.fiji.volume.multires;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.util.List;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.Semaphore;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.concurrent.atomic.AtomicLong;
import java.util.function.DoubleToIntFunction;
import org.junit.jupiter.api.Test;
import org.leversc.fiji.volume.ChannelInfo;
import org.leversc.fiji.volume.StoredVolumes;
import org.leversc.fiji.volume.Volume;

/**
 * An image without a pyramid, too large to preview at once under lowered limits: it opens after its
 * metadata and a sample, its preview fills in the background in bounded reads, the fill stops when
 * the image closes, and what cannot finish in a bounded time is refused at open.
 */
class LazyPreviewTest {

  private static final CacheBudgets BUDGETS = new CacheBudgets(64L << 20, 64L << 20);

  /** 128×128×64, one level: 4 preview units of 32×32×32 at maxSide 64, 2 channels, 2 points. */
  private static final int[] DIMS = {128, 128, 64};

  private static final PreviewLimits LIMITS = new PreviewLimits(64, 1L << 24, 16, 0);

  static InMemoryLevels singleLevel(int channels, int frames) {
    return new InMemoryLevels(
        "single",
        new int[][] {DIMS},
        new double[][] {{1, 1, 1}},
        channels,
        frames,
        new float[][][] {TestPyramids.blobs(DIMS, channels, frames, 11, true)},
        true,
        null);
  }

  /**
   * A source whose reads other than the open's level-0 sample (boxes of 32³) wait for a permit,
   * counting them and the largest box asked for.
   */
  static final class Gate extends ForwardingSource {
    final Semaphore permits = new Semaphore(0);
    final AtomicInteger entered = new AtomicInteger();
    final AtomicLong largest = new AtomicLong();
    final AtomicLong voxels = new AtomicLong();
    final List<Integer> times = new java.util.concurrent.CopyOnWriteArrayList<>();
    final Semaphore arrived = new Semaphore(0); // one permit per read that entered
    volatile CountDownLatch blocked = new CountDownLatch(1);

    Gate(MultiResolutionSource inner) {
      super(inner);
    }

    @Override
    public void read(int level, int time, int channel, int[] min, int[] size, float[] out)
        throws IOException {
      boolean sample = size[0] == 32 && size[1] == 32 && size[2] == 32;
      if (!sample) {
        entered.incrementAndGet();
        long n = (long) size[0] * size[1] * size[2];
        largest.accumulateAndGet(n, Math::max);
        voxels.addAndGet(n);
        times.add(time);
        arrived.release();
        blocked.countDown();
        try {
          permits.acquire();
        } catch (InterruptedException e) {
          throw new IOException("interrupted", e);
        }
      }
      inner.read(level, time, channel, min, size, out);
    }
  }

  @Test
  void openingReturnsBeforeThePreviewIsReadAndTheFillGivesTheDerivedLevel() throws Exception {
    Gate gate = new Gate(singleLevel(2, 2));
    try (MultiResolutionImage img = MultiResolutionImage.open(gate, BUDGETS, LIMITS)) {
      assertTrue(gate.blocked.await(30, TimeUnit.SECONDS), "the fill started reading");
      assertFalse(img.previewFilled(), "the open returned while the fill waits for its reads");
      assertEquals(0.0, img.previewFraction());
      Volume v = img.volume();
      assertEquals(64, v.sizeX());
      assertEquals(128, v.sourceGeometry().dim(0));
      Object before = v.frameIdentity(1);
      BrickKey unit = new BrickKey(1, 1, 1, 1, 0);
      assertFalse(img.previewReady(List.of(unit)));
      gate.permits.release(Integer.MAX_VALUE / 2);
      assertTrue(img.awaitPreviewFilled(30_000), "the fill finishes once its reads return");
      assertTrue(img.previewReady(List.of(unit)));
      assertNotSame(before, v.frameIdentity(1), "a renderer sees the arrays as changed");
      // The preview equals level 1 of the derived levels, stored under the image's mapping.
      DownsampledLevels derived = new DownsampledLevels(singleLevel(2, 2), 1);
      int[] d = derived.dims(1);
      float[] want = new float[d[0] * d[1] * d[2]];
      for (int t = 0; t < 2; t++) {
        for (int c = 0; c < 2; c++) {
          derived.read(1, t, c, new int[3], d, want);
          ChannelInfo ci = v.channelInfo().get(c);
          DoubleToIntFunction store = StoredVolumes.storing(ci);
          for (int i = 0; i < want.length; i++) {
            if (store.applyAsInt(want[i]) != v.raw(t, c, i)) {
              assertEquals(store.applyAsInt(want[i]), v.raw(t, c, i), "t " + t + " c " + c);
            }
          }
        }
      }
      // Bounded: no read held more than a slab of the source, and each voxel was read once.
      assertTrue(gate.largest.get() <= DownsampledLevels.SLAB_VALUES, "" + gate.largest);
      assertEquals(2L * 2 * DIMS[0] * DIMS[1] * DIMS[2], gate.voxels.get());
      assertTrue(img.volume().note().contains("background"), img.volume().note());
    }
  }

  @Test
  void closingStopsTheFillAndTheSourceIsNotReadAgain() throws Exception {
    Gate gate = new Gate(singleLevel(1, 4));
    gate.blocked = new CountDownLatch(MultiResolutionImage.FILL_THREADS);
    MultiResolutionImage img = MultiResolutionImage.open(gate, BUDGETS, LIMITS);
    assertTrue(gate.blocked.await(30, TimeUnit.SECONDS), "every worker waits in a read");
    img.close();
    int atClose = gate.entered.get();
    assertEquals(MultiResolutionImage.FILL_THREADS, atClose);
    for (Thread t : Thread.getAllStackTraces().keySet()) {
      if (t.getName().startsWith("leversc-preview-single")) {
        t.join(30_000);
        assertFalse(t.isAlive(), t.getName() + " stopped");
      }
    }
    gate.permits.release(1000);
    assertEquals(atClose, gate.entered.get(), "no read after the close");
    assertFalse(img.previewFilled());
  }

  @Test
  void whatAFrameSamplesIsFilledFirst() throws Exception {
    Gate gate = new Gate(singleLevel(1, 3));
    gate.blocked = new CountDownLatch(MultiResolutionImage.FILL_THREADS);
    try (MultiResolutionImage img = MultiResolutionImage.open(gate, BUDGETS, LIMITS)) {
      assertTrue(gate.blocked.await(30, TimeUnit.SECONDS), "both workers read time point 0");
      // A frame of the last time point samples one of its bricks: it and the bricks around it
      // (all four of that time point) come next.
      assertFalse(img.previewReady(List.of(new BrickKey(1, 2, 0, 1, 0))));
      // One read at a time, each let go once the one before entered the next: a worker takes
      // its next unit and enters its read with every other worker held, so the reads come in
      // the order the units were taken.
      gate.arrived.drainPermits();
      for (int i = 0; i < 4; i++) {
        gate.permits.release();
        assertTrue(gate.arrived.tryAcquire(30, TimeUnit.SECONDS), "read " + i + " entered");
      }
      gate.permits.release(1_000_000);
      assertTrue(img.awaitPreviewFilled(30_000));
      int held = MultiResolutionImage.FILL_THREADS;
      assertEquals(List.of(0, 0, 0, 0).subList(0, held), gate.times.subList(0, held));
      assertEquals(List.of(2, 2, 2, 2), gate.times.subList(held, held + 4), gate.times.toString());
      assertTrue(img.previewReady(List.of(new BrickKey(1, 2, 0, 1, 0))));
    }
  }

  @Test
  void theFillReadsOnlyOnceTheOpenIsFinishedAndNotWhereItIsRefused() throws Exception {
    java.util.concurrent.atomic.AtomicBoolean finished =
        new java.util.concurrent.atomic.AtomicBoolean();
    java.util.concurrent.atomic.AtomicInteger early =
        new java.util.concurrent.atomic.AtomicInteger();
    class Bounded extends ForwardingSource {
      final boolean refuse;

      Bounded(boolean refuse) {
        super(singleLevel(1, 1));
        this.refuse = refuse;
      }

      @Override
      public void finishOpen() throws IOException {
        if (refuse) {
          throw new IOException("opening this image fetches more than its budget (test)");
        }
        finished.set(true);
      }

      @Override
      public void read(int level, int time, int channel, int[] min, int[] size, float[] out)
          throws IOException {
        boolean sample = size[0] == 32 && size[1] == 32 && size[2] == 32;
        if (!sample && !finished.get()) {
          early.incrementAndGet();
        }
        inner.read(level, time, channel, min, size, out);
      }
    }
    IOException e =
        assertThrows(
            IOException.class, () -> MultiResolutionImage.open(new Bounded(true), BUDGETS, LIMITS));
    assertTrue(e.getMessage().contains("budget"), e.getMessage());
    try (MultiResolutionImage img =
        MultiResolutionImage.open(new Bounded(false), BUDGETS, LIMITS)) {
      assertTrue(img.awaitPreviewFilled(30_000));
    }
    assertEquals(0, early.get(), "no read of the fill before the open was finished");
  }

  /** A source whose level-0 reads of boxes at x = 0 fail: every time, or only the first time. */
  static final class Failing extends ForwardingSource {
    final boolean once;
    final java.util.Set<String> failed = java.util.concurrent.ConcurrentHashMap.newKeySet();

    Failing(MultiResolutionSource inner, boolean once) {
      super(inner);
      this.once = once;
    }

    @Override
    public void read(int level, int time, int channel, int[] min, int[] size, float[] out)
        throws IOException {
      boolean sample = size[0] == 32 && size[1] == 32 && size[2] == 32;
      String box = time + "/" + channel + "/" + java.util.Arrays.toString(min);
      if (!sample && level == 0 && min[0] == 0 && (failed.add(box) || !once)) {
        throw new IOException("chunk " + box + " of level 0 cannot be decoded (test)");
      }
      inner.read(level, time, channel, min, size, out);
    }
  }

  @Test
  void aReadThatFailsOnceIsReadAgainAndOneThatKeepsFailingIsReported() throws Exception {
    try (MultiResolutionImage img =
        MultiResolutionImage.open(new Failing(singleLevel(1, 1), true), BUDGETS, LIMITS)) {
      assertTrue(img.awaitPreviewFilled(30_000));
      assertEquals(null, img.errorSummary(), "read again, and then it was read");
      Volume v = img.volume();
      DownsampledLevels derived = new DownsampledLevels(singleLevel(1, 1), 1);
      float[] want = new float[64 * 64 * 32];
      derived.read(1, 0, 0, new int[3], new int[] {64, 64, 32}, want);
      DoubleToIntFunction store = StoredVolumes.storing(v.channelInfo().get(0));
      int at = 5 + 64 * (6 + 64 * 7); // in a unit at x = 0
      assertEquals(store.applyAsInt(want[at]), v.raw(0, 0, at));
    }
    try (MultiResolutionImage img =
        MultiResolutionImage.open(new Failing(singleLevel(1, 1), false), BUDGETS, LIMITS)) {
      assertTrue(img.awaitPreviewFilled(30_000), "a part that cannot be read is settled");
      String e = img.errorSummary();
      assertTrue(e != null && e.contains("preview") && e.contains("cannot be decoded"), e);
    }
  }

  @Test
  void aReadThatEndsInAnErrorIsSettledAndTheFillGoesOn() throws Exception {
    AtomicInteger thrown = new AtomicInteger();
    MultiResolutionSource oom =
        new ForwardingSource(singleLevel(1, 1)) {
          @Override
          public void read(int level, int time, int channel, int[] min, int[] size, float[] out)
              throws IOException {
            boolean sample = size[0] == 32 && size[1] == 32 && size[2] == 32;
            if (!sample && level == 0 && min[0] == 0) {
              thrown.incrementAndGet();
              throw new OutOfMemoryError("no room for the slab (test)");
            }
            inner.read(level, time, channel, min, size, out);
          }
        };
    try (MultiResolutionImage img = MultiResolutionImage.open(oom, BUDGETS, LIMITS)) {
      assertTrue(img.awaitPreviewFilled(30_000), "a unit whose read threw an Error is settled");
      String e = img.errorSummary();
      assertTrue(e != null && e.contains("no room for the slab"), e);
      assertTrue(thrown.get() >= 2, "the failing units were tried");
    }
  }

  @Test
  void aRangeGuessedBecauseNoSampleCouldBeReadIsReported() throws Exception {
    // Float values, no window in the metadata, and every box of the level-0 sample fails.
    MultiResolutionSource blind =
        new ForwardingSource(singleLevel(2, 1)) {
          @Override
          public SourceMetadata sourceMetadata() {
            return inner.sourceMetadata().withChannels(inner.channelInfo(), false);
          }

          @Override
          public void read(int level, int time, int channel, int[] min, int[] size, float[] out)
              throws IOException {
            if (Thread.currentThread().getName().startsWith("leversc-sample-")) {
              throw new IOException("sample box unreadable (test)");
            }
            inner.read(level, time, channel, min, size, out);
          }
        };
    try (MultiResolutionImage img = MultiResolutionImage.open(blind, BUDGETS, LIMITS)) {
      String e = img.errorSummary();
      assertTrue(e != null && e.contains("Channel 1 (0…1)") && e.contains("Channel 2"), e);
      assertTrue(e.contains("range is a guess"), e);
      assertTrue(img.awaitPreviewFilled(30_000));
    }
    try (MultiResolutionImage img = MultiResolutionImage.open(singleLevel(2, 1), BUDGETS, LIMITS)) {
      assertEquals(null, img.errorSummary(), "a sample that was read gives the range");
    }
  }

  @Test
  void aPreviewThatCannotBeDerivedInBoundedTimeIsRefusedNamingTheSizes() {
    PreviewLimits few = new PreviewLimits(64, 1L << 19, 16, 0);
    IllegalArgumentException e =
        assertThrows(
            IllegalArgumentException.class,
            () -> MultiResolutionImage.open(singleLevel(1, 1), BUDGETS, few));
    assertTrue(e.getMessage().contains("128×128×64"), e.getMessage());
    assertTrue(e.getMessage().contains("pyramid"), e.getMessage());
    PreviewLimits once = new PreviewLimits(64, 1L << 36, 3, 0);
    e =
        assertThrows(
            IllegalArgumentException.class,
            () -> MultiResolutionImage.open(singleLevel(1, 4), BUDGETS, once));
    assertTrue(e.getMessage().contains("4 time points"), e.getMessage());
    // The defaults: 2048³ opens, 65535³ does not (nothing is read to decide either).
    assertThrows(
        IllegalArgumentException.class,
        () -> DownsampledLevels.checkFill(shape(65535), PreviewLimits.DEFAULT.maxFillVoxels()));
    DownsampledLevels.checkFill(shape(2048), PreviewLimits.DEFAULT.maxFillVoxels());
  }

  /** A one-level cube of a side, one channel, that nothing reads. */
  private static MultiResolutionSource shape(int side) {
    return new ForwardingSource(singleLevel(1, 1)) {
      @Override
      public int[] dims(int level) {
        return new int[] {side, side, side};
      }
    };
  }

  @Test
  void aFitsAtOnceSourceIsStillReadAtOpen() throws Exception {
    InMemoryLevels small = TestPyramids.pyramid(new int[] {64, 64, 32}, 1, 1, 2, true);
    try (MultiResolutionImage img = MultiResolutionImage.open(small, BUDGETS, LIMITS)) {
      assertTrue(img.previewFilled(), "a pyramid whose coarsest fits has nothing to fill");
      assertTrue(img.awaitPreviewFilled(0));
      assertEquals(1, img.previewFraction());
    }
  }
}
