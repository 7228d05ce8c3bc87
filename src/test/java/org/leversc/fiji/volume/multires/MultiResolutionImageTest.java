package org.leversc.fiji.volume.multires;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;
import org.leversc.fiji.Awaiting;
import org.leversc.fiji.volume.ChannelInfo;
import org.leversc.fiji.volume.LoadOptions;
import org.leversc.fiji.volume.Volume;
import org.leversc.fiji.volume.VolumeLoader;
import org.leversc.fiji.volume.VoxelSource;

class MultiResolutionImageTest {

  private static final CacheBudgets BUDGETS = new CacheBudgets(1 << 20, 64L << 20);

  @Test
  void theCoarseVolumeIsTheCoarsestLevelInLevelZerosGrid() throws IOException {
    InMemoryLevels src = TestPyramids.pyramid(new int[] {128, 96, 64}, 1, 1, 3, true);
    try (MultiResolutionImage img = MultiResolutionImage.open(src, BUDGETS)) {
      Volume v = img.volume();
      // Voxels 1×1×2: level 1 halves x and y only (SPEC-NOTES, derived levels).
      assertArrayEquals(new int[] {32, 24, 32}, v.geometry().dims());
      assertArrayEquals(new double[] {4, 4, 4}, v.geometry().voxelSize());
      assertArrayEquals(new int[] {128, 96, 64}, v.sourceGeometry().dims());
      assertArrayEquals(new double[] {1, 1, 2}, v.sourceGeometry().voxelSize());
      assertEquals(16, v.bitDepth());
      assertTrue(v.isDownsampled());
      assertTrue(v.note().contains("3 levels"), v.note());
      float[] coarse = src.array(2, 0, 0);
      for (int i = 0; i < coarse.length; i += 37) {
        assertEquals(coarse[i], v.channelInfo().get(0).rawOf(v.raw(0, 0, i)), "exact storage");
      }
      List<int[]> levels = img.resolutionLevels();
      assertEquals(3, levels.size());
      assertArrayEquals(new int[] {128, 96, 64}, levels.get(0));
      assertArrayEquals(new int[] {64, 48, 64}, levels.get(1));
      assertArrayEquals(new int[] {32, 24, 32}, levels.get(2));
      assertEquals(3, img.grid().levels());
    }
  }

  @Test
  void normalizationComesFromTheMetadataWhereGivenElseTheCoarsestLevel() throws IOException {
    int[] d = {64, 64, 32};
    float[][] data = TestPyramids.blobs(d, 2, 1, 3, true);
    data[0][0] = 50; // below window.min: clamped
    List<SourceChannel> meta =
        List.of(
            new SourceChannel("DAPI", new double[] {0, 0, 1}, 100, 1100, 350, 850),
            SourceChannel.unknown());
    InMemoryLevels src =
        InMemoryLevels.pyramid("m", d, new double[] {1, 1, 1}, 2, 1, data, 2, true, meta);
    try (MultiResolutionImage img = MultiResolutionImage.open(src, BUDGETS)) {
      ChannelInfo a = img.volume().channelInfo().get(0);
      assertEquals("DAPI", a.name());
      assertArrayEquals(new double[] {0, 0, 1}, a.color());
      assertEquals(100, a.min());
      assertEquals(1100, a.max());
      assertEquals(0.25, a.dark(), 1e-12);
      assertEquals(0.75, a.bright(), 1e-12);
      assertTrue(a.exact());
      ChannelInfo b = img.volume().channelInfo().get(1);
      assertEquals("Channel 2", b.name());
      assertArrayEquals(new double[] {0, 1, 0}, b.color(), "the in-core loader's default colour");
      float[] coarse = src.array(1, 0, 1);
      float lo = Float.POSITIVE_INFINITY;
      float hi = Float.NEGATIVE_INFINITY;
      for (float f : coarse) {
        lo = Math.min(lo, f);
        hi = Math.max(hi, f);
      }
      // measured over the coarsest level and a sample of level 0 (whose peaks it keeps)
      assertTrue(b.min() <= lo && b.max() >= hi, b.min() + "…" + b.max());
      assertTrue(0 < b.dark() && b.dark() < b.bright(), "the first look: " + b);
      assertEquals(50, img.raw(0, 0, 0, 0, 0), "raw values are the source's, not clamped");
    }
  }

  @Test
  void rawReadsLevelZeroExactly() throws IOException {
    int[] d = {90, 70, 50};
    for (boolean integer : new boolean[] {true, false}) {
      float[][] data = TestPyramids.blobs(d, 2, 2, 1, integer);
      InMemoryLevels src =
          InMemoryLevels.pyramid("r", d, new double[] {1, 1, 1}, 2, 2, data, 3, integer, null);
      try (MultiResolutionImage img = MultiResolutionImage.open(src, BUDGETS)) {
        Random r = new Random(2);
        for (int i = 0; i < 200; i++) {
          int x = r.nextInt(d[0]);
          int y = r.nextInt(d[1]);
          int z = r.nextInt(d[2]);
          int t = r.nextInt(2);
          double[] all = img.raw(t, x, y, z);
          for (int c = 0; c < 2; c++) {
            float want = data[t * 2 + c][x + d[0] * (y + d[1] * z)];
            assertEquals(want, img.raw(t, c, x, y, z));
            assertEquals(want, all[c]);
          }
        }
        assertThrows(IllegalArgumentException.class, () -> img.raw(0, 0, d[0], 0, 0));
        assertThrows(IllegalArgumentException.class, () -> img.raw(2, 0, 0, 0, 0));
        assertThrows(IllegalArgumentException.class, () -> img.raw(0, 2, 0, 0, 0));
      }
    }
  }

