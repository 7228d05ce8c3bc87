package org.leversc.fiji.volume.multires;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import org.junit.jupiter.api.Test;
import org.leversc.fiji.volume.ChannelLayout;
import org.leversc.fiji.volume.Volume;

class BrickReaderTest {

  private static final int P = BrickGrid.PADDED;

  private static int stored(Brick b, int channels, int c, int px, int py, int pz) {
    ChannelLayout l = new ChannelLayout(channels);
    int v = px + P * (py + P * pz);
    return b.data()[ChannelLayout.group(c)][l.index(c, v)] & 0xffff;
  }

  private static CacheBudgets budgets() {
    return new CacheBudgets(1 << 20, 64L << 20);
  }

  /** Every coarsest-level brick holds the coarse volume's stored values, apron included. */
  private static void coarsestBricksEqualTheVolume(boolean integer) throws IOException {
    int channels = 5; // two groups: 4 and 1
    InMemoryLevels src = TestPyramids.pyramid(new int[] {100, 70, 40}, channels, 2, 2, integer);
    try (MultiResolutionImage img = MultiResolutionImage.open(src, budgets())) {
      Volume v = img.volume();
      BrickGrid g = img.grid();
      int top = g.levels() - 1;
      assertArrayEquals(g.level(top).dims(), v.geometry().dims());
      BrickReader reader = img.cache().reader();
      int compared = 0;
      for (int t = 0; t < 2; t++) {
        for (int bz = 0; bz < g.bricks(top, 2); bz++) {
          for (int by = 0; by < g.bricks(top, 1); by++) {
            for (int bx = 0; bx < g.bricks(top, 0); bx++) {
              BrickKey k = new BrickKey(top, t, bx, by, bz);
              Brick b = reader.read(k);
              for (int c = 0; c < channels; c++) {
                int max = 0;
                for (int pz = 0; pz < P; pz++) {
                  for (int py = 0; py < P; py++) {
                    for (int px = 0; px < P; px++) {
                      int x = clamp(32 * bx + px - 1, v.sizeX());
                      int y = clamp(32 * by + py - 1, v.sizeY());
                      int z = clamp(32 * bz + pz - 1, v.sizeZ());
                      int want = v.raw(t, c, x + v.sizeX() * (y + v.sizeY() * z));
                      int got = b.empty() ? 0 : stored(b, channels, c, px, py, pz);
                      if (want != got) {
                        assertEquals(
                            want,
                            got,
                            "brick " + k + " channel " + c + " at " + px + "," + py + "," + pz);
                      }
                      max = Math.max(max, want);
                      compared++;
                    }
                  }
                }
                assertEquals(max, b.maxStored()[c], "largest stored value of channel " + c);
              }
            }
          }
        }
      }
      assertTrue(compared > 0);
      assertEquals(integer, v.isExact(0), "integer data in range is stored exactly");
    }
  }

  private static int clamp(int i, int n) {
    return Math.max(0, Math.min(n - 1, i));
  }

  @Test
  void coarsestBricksOfIntegerDataEqualTheCoarseVolumeBitForBit() throws IOException {
    coarsestBricksEqualTheVolume(true);
  }

  @Test
  void coarsestBricksOfFloatDataEqualTheCoarseVolumeBitForBit() throws IOException {
    coarsestBricksEqualTheVolume(false);
  }

  @Test
  void apronHoldsNeighboursInsideAndRepeatsTheBorderOutside() throws IOException {
    int[] d = {80, 70, 40};
    InMemoryLevels src = TestPyramids.pyramid(d, 1, 1, 1, true);
    try (MultiResolutionImage img = MultiResolutionImage.open(src, budgets())) {
      // Level 0 is the source's only level; derive none (80 ≤ 256).
      assertEquals(1, img.grid().levels());
      BrickReader reader = img.cache().reader();
      var store = org.leversc.fiji.volume.StoredVolumes.storing(img.volume().channelInfo().get(0));
      float[] raw = src.array(0, 0, 0);
      // Brick (1, 1, 0): x 32…63 with neighbours at 31 and 64; z 0…31, below z = 0 clamped;
      // brick (2, 2, 1): x 64…79, y 64…69, z 32…39, partial: past the border clamped.
      for (BrickKey k : new BrickKey[] {new BrickKey(0, 0, 1, 1, 0), new BrickKey(0, 0, 2, 2, 1)}) {
        Brick b = reader.read(k);
        for (int pz = 0; pz < P; pz++) {
          for (int py = 0; py < P; py++) {
            for (int px = 0; px < P; px++) {
              int x = clamp(32 * k.bx() + px - 1, d[0]);
              int y = clamp(32 * k.by() + py - 1, d[1]);
              int z = clamp(32 * k.bz() + pz - 1, d[2]);
              int want = store.applyAsInt(raw[x + d[0] * (y + d[1] * z)]);
              assertEquals(
                  want,
                  b.empty() ? 0 : stored(b, 1, 0, px, py, pz),
                  k + " at " + px + "," + py + "," + pz);
            }
          }
        }
      }
    }
  }

