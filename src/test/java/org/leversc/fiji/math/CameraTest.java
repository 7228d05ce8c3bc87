package org.leversc.fiji.math;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

class CameraTest {

  private static final VolumeGeometry ANISO =
      new VolumeGeometry(new int[] {40, 30, 20}, new double[] {0.5, 0.5, 2.0});

  @Test
  void zoomZeroPutsTheBoundingSphereTangentToTheFifteenDegreeCone() {
    Camera cam = new Camera(ANISO, Mat3.identity(), 0, 0, 0, 64, 64);
    double r = ANISO.boundingRadius();
    assertEquals(r / Math.sin(Math.toRadians(15)), cam.distance(), 1e-12);
    // r = |(20, 15, 40)| / 40
    assertEquals(Math.sqrt(20 * 20 + 15 * 15 + 40 * 40) / 40, r, 1e-12);
  }

  @Test
  void zoomZeroShowsEveryCornerOfTheBoxAtAnyRotation() {
    for (int k = 0; k < 20; k++) {
      Mat3 rot = Mat3.rotation(Math.sin(k), Math.cos(3 * k), 0.3 + k, 0.7 * k);
      for (int[] size : new int[][] {{80, 60}, {60, 80}, {64, 64}}) {
        Camera cam = new Camera(ANISO, rot, 0, 0, 0, size[0], size[1]);
        Vec3 h = ANISO.halfExtents();
        for (int c = 0; c < 8; c++) {
          Vec3 corner =
              new Vec3(
                  (c & 1) == 0 ? -h.x() : h.x(),
                  (c & 2) == 0 ? -h.y() : h.y(),
                  (c & 4) == 0 ? -h.z() : h.z());
          Vec3 e = cam.toEye(corner);
          double sx = e.x() / e.z() / (Camera.TAN_HALF_FOV * size[0] / size[1]);
          double sy = e.y() / e.z() / Camera.TAN_HALF_FOV;
          assertTrue(
              Math.abs(sx) <= 1 + 1e-9 && Math.abs(sy) <= 1 + 1e-9,
              "corner off screen: " + sx + ", " + sy);
        }
      }
    }
  }

  @Test
  void narrowFramesUseTheHorizontalHalfAngle() {
    Camera cam = new Camera(ANISO, Mat3.identity(), 0, 0, 0, 50, 100);
    double half = Math.atan(0.5 * Math.tan(Math.toRadians(15)));
    assertEquals(ANISO.boundingRadius() / Math.sin(half), cam.distance(), 1e-12);
  }

  @Test
  void zoomScalesTheDistance() {
    Camera z0 = new Camera(ANISO, Mat3.identity(), 0, 0, 0, 64, 64);
    Camera z4 = new Camera(ANISO, Mat3.identity(), 0.4, 0, 0, 64, 64);
    assertEquals(0.6 * z0.distance(), z4.distance(), 1e-12);
  }

  @Test
  void pixelRaysFollowTheSpecFormula() {
    Camera cam = new Camera(ANISO, Mat3.identity(), 0, 0, 0, 8, 4);
    Vec3 d = cam.eyeDirection(0.5, 0.5);
    double t = Math.tan(Math.toRadians(15));
    Vec3 expected = new Vec3((2 * 0.5 / 8 - 1) * 2 * t, (2 * 0.5 / 4 - 1) * t, 1).normalized();
    assertEquals(expected.x(), d.x(), 1e-15);
    assertEquals(expected.y(), d.y(), 1e-15);
    assertEquals(expected.z(), d.z(), 1e-15);
  }

  @Test
  void identityLooksDownTheStackLikeImageJ() {
    Camera cam = new Camera(ANISO, Mat3.identity(), 0, 0, 0, 64, 64);
    Vec3 origin = cam.toEye(ANISO.voxelToWorld(new Vec3(0, 0, 0)));
    Vec3 right = cam.toEye(ANISO.voxelToWorld(new Vec3(39, 0, 0)));
    Vec3 down = cam.toEye(ANISO.voxelToWorld(new Vec3(0, 29, 0)));
    Vec3 deep = cam.toEye(ANISO.voxelToWorld(new Vec3(0, 0, 19)));
    assertTrue(right.x() > origin.x(), "x grows to the right");
    assertTrue(down.y() > origin.y(), "y grows downwards");
    assertTrue(deep.z() > origin.z(), "slice 0 is nearest");
  }

  @Test
  void panShiftsEyeSpace() {
    Camera cam = new Camera(ANISO, Mat3.identity(), 0, 0.25, -0.5, 64, 64);
    Vec3 e = cam.toEye(Vec3.ZERO);
    assertEquals(0.25, e.x(), 1e-15);
    assertEquals(-0.5, e.y(), 1e-15);
  }

  @Test
  void eyeAndWorldAreInverse() {
    Camera cam = new Camera(ANISO, Mat3.rotation(1, 2, 3, 0.8), 0.3, 0.1, 0.2, 64, 48);
    Vec3 w = new Vec3(0.3, -0.2, 0.1);
    Vec3 back = cam.toWorld(cam.toEye(w));
    assertEquals(0, back.minus(w).length(), 1e-14);
    assertEquals(0, cam.toEye(cam.positionWorld()).length(), 1e-14);
  }
}
