package org.leversc.fiji.volume;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.List;
import org.junit.jupiter.api.Test;

class BrickMaximaTest {

  private static Volume oneVoxel(int x, int y, int z, int value) {
    byte[] b = new byte[20 * 12 * 9];
    b[x + 20 * (y + 12 * z)] = (byte) value;
    return VolumeLoader.load(
        RawUint8Source.ofChannels(
            new int[] {20, 12, 9}, new double[] {1, 1, 1}, List.of("c"), List.of(b)));
  }

  private static int occupied(byte[] occ) {
    int n = 0;
    for (byte b : occ) {
      n += b;
    }
    return n;
  }

  @Test
  void aVoxelInsideABrickOccupiesOnlyThatBrick() {
    BrickMaxima m = new BrickMaxima(oneVoxel(11, 3, 4, 200), 0);
    assertArrayEquals(new int[] {3, 2, 2}, m.bricks());
    byte[] occ = m.occupancy(new double[] {0}, new double[] {1});
    assertEquals(1, occupied(occ));
    assertEquals(1, occ[1 + 3 * (0 + 2 * 0)]);
  }

  @Test
  void aVoxelOnABricksFirstRowIsAlsoReadFromTheBrickBelow() {
    // x = 8 starts brick 1, but samples of brick 0 at x ∈ (7, 8) interpolate it too.
    BrickMaxima m = new BrickMaxima(oneVoxel(8, 8, 0, 200), 0);
    byte[] occ = m.occupancy(new double[] {0}, new double[] {1});
    assertEquals(4, occupied(occ), "bricks (0|1, 0|1, 0)");
  }

  @Test
  void darkLevelsAndHiddenChannelsEmptyBricks() {
    BrickMaxima m = new BrickMaxima(oneVoxel(3, 3, 3, 100), 0);
    assertEquals(1, occupied(m.occupancy(new double[] {0.3}, new double[] {1})));
    assertEquals(
        1,
        occupied(m.occupancy(new double[] {100 / 255.0}, new double[] {1})),
        "a value at the dark level still counts: the margin is conservative");
    assertEquals(0, occupied(m.occupancy(new double[] {0.5}, new double[] {1})));
    assertEquals(0, occupied(m.occupancy(new double[] {0}, new double[] {0})));
  }

  @Test
  void maximaAreThoseOfEachBrickWithItsUpperApron() {
    // Sizes that are no multiple of 8, two channels, 8 and 16 bits: against the definition.
    int[] n = {21, 10, 17};
    java.util.Random rnd = new java.util.Random(3);
    for (int bits : new int[] {8, 16}) {
      float[][] ch = new float[2][n[0] * n[1] * n[2]];
      for (float[] c : ch) {
        for (int i = 0; i < c.length; i++) {
          c[i] = rnd.nextInt(10) == 0 ? rnd.nextFloat() : 0;
        }
      }
      Volume v =
          VolumeLoader.load(
              new ArraySource(n, List.of(ch[0], ch[1])), LoadOptions.DEFAULT.withBitDepth(bits));
      BrickMaxima m = new BrickMaxima(v, 0);
      int[] b = m.bricks();
      for (int c = 0; c < 2; c++) {
        for (int bz = 0; bz < b[2]; bz++) {
          for (int by = 0; by < b[1]; by++) {
            for (int bx = 0; bx < b[0]; bx++) {
              int expected = 0;
              for (int z = 8 * bz; z <= Math.min(n[2] - 1, 8 * bz + 8); z++) {
                for (int y = 8 * by; y <= Math.min(n[1] - 1, 8 * by + 8); y++) {
                  for (int x = 8 * bx; x <= Math.min(n[0] - 1, 8 * bx + 8); x++) {
                    expected = Math.max(expected, v.raw(0, c, x + n[0] * (y + n[1] * z)));
                  }
                }
              }
              assertEquals(
                  expected,
                  m.maximum(c, bx + b[0] * (by + b[1] * bz)),
                  bits + " bits, channel " + c + ", brick " + bx + "," + by + "," + bz);
            }
          }
        }
      }
    }
  }

  /** Float channels of one time point on unit voxels. */
  private record ArraySource(int[] n, List<float[]> data) implements VoxelSource {
    public int sizeX() {
      return n[0];
    }

    public int sizeY() {
      return n[1];
    }

    public int sizeZ() {
      return n[2];
    }

    public int channels() {
      return data.size();
    }

    public int frames() {
      return 1;
    }

    public double[] voxelSize() {
      return new double[] {1, 1, 1};
    }

    public void readPlane(int t, int c, int z, float[] dest) {
      System.arraycopy(data.get(c), z * n[0] * n[1], dest, 0, n[0] * n[1]);
    }

    public String channelName(int c) {
      return "c" + c;
    }
  }
}