  @Test
  void emptyBricksTakeNoData() throws IOException {
    int[] d = {128, 32, 32};
    float[] zeros = new float[d[0] * d[1] * d[2]];
    for (int x = 0; x < 40; x++) {
      zeros[x] = 100 + x; // row y = 0, z = 0 only: brick 0, and brick 1's apron at x = 32…39
    }
    InMemoryLevels src =
        InMemoryLevels.pyramid(
            "z", d, new double[] {1, 1, 1}, 1, 1, new float[][] {zeros}, 1, true, null);
    try (MultiResolutionImage img = MultiResolutionImage.open(src, budgets())) {
      BrickReader r = img.cache().reader();
      Brick b0 = r.read(new BrickKey(0, 0, 0, 0, 0));
      Brick b1 = r.read(new BrickKey(0, 0, 1, 0, 0));
      Brick b2 = r.read(new BrickKey(0, 0, 2, 0, 0));
      Brick b3 = r.read(new BrickKey(0, 0, 3, 0, 0));
      assertFalse(b0.empty());
      assertFalse(b1.empty());
      assertTrue(b2.empty(), "all stored 0 (the min)");
      assertTrue(b3.empty());
      assertNull(b3.data());
      assertEquals(64, b3.bytes(), "an empty brick holds no arrays");
      assertEquals(0, b3.maxStored()[0]);
      assertEquals(139 - 0, b1.maxStored()[0], "brick 1 holds x = 32…39 (stored raw − min)");
    }
  }

  @Test
  void finerValuesOutsideTheRangeAreClamped() throws IOException {
    // Wide enough that level 0's sample (boxes spread over it) misses x = 40, 41.
    int[] d = {256, 32, 32};
    float[] a = new float[d[0] * d[1] * d[2]];
    java.util.Arrays.fill(a, 500);
    a[40] = 10; // level 0's minimum, averaged away in level 1 and outside the sample
    a[41] = 9000; // and its maximum
    InMemoryLevels src =
        InMemoryLevels.pyramid(
            "c", d, new double[] {1, 1, 1}, 1, 1, new float[][] {a}, 2, true, null);
    try (MultiResolutionImage img = MultiResolutionImage.open(src, budgets())) {
      var ci = img.volume().channelInfo().get(0);
      assertTrue(ci.min() > 10 && ci.max() < 9000, "the range is what opening saw");
      Brick b = img.cache().reader().read(new BrickKey(0, 0, 1, 0, 0));
      assertEquals(0, stored(b, 1, 0, 9, 1, 1), "below the range: stored 0");
      assertEquals(ci.full(), stored(b, 1, 0, 10, 1, 1), "above the range: stored full");
      assertEquals(10, img.raw(0, 0, 40, 0, 0), "raw values still come from level 0");
      assertEquals(9000, img.raw(0, 0, 41, 0, 0));
    }
  }

  @Test
  void keysOutsideTheGridAreRefused() throws IOException {
    InMemoryLevels src = TestPyramids.pyramid(new int[] {40, 40, 40}, 1, 1, 1, true);
    try (MultiResolutionImage img = MultiResolutionImage.open(src, budgets())) {
      BrickReader r = img.cache().reader();
      assertThrows(IllegalArgumentException.class, () -> r.read(new BrickKey(0, 0, 2, 0, 0)));
      assertThrows(IllegalArgumentException.class, () -> r.read(new BrickKey(0, 1, 0, 0, 0)));
      assertThrows(IllegalArgumentException.class, () -> r.read(new BrickKey(1, 0, 0, 0, 0)));
    }
  }
}
