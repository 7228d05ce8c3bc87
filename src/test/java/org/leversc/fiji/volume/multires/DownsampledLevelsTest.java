package org.leversc.fiji.volume.multires;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertSame;

import java.io.IOException;
import org.junit.jupiter.api.Test;

class DownsampledLevelsTest {

  private static InMemoryLevels one(int[] d, double[] s, float[] values, boolean integer) {
    return new InMemoryLevels(
        "one",
        new int[][] {d},
        new double[][] {s},
        1,
        1,
        new float[][][] {{values}},
        integer,
        null);
  }

  private static float[] readAll(MultiResolutionSource s, int level) throws IOException {
    int[] d = s.dims(level);
    float[] out = new float[d[0] * d[1] * d[2]];
    s.read(level, 0, 0, new int[3], d, out);
    return out;
  }

  @Test
  void aDerivedLevelAveragesTwoByTwoByTwoAndAnOddBorderVoxelAlone() throws IOException {
    int[] d = {3, 2, 2};
    float[] v = {0, 1, 10, 2, 3, 20, 4, 5, 30, 6, 7, 40};
    DownsampledLevels s = new DownsampledLevels(one(d, new double[] {1, 1, 1}, v, false), 1);
    assertEquals(2, s.levels());
    assertArrayEquals(new int[] {2, 1, 1}, s.dims(1));
    assertArrayEquals(new double[] {2, 2, 2}, s.voxelSize(1));
    float[] got = readAll(s, 1);
    assertEquals((0 + 1 + 2 + 3 + 4 + 5 + 6 + 7) / 8f, got[0]);
    assertEquals((10 + 20 + 30 + 40) / 4f, got[1], "x = 2 has no partner: averaged alone");
  }

  @Test
  void integerDataIsRoundedAtEveryLevel() throws IOException {
    int[] d = {2, 1, 1};
    DownsampledLevels s =
        new DownsampledLevels(one(d, new double[] {1, 1, 1}, new float[] {1, 2}, true), 1);
    assertArrayEquals(new int[] {1, 1, 1}, s.dims(1), "axes of one voxel are not halved");
    assertArrayEquals(new double[] {2, 1, 1}, s.voxelSize(1));
    assertEquals(2f, readAll(s, 1)[0], "1.5 rounds half up");
    DownsampledLevels f =
        new DownsampledLevels(one(d, new double[] {1, 1, 1}, new float[] {1, 2}, false), 1);
    assertEquals(1.5f, readAll(f, 1)[0]);
  }

  @Test
  void anisotropicDataIsHalvedAlongItsFineAxesFirst() {
    InMemoryLevels base =
        one(new int[] {64, 64, 16}, new double[] {1, 1, 5}, new float[64 * 64 * 16], true);
    DownsampledLevels s = new DownsampledLevels(base, 3);
    assertArrayEquals(new double[] {2, 2, 5}, s.voxelSize(1));
    assertArrayEquals(new double[] {4, 4, 5}, s.voxelSize(2));
    assertArrayEquals(new double[] {8, 8, 10}, s.voxelSize(3));
    assertArrayEquals(new int[] {8, 8, 8}, s.dims(3));
  }

  @Test
  void toFitAddsLevelsUntilTheCoarsestFits() {
    InMemoryLevels small = one(new int[] {4, 4, 4}, new double[] {1, 1, 1}, new float[64], true);
    assertSame(small, DownsampledLevels.toFit(small, 256, 1 << 20), "a fitting source stays");
    InMemoryLevels wide =
        one(new int[] {1000, 3, 2}, new double[] {1, 1, 1}, new float[6000], true);
    MultiResolutionSource s = DownsampledLevels.toFit(wide, 256, 1 << 30);
    assertArrayEquals(new int[] {250, 1, 1}, s.dims(s.levels() - 1));
    assertEquals(3, s.levels());
    MultiResolutionSource byBytes = DownsampledLevels.toFit(wide, 4096, 100);
    assertArrayEquals(
        new int[] {32, 1, 1},
        byBytes.dims(byBytes.levels() - 1),
        "1000 → 500 → 250 → 125 → 63 → 32: 64 bytes at 16 bits fit 100");
  }

  @Test
  void aBoxOfADerivedLevelEqualsTheSameVoxelsOfTheWholeLevelReadInSlabs() throws IOException {
    // 200×160×120 floats: a whole read of level 1 takes several slabs of the parent.
    int[] d = {200, 160, 120};
    float[] v = TestPyramids.blobs(d, 1, 1, 5, false)[0];
    DownsampledLevels s = new DownsampledLevels(one(d, new double[] {1, 1, 1}, v, false), 2);
    assertEquals(50 * 40 * 30, s.dims(2)[0] * s.dims(2)[1] * s.dims(2)[2]);
    for (int level = 1; level <= 2; level++) {
      int[] dl = s.dims(level);
      float[] whole = readAll(s, level);
      int[] min = {3, 5, 2};
      int[] size = {dl[0] - 5, 7, dl[2] - 3};
      float[] box = new float[size[0] * size[1] * size[2]];
      s.read(level, 0, 0, min, size, box);
      int i = 0;
      for (int z = 0; z < size[2]; z++) {
        for (int y = 0; y < size[1]; y++) {
          for (int x = 0; x < size[0]; x++, i++) {
            int at = min[0] + x + dl[0] * (min[1] + y + dl[1] * (min[2] + z));
            if (box[i] != whole[at]) {
              assertEquals(whole[at], box[i], "level " + level + " at " + x + "," + y + "," + z);
            }
          }
        }
      }
    }
    // Level 2 is level 1 averaged, not level 0 averaged 4×: check one voxel by hand.
    float[] l1 = readAll(s, 1);
    int[] d1 = s.dims(1);
    double sum = 0;
    for (int z = 0; z < 2; z++) {
      for (int y = 0; y < 2; y++) {
        for (int x = 0; x < 2; x++) {
          sum += l1[2 + x + d1[0] * (2 + y + d1[1] * (2 + z))];
        }
      }
    }
    float[] one = new float[1];
    s.read(2, 0, 0, new int[] {1, 1, 1}, new int[] {1, 1, 1}, one);
    assertEquals((float) (sum / 8), one[0]);
  }

  @Test
  void inMemoryPyramidsEqualDerivedLevels() throws IOException {
    int[] d = {70, 50, 30};
    float[] v = TestPyramids.blobs(d, 1, 1, 9, true)[0];
    InMemoryLevels p =
        InMemoryLevels.pyramid(
            "p", d, new double[] {1, 1, 1}, 1, 1, new float[][] {v}, 3, true, null);
    DownsampledLevels s = new DownsampledLevels(one(d, new double[] {1, 1, 1}, v, true), 2);
    for (int l = 0; l < 3; l++) {
      assertArrayEquals(s.dims(l), p.dims(l));
      assertArrayEquals(readAll(s, l), p.array(l, 0, 0));
    }
  }
}