  @Test
  void aSourceTooLargeToPreviewGetsDerivedLevelsWhoseBricksEqualTheVolume() throws Exception {
    int[] d = {600, 40, 20};
    float[] v = TestPyramids.blobs(d, 1, 1, 4, true)[0];
    InMemoryLevels one =
        new InMemoryLevels(
            "one",
            new int[][] {d},
            new double[][] {{1, 1, 1}},
            1,
            1,
            new float[][][] {{v}},
            true,
            null);
    try (MultiResolutionImage img = MultiResolutionImage.open(one, BUDGETS)) {
      assertEquals(3, img.grid().levels(), "600 → 300 → 150 a side");
      assertArrayEquals(new int[] {150, 10, 5}, img.volume().geometry().dims());
      assertArrayEquals(new int[] {600, 40, 20}, img.volume().sourceGeometry().dims());
      assertTrue(img.volume().note().contains("derived"), img.volume().note());
      assertTrue(img.awaitPreviewFilled(30_000), "the derived preview fills in the background");
      Volume vol = img.volume();
      BrickReader reader = img.cache().reader();
      for (int bx = 0; bx < 5; bx++) {
        Brick b = reader.read(new BrickKey(2, 0, bx, 0, 0));
        for (int z = 0; z < 5; z++) {
          for (int y = 0; y < 10; y++) {
            for (int x = 0; x < 32 && 32 * bx + x < 150; x++) {
              int want = vol.raw(0, 0, 32 * bx + x + 150 * (y + 10 * z));
              int p = (x + 1) + 34 * ((y + 1) + 34 * (z + 1));
              int got = b.empty() ? 0 : b.data()[0][p] & 0xffff;
              if (want != got) {
                assertEquals(want, got, "derived brick " + bx + " at " + x + "," + y + "," + z);
              }
            }
          }
        }
      }
      assertEquals(v[123 + 600 * (7 + 40 * 3)], img.raw(0, 0, 123, 7, 3));
    }
  }

  @Test
  void brickFailuresAreSummarizedAndTheRestLoads() throws Exception {
    TestPyramids.Instrumented src =
        new TestPyramids.Instrumented(TestPyramids.pyramid(new int[] {96, 64, 64}, 1, 1, 2, true));
    BrickKey bad = new BrickKey(0, 0, 1, 0, 0);
    BrickKey good = new BrickKey(0, 0, 0, 0, 0);
    src.failing.add(TestPyramids.Instrumented.box(bad));
    try (MultiResolutionImage img = MultiResolutionImage.open(src, BUDGETS)) {
      assertNull(img.errorSummary());
      img.cache().request(List.of(bad, good));
      Awaiting.until(
          "the bad brick fails and the good one loads",
          () -> !img.errors().isEmpty() && img.cache().peek(good) != null);
      String s = img.errorSummary();
      assertNotNull(s);
      assertTrue(s.contains("corrupt") && s.contains("level 0, time 0, voxels x 32"), s);
    }
    assertTrue(src.closed, "closing the image closes its source");
  }

  @Test
  void aCoarsestLevelThatCannotBeReadFailsTheOpenAndClosesTheSource() {
    TestPyramids.Instrumented src =
        new TestPyramids.Instrumented(TestPyramids.pyramid(new int[] {64, 64, 64}, 1, 3, 2, true));
    src.failing.add("1:2:0,0,0"); // time point 2's box, read beside the others
    IOException e = assertThrows(IOException.class, () -> MultiResolutionImage.open(src, BUDGETS));
    assertTrue(e.getMessage().contains("corrupt"), e.getMessage());
    assertTrue(src.closed);
  }

  @Test
  void theCoarseBudgetIsHalfTheRamCacheWithinBounds() {
    assertEquals(16L << 20, MultiResolutionImage.coarseBytes(new CacheBudgets(1, 1 << 20)));
    assertEquals(128L << 20, MultiResolutionImage.coarseBytes(new CacheBudgets(1, 256L << 20)));
    assertEquals(512L << 20, MultiResolutionImage.coarseBytes(new CacheBudgets(1, 8L << 30)));
  }

