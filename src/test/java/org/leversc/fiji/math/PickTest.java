package org.leversc.fiji.math;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

class PickTest {

  private final VolumeGeometry g =
      new VolumeGeometry(new int[] {21, 11, 7}, new double[] {1, 1, 3});

  @Test
  void theCentreOfAnOddFrameLooksAtThePlaneCentre() {
    Camera cam = new Camera(g, Mat3.identity(), 0, 0, 0, 33, 33);
    Vec3 centre = new Vec3(10, 5, 2);
    SamplingPlane plane = new SamplingPlane(cam, g, centre);
    Pick p = Pick.at(cam, plane, g, 16.5, 16.5);
    assertEquals(0, p.position().minus(centre).length(), 1e-12);
    assertArrayEquals(new int[] {10, 5, 2}, p.voxel());
    assertTrue(p.inside());
  }

  @Test
  void thePickedPointLiesOnThePlaneAndOnTheRay() {
    Mat3 rot = Mat3.rotation(1, 1, 0, 0.6);
    Camera cam = new Camera(g, rot, 0.2, 0.05, -0.1, 40, 30);
    SamplingPlane plane = new SamplingPlane(cam, g, new Vec3(3, 4, 5));
    Pick p = Pick.at(cam, plane, g, 12.5, 20.5);
    Vec3 e = cam.toEye(g.voxelToWorld(p.position()));
    assertEquals(plane.depth(), e.z(), 1e-12);
    Vec3 dir = cam.eyeDirection(12.5, 20.5);
    assertEquals(e.x() / e.z(), dir.x() / dir.z(), 1e-12);
    assertEquals(e.y() / e.z(), dir.y() / dir.z(), 1e-12);
  }

  @Test
  void aCornerPixelAtZoomZeroMissesTheVolume() {
    Camera cam = new Camera(g, Mat3.identity(), 0, 0, 0, 33, 33);
    SamplingPlane plane = new SamplingPlane(cam, g, g.centreVoxel());
    assertFalse(Pick.at(cam, plane, g, 0.5, 0.5).inside());
  }

  @Test
  void gridLinesRunThroughThePlaneCentreEverySpacing() {
    assertTrue(PlaneGrid.onLine(0, 0.05, 0.001));
    assertTrue(PlaneGrid.onLine(0.05, PlaneGrid.SPACING * 3 + 0.0005, 0.001));
    assertFalse(PlaneGrid.onLine(0.05, 0.05, 0.001));
  }

  @Test
  void aPointTooFarToBeAVoxelIsNoPick() {
    // A plane at a depth the doubles only just hold: the meeting point overflows to ±Infinity.
    Camera cam = new Camera(g, Mat3.identity(), 0, 0, 0, 40, 30);
    SamplingPlane far = new SamplingPlane(cam, g, new Vec3(0, 0, 1e307));
    for (double[] px : new double[][] {{0.5, 0.5}, {39.5, 29.5}, {20, 15}}) {
      assertEquals(null, Pick.at(cam, far, g, px[0], px[1]), "pixel " + px[0] + ", " + px[1]);
    }
    // Finite, but past int range: no INT_MIN or INT_MAX voxel either.
    SamplingPlane beyond = new SamplingPlane(cam, g, new Vec3(0, 0, 1e12));
    assertEquals(null, Pick.at(cam, beyond, g, 0.5, 0.5));
    // A far point within int range is still reported, outside.
    SamplingPlane deep = new SamplingPlane(cam, g, new Vec3(0, 0, 1e6));
    Pick p = Pick.at(cam, deep, g, 0.5, 0.5);
    assertFalse(p.inside());
    assertTrue(Math.abs(p.voxel()[0]) < Integer.MAX_VALUE);
  }
}
