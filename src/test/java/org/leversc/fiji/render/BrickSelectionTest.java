package org.leversc.fiji.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.HashSet;
import java.util.List;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.leversc.fiji.math.VolumeGeometry;
import org.leversc.fiji.params.ClipMode;
import org.leversc.fiji.params.ViewParams;
import org.leversc.fiji.volume.LoadOptions;
import org.leversc.fiji.volume.Volume;
import org.leversc.fiji.volume.VolumeLoader;
import org.leversc.fiji.volume.multires.BrickGrid;
import org.leversc.fiji.volume.multires.BrickKey;

class BrickSelectionTest {

  /** Level 0 128×128×256 (4×4×8 bricks), level 1 2×2×4 bricks, level 2 1×1×2. */
  static BrickGrid grid;

  static Scene scene;

  @BeforeAll
  static void build() {
    grid =
        new BrickGrid(
            new VolumeGeometry(new int[] {128, 128, 256}, new double[] {1, 1, 1}),
            new VolumeGeometry(new int[] {64, 64, 128}, new double[] {2, 2, 2}),
            new VolumeGeometry(new int[] {32, 32, 64}, new double[] {4, 4, 4}));
    // The figure's volume: the coarsest level's size over level 0's grid.
    Volume v =
        VolumeLoader.load(
            TestScenes.function(128, 128, 256, 1, 1, new double[] {1, 1, 1}, (t, c, x, y, z) -> x),
            LoadOptions.DEFAULT.withBitDepth(8).withLimits(2048, 32 * 32 * 64));
    assertEquals(32, v.sizeX());
    scene = TestScenes.scene(v, 64, 64);
  }

  static Scene with(ViewParams v) {
    return scene.withView(v);
  }

  @Test
  void aFixedLevelPicksEveryBrickOfAFullyVisibleLevel() {
    for (int level = 0; level < 3; level++) {
      BrickSelection s =
          BrickSelection.select(
              with(scene.view().withLevel(level)), grid, BrickSelection.MAX_BRICKS);
      int n = grid.bricks(level, 0) * grid.bricks(level, 1) * grid.bricks(level, 2);
      assertEquals(n, s.keys().size(), "level " + level);
      assertEquals(n, new HashSet<>(s.keys()).size());
      assertTrue(s.keys().stream().allMatch(k -> k.level() == s.samplingLevel()));
      assertEquals(level, s.samplingLevel());
      assertFalse(s.coarsened());
    }
  }

  @Test
  void theNearestBricksComeFirst() {
    // Identity rotation: the camera looks down the stack, slice 0 nearest.
    List<BrickKey> k = BrickSelection.select(with(scene.view().withLevel(0)), grid, 1000).keys();
    BrickKey first = k.get(0);
    BrickKey last = k.get(k.size() - 1);
    assertEquals(0, first.bz());
    assertTrue(first.bx() == 1 || first.bx() == 2, "a central brick first: " + first);
    assertTrue(first.by() == 1 || first.by() == 2, "a central brick first: " + first);
    assertEquals(7, last.bz());
    assertTrue(last.bx() % 3 == 0 && last.by() % 3 == 0, "a far corner last: " + last);
  }

  @Test
  void autoPicksCoarseLevelsFarAwayAndFinerOnesNearTheCameraWhenZoomedIn() {
    Scene small = with(scene.view().withLevel(ViewParams.LEVEL_AUTO)).withSize(32, 32);
    BrickSelection far = BrickSelection.select(small, grid, 1000);
    assertTrue(far.samplingLevel() >= 1, "a small frame needs no level 0");
    Scene near = with(scene.view().withZoom(0.75)).withSize(48, 48);
    BrickSelection close = BrickSelection.select(near, grid, 1000);
    assertEquals(0, close.samplingLevel());
    assertEquals(0, close.keys().get(0).level(), "the nearest brick is at level 0");
    assertTrue(
        close.keys().stream().anyMatch(k -> k.level() > 0),
        "farther bricks are coarser: " + close.keys());
    assertFalse(close.coarsened());
    // The bricks do not overlap: each level-0 voxel is covered once.
    int[] cover = new int[128 * 128 * 256];
    for (BrickKey k : close.keys()) {
      int f = 1 << k.level();
      int s = BrickGrid.SIZE * f;
      for (int z = k.bz() * s; z < (k.bz() + 1) * s; z += 4) {
        for (int y = k.by() * s; y < (k.by() + 1) * s; y += 4) {
          for (int x = k.bx() * s; x < (k.bx() + 1) * s; x += 4) {
            cover[x + 128 * (y + 128 * z)]++;
          }
        }
      }
    }
    for (int c : cover) {
      assertTrue(c <= 1, "overlapping bricks");
    }
  }