  @Test
  void theCoarseVolumeStoresTheCoarsestLevelAsTheInCoreLoaderWould() throws IOException {
    int[] d = {48, 40, 36};
    for (boolean integer : new boolean[] {true, false}) {
      float[][] data = TestPyramids.blobs(d, 2, 1, 8, integer);
      if (!integer) {
        for (int i = 0; i < data[1].length; i += 97) {
          data[1][i] = Float.NaN;
        }
        for (int i = 5; i < data[1].length; i += 89) {
          data[1][i] = -250.5f; // a negative min: NaN stores as raw 0 would
        }
      }
      InMemoryLevels src =
          InMemoryLevels.pyramid("c", d, new double[] {1, 1, 1}, 2, 1, data, 2, integer, null);
      try (MultiResolutionImage img = MultiResolutionImage.open(src, BUDGETS)) {
        int[] dc = src.dims(1);
        Volume inCore =
            VolumeLoader.load(
                new VoxelSource() {
                  public int sizeX() {
                    return dc[0];
                  }

                  public int sizeY() {
                    return dc[1];
                  }

                  public int sizeZ() {
                    return dc[2];
                  }

                  public int channels() {
                    return 2;
                  }

                  public int frames() {
                    return 1;
                  }

                  public double[] voxelSize() {
                    return src.voxelSize(1);
                  }

                  public void readPlane(int t, int c, int z, float[] dest) {
                    System.arraycopy(src.array(1, t, c), z * dc[0] * dc[1], dest, 0, dc[0] * dc[1]);
                  }

                  public String channelName(int c) {
                    return null;
                  }

                  @Override
                  public boolean integerValues() {
                    return integer;
                  }

                  @Override
                  public double[] fixedRange(int c) {
                    // the image's range: the coarsest level's widened by level 0's sample
                    ChannelInfo ci = img.volume().channelInfo().get(c);
                    return new double[] {ci.min(), ci.max()};
                  }
                },
                LoadOptions.DEFAULT.withBitDepth(16));
        Volume v = img.volume();
        for (int c = 0; c < 2; c++) {
          assertEquals(inCore.channelInfo().get(c).min(), v.channelInfo().get(c).min());
          assertEquals(inCore.channelInfo().get(c).max(), v.channelInfo().get(c).max());
          assertEquals(inCore.channelInfo().get(c).full(), v.channelInfo().get(c).full());
          assertEquals(inCore.isExact(c), v.isExact(c));
        }
        for (int g = 0; g < v.groups(); g++) {
          assertArrayEquals(inCore.groupShorts(0, g), v.groupShorts(0, g), "integer " + integer);
        }
      }
    }
  }

  @Test
  void aLevelZeroFarLargerThanTheHeapOpensAndLoadsBricksUnderTheBudget() throws Exception {
    // 4096 × 4096 × 2048 voxels: 64 GiB at 16 bits, generated on every read.
    TestPyramids.Procedural src = new TestPyramids.Procedural(new int[] {4096, 4096, 2048}, 5);
    assertTrue(2L * 4096 * 4096 * 2048 > 8 * Runtime.getRuntime().maxMemory());
    long budget = 8L << 20;
    try (MultiResolutionImage img =
        MultiResolutionImage.open(src, new CacheBudgets(1 << 20, budget))) {
      assertArrayEquals(new int[] {256, 256, 128}, img.volume().geometry().dims());
      assertEquals(5, img.grid().levels(), "no derived levels: the coarsest fits");
      assertEquals(256L * 256 * 128, src.voxelsRead.get(4), "opening read the coarsest level once");
      assertEquals(
          (long) MultiResolutionImage.SAMPLE_BOXES
              * MultiResolutionImage.SAMPLE_BOXES
              * MultiResolutionImage.SAMPLE_BOXES
              * MultiResolutionImage.SAMPLE_EDGE
              * MultiResolutionImage.SAMPLE_EDGE
              * MultiResolutionImage.SAMPLE_EDGE,
          src.voxelsRead.get(0),
          "and of level 0 only its sample, for the range and the first look");
      for (int l = 1; l < 4; l++) {
        assertEquals(0, src.voxelsRead.get(l), "and nothing else finer");
      }
      // A walk through level-0 bricks near the centre, one view after another.
      BrickCache cache = img.cache();
      List<BrickKey> last = null;
      for (int step = 0; step < 12; step++) {
        List<BrickKey> view = new java.util.ArrayList<>();
        for (int i = 0; i < 40; i++) {
          view.add(new BrickKey(0, 0, 60 + step * 3 + i % 5, 64 + i / 5, 32));
        }
        cache.request(view);
        for (BrickKey k : view) {
          Awaiting.until(k + " arrives", () -> cache.peek(k) != null);
        }
        assertTrue(cache.stats().loadedBytes() <= budget, "within the RAM budget");
        last = view;
      }
      assertTrue(cache.stats().evictions() > 0, "older views were evicted");
      Brick b = cache.peek(last.get(0));
      int x = 32 * last.get(0).bx() + 4;
      int y = 32 * last.get(0).by() + 5;
      int z = 32 * 32 + 6;
      float want = TestPyramids.Procedural.value(0, x, y, z, src.dims(0));
      int p = 5 + 34 * (6 + 34 * 7);
      assertEquals(want, img.volume().channelInfo().get(0).rawOf(b.data()[0][p] & 0xffff));
      assertEquals(want, img.raw(0, 0, x, y, z));
    }
  }
}
