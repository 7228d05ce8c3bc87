package org.leversc.fiji.volume.multires;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;
import org.leversc.fiji.volume.ChannelInfo;

/**
 * A multiresolution image shown without levels gets its range and first look from a sample of level
 * 0 (SPEC §2), not from the averaged coarsest level, whose peaks are lower.
 */
class MultiResolutionFirstLookTest {

  private static final CacheBudgets BUDGETS = new CacheBudgets(1 << 20, 64L << 20);

  /** Noisy background around 20 with small bright spots reaching 255 at level 0. */
  private static float[] spots(int[] d) {
    Random r = new Random(4);
    float[] a = new float[d[0] * d[1] * d[2]];
    for (int i = 0; i < a.length; i++) {
      a[i] = (float) Math.max(0, Math.round(20 + 3 * r.nextGaussian()));
    }
    for (int s = 0; s < 400; s++) {
      int x = 1 + r.nextInt(d[0] - 3);
      int y = 1 + r.nextInt(d[1] - 3);
      int z = 1 + r.nextInt(d[2] - 3);
      for (int k = 0; k < 8; k++) {
        int at = (x + (k & 1)) + d[0] * ((y + ((k >> 1) & 1)) + d[1] * (z + (k >> 2)));
        a[at] = k == 0 ? 255 : 200 + r.nextInt(40);
      }
    }
    return a;
  }

  @Test
  void rangeAndLevelsComeFromLevelZeroNotTheCoarsest() throws IOException {
    int[] d = {128, 128, 64};
    float[] level0 = spots(d);
    InMemoryLevels src =
        InMemoryLevels.pyramid(
            "spots", d, new double[] {1, 1, 1}, 1, 1, new float[][] {level0}, 3, true, null);
    float coarseMax = 0;
    for (float v : src.array(2, 0, 0)) {
      coarseMax = Math.max(coarseMax, v);
    }
    assertTrue(coarseMax < 200, "the coarsest level's peaks are averaged down: " + coarseMax);
    try (MultiResolutionImage img = MultiResolutionImage.open(src, BUDGETS)) {
      ChannelInfo ci = img.volume().channelInfo().get(0);
      assertEquals(255, ci.max(), "the true top, from level 0");
      double dark = ci.min() + ci.dark() * (ci.max() - ci.min());
      double bright = ci.min() + ci.bright() * (ci.max() - ci.min());
      assertTrue(dark > 26 && dark < 60, "dark " + dark + " above the background's noise");
      assertTrue(bright > 200, "bright " + bright + " near the spots' top");
      assertTrue(ci.alpha() > 0 && ci.alpha() <= 1, "alpha " + ci.alpha());
    }
  }

  @Test
  void anImageWhosePreviewFillsLaterGetsTheSameLevelsAndNearlyTheSameOpacity() throws Exception {
    int[] d = {128, 128, 64};
    float[] level0 = TestPyramids.blobs(d, 1, 1, 9, true)[0];
    PreviewLimits limits = new PreviewLimits(32, 1L << 30, 16, 0);
    InMemoryLevels pyramid =
        InMemoryLevels.pyramid(
            "read", d, new double[] {1, 1, 1}, 1, 1, new float[][] {level0}, 3, true, null);
    InMemoryLevels single =
        new InMemoryLevels(
            "lazy",
            new int[][] {d},
            new double[][] {{1, 1, 1}},
            1,
            1,
            new float[][][] {{level0}},
            true,
            null);
    try (MultiResolutionImage read = MultiResolutionImage.open(pyramid, BUDGETS, limits);
        MultiResolutionImage lazy = MultiResolutionImage.open(single, BUDGETS, limits)) {
      assertTrue(read.previewFilled(), "the pyramid's coarsest is read at open");
      assertTrue(lazy.awaitPreviewFilled(30_000), "the single level's preview is derived");
      ChannelInfo a = read.volume().channelInfo().get(0);
      ChannelInfo b = lazy.volume().channelInfo().get(0);
      assertEquals(a.max(), b.max());
      assertEquals(raw(a, a.dark()), raw(b, b.dark()), 1e-9, "dark from the same sample");
      assertEquals(raw(a, a.bright()), raw(b, b.bright()), 1e-9, "bright from the same sample");
      assertTrue(a.alpha() < 0.5, "the blobs fill rays: " + a.alpha());
      double ratio = b.alpha() / a.alpha();
      assertTrue(ratio > 0.8 && ratio < 1.25, "alpha " + b.alpha() + " against " + a.alpha());
    }
  }

  private static double raw(ChannelInfo c, double normalized) {
    return c.min() + normalized * (c.max() - c.min());
  }

  @Test
  void levelsTheMetadataGivesAreKept() throws IOException {
    int[] d = {64, 64, 32};
    SourceChannel given = new SourceChannel("a", new double[] {0, 1, 0}, 0, 255, 10, 100);
    InMemoryLevels src =
        InMemoryLevels.pyramid(
            "given",
            d,
            new double[] {1, 1, 1},
            1,
            1,
            new float[][] {spots(d)},
            2,
            true,
            List.of(given));
    try (MultiResolutionImage img = MultiResolutionImage.open(src, BUDGETS)) {
      ChannelInfo ci = img.volume().channelInfo().get(0);
      assertEquals(10, ci.min() + ci.dark() * (ci.max() - ci.min()), 1e-9);
      assertEquals(100, ci.min() + ci.bright() * (ci.max() - ci.min()), 1e-9);
      assertEquals(1, ci.alpha());
    }
  }
}
