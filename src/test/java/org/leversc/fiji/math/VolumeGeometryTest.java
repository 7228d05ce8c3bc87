package org.leversc.fiji.math;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

class VolumeGeometryTest {

  private final VolumeGeometry g =
      new VolumeGeometry(new int[] {100, 50, 10}, new double[] {1, 1, 4});

  @Test
  void largestPhysicalSideSpansMinusOneToOne() {
    assertEquals(100, g.physicalExtent());
    assertEquals(-1, g.voxelToWorld(new Vec3(-0.5, 0, 0)).x(), 1e-15);
    assertEquals(1, g.voxelToWorld(new Vec3(99.5, 0, 0)).x(), 1e-15);
    assertEquals(0.5, g.halfExtent(1), 1e-15);
    assertEquals(0.4, g.halfExtent(2), 1e-15);
  }

  @Test
  void worldFollowsTheSpecFormula() {
    // w = (v + 0.5 - N/2) * s * 2/E
    Vec3 w = g.voxelToWorld(new Vec3(3, 7, 2));
    assertEquals((3 + 0.5 - 50) * 1 * 2 / 100.0, w.x(), 1e-15);
    assertEquals((7 + 0.5 - 25) * 1 * 2 / 100.0, w.y(), 1e-15);
    assertEquals((2 + 0.5 - 5) * 4 * 2 / 100.0, w.z(), 1e-15);
    Vec3 back = g.worldToVoxel(w);
    assertEquals(0, back.minus(new Vec3(3, 7, 2)).length(), 1e-12);
  }

  @Test
  void centreVoxelMapsToTheOrigin() {
    assertEquals(0, g.voxelToWorld(g.centreVoxel()).length(), 1e-15);
  }

  @Test
  void finestSpacingUsesTheSmallestVoxelSide() {
    assertEquals(2 / 100.0, g.finestSpacingWorld(), 1e-15);
  }

  @Test
  void containsVoxelCoversTheHalfVoxelBorder() {
    assertTrue(g.containsVoxel(new Vec3(-0.5, -0.5, -0.5)));
    assertTrue(g.containsVoxel(new Vec3(99.5, 49.5, 9.5)));
    assertFalse(g.containsVoxel(new Vec3(99.6, 0, 0)));
  }

  @Test
  void rejectsEmptyDimensionsAndNonPositiveVoxels() {
    assertThrows(
        IllegalArgumentException.class,
        () -> new VolumeGeometry(new int[] {0, 1, 1}, new double[] {1, 1, 1}));
    assertThrows(
        IllegalArgumentException.class,
        () -> new VolumeGeometry(new int[] {1, 1, 1}, new double[] {1, 0, 1}));
  }
}
