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
}
