package org.leversc.fiji.render;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.leversc.fiji.math.VolumeGeometry;
import org.leversc.fiji.volume.multires.Brick;
import org.leversc.fiji.volume.multires.BrickGrid;
import org.leversc.fiji.volume.multires.BrickKey;
import org.leversc.fiji.volume.multires.BrickView;

class BrickPagesTest {

  /** Level 0 200×128×64 (7×4×2 bricks, the last along x partial), level 1 100×64×32. */
  static final BrickGrid GRID =
      new BrickGrid(
          new VolumeGeometry(new int[] {200, 128, 64}, new double[] {1, 1, 1}),
          new VolumeGeometry(new int[] {100, 64, 32}, new double[] {2, 2, 2}));

  static Brick brick(int level, int x, int y, int z) {
    return new Brick(new BrickKey(level, 0, x, y, z), null, new int[1]);
  }

  @Test
  void eachSampleReadsTheBrickCoveringIt() {
    // Level 1 brick (1, 0, 0) covers level-0 x 64…128, y 0…64, z 0…64; two level-0 bricks beside.
    List<Brick> b = List.of(brick(1, 1, 0, 0), brick(0, 4, 0, 0), brick(0, 4, 1, 1));
    BrickPages p = new BrickPages(new BrickView(GRID, b, 0, true), 0);
    assertEquals(0, p.level());
    assertArrayEquals(new int[] {2, 0, 0}, p.origin());
    assertArrayEquals(new int[] {3, 2, 2}, p.dims());
    assertEquals(0, p.brickAt(64, 0, 0)); // the level-1 brick's first voxel
    assertEquals(0, p.brickAt(127.4, 63.4, 63.4));
    assertEquals(1, p.brickAt(127.6, 10, 10)); // across the border: level 0
    assertEquals(2, p.brickAt(140, 40, 40));
    assertEquals(BrickPages.NONE, p.brickAt(140, 40, 10)); // in the box, no brick
    assertEquals(BrickPages.NONE, p.brickAt(10, 10, 10)); // outside the table
    // The box's far faces belong to the last cells.
    BrickPages last = new BrickPages(new BrickView(GRID, List.of(brick(0, 6, 3, 1)), 0, true), 0);
    assertEquals(0, last.brickAt(199.5, 127.5, 63.5));
  }

  @Test
  void bricksOfAnotherGridOrTimePointAreRefused() {
    BrickView outside = new BrickView(GRID, List.of(brick(0, 7, 0, 0)), 0, true);
    assertThrows(IllegalArgumentException.class, () -> new BrickPages(outside, 0));
    BrickView ok = new BrickView(GRID, List.of(brick(0, 1, 0, 0)), 0, true);
    IllegalArgumentException e =
        assertThrows(IllegalArgumentException.class, () -> new BrickPages(ok, 1));
    assertTrue(e.getMessage().contains("time point 1"), e.getMessage());
  }

  @Test
  void anEmptyViewReadsTheInCoreVolumeEverywhere() {
    BrickPages p = new BrickPages(new BrickView(GRID, List.of(), 1, false), 0);
    assertEquals(BrickPages.NONE, p.brickAt(100, 60, 30));
    assertEquals(1, p.level());
  }
}
