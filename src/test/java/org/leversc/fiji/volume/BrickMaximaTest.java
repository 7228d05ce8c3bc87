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
        new RawUint8Source(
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
}