  @Test
  void bricksOutsideTheFrustumAreDropped() {
    ViewParams v = scene.view().withLevel(0).withZoom(0.5).withPan(0.9, 0);
    List<BrickKey> k = BrickSelection.select(with(v), grid, 1000).keys();
    assertTrue(k.size() < 128 && !k.isEmpty(), k.size() + " bricks");
    // Panned to the right: the volume's right side leaves the frame.
    assertTrue(k.stream().anyMatch(b -> b.bx() == 0));
    assertTrue(k.stream().noneMatch(b -> b.bx() == 3), k.toString());
  }

  @Test
  void clipModesDropBricksTheirSamplesMiss() {
    ViewParams v = scene.view().withLevel(0).withPlaneCenter(new double[] {60, 60, 10});
    List<BrickKey> slice =
        BrickSelection.select(with(v.withClipMode(ClipMode.SLICE)), grid, 1000).keys();
    assertEquals(16, slice.size());
    assertTrue(slice.stream().allMatch(b -> b.bz() == 0));
    List<BrickKey> behind =
        BrickSelection.select(
                with(
                    v.withPlaneCenter(new double[] {60, 60, 40})
                        .withClipMode(ClipMode.BEHIND_PLANE)),
                grid,
                1000)
            .keys();
    assertEquals(7 * 16, behind.size());
    assertTrue(behind.stream().allMatch(b -> b.bz() >= 1));
  }

  @Test
  void theCapKeepsTheFarthestBricksCoarser() {
    // Turned a little, so that no two bricks are equally near.
    ViewParams v = TestScenes.rotated(scene.view(), 1, 2, 0, 8).withLevel(0);
    BrickSelection s = BrickSelection.select(with(v), grid, 24);
    assertTrue(s.coarsened());
    assertTrue(s.keys().size() <= 24, s.keys().size() + " bricks");
    // Looking down the stack: the near bricks are refined, the far end stays coarse.
    assertTrue(s.keys().stream().anyMatch(k -> k.level() == 0), s.keys().toString());
    assertTrue(s.keys().stream().filter(k -> k.level() == 0).allMatch(k -> k.bz() < 4));
    assertTrue(
        s.keys().stream()
            .anyMatch(k -> k.level() > 0 && (k.bz() + 1) * (BrickGrid.SIZE << k.level()) >= 256),
        s.keys().toString());
    assertEquals(0, s.samplingLevel(), "a fixed level keeps its step");
  }

  @Test
  void aLevelCanBeLeftToTheInCoreVolume() {
    BrickSelection s = BrickSelection.select(with(scene.view().withLevel(2)), grid, 100);
    BrickSelection none = s.without(2);
    assertTrue(none.keys().isEmpty());
    assertEquals(2, none.samplingLevel());
  }

  @Test
  void aLevelTheImageDoesNotHaveIsRefused() {
    IllegalArgumentException e =
        assertThrows(
            IllegalArgumentException.class,
            () -> BrickSelection.select(with(scene.view().withLevel(3)), grid, 100));
    assertTrue(e.getMessage().contains("level 3"), e.getMessage());
  }

  @Test
  void theGpuBudgetGivesTheCap() {
    long brick = 34L * 34 * 34 * 2 * 2;
    assertEquals(100, BrickSelection.bricksWithin(100 * brick + 5, 2));
    assertEquals(BrickSelection.MAX_BRICKS, BrickSelection.bricksWithin(1L << 40, 2));
    assertEquals(1, BrickSelection.bricksWithin(10, 2));
  }
}
