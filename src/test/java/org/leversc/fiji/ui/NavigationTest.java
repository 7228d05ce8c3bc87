package org.leversc.fiji.ui;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import org.leversc.fiji.math.Camera;
import org.leversc.fiji.math.Mat3;
import org.leversc.fiji.math.Vec3;
import org.leversc.fiji.math.VolumeGeometry;
import org.leversc.fiji.params.ClipMode;
import org.leversc.fiji.params.ViewParams;

class NavigationTest {

  private final VolumeGeometry g =
      new VolumeGeometry(new int[] {40, 30, 20}, new double[] {1, 1, 2});
  private final ViewParams v0 = ViewParams.defaults(g.centreVoxel().toArray());

  @Test
  void draggingRightTurnsTheFrontOfTheVolumeToTheRight() {
    ViewParams v = Navigation.rotate(v0, 100, 100, 130, 100, 200, 200);
    Mat3 r = v.rotation();
    assertEquals(0, r.orthonormalityError(), 1e-12);
    // The point of the volume nearest the viewer (world −z) moves towards screen +x.
    Vec3 front = r.times(new Vec3(0, 0, -0.5));
    assertTrue(front.x() > 0.1, "front moved right: " + front);
    assertEquals(0, front.y(), 1e-12);
    // A drag across the trackball's radius turns by 30 px / 100 px radius → asin(0.3).
    assertEquals(Math.asin(0.3), Math.atan2(front.x(), -front.z()), 1e-9);
  }

  @Test
  void manySmallDragsStayARotation() {
    ViewParams v = v0;
    for (int i = 0; i < 2000; i++) {
      v = Navigation.rotate(v, 100 + (i % 7), 90, 103 + (i % 5), 92 + (i % 3), 200, 180);
    }
    assertEquals(0, v.rotation().orthonormalityError(), 1e-9);
    v.validate(1);
  }

  @Test
  void wheelClicksScaleTheCameraDistanceAndStayInRange() {
    ViewParams closer = Navigation.zoom(v0, -1);
    assertEquals(1 / Navigation.ZOOM_STEP, 1 - closer.zoom(), 1e-12);
    ViewParams back = Navigation.zoom(closer, 1);
    assertEquals(0, back.zoom(), 1e-12);
    assertEquals(ViewParams.MAX_ZOOM, Navigation.zoom(v0, -200).zoom());
    assertEquals(ViewParams.MIN_ZOOM, Navigation.zoom(v0, 200).zoom());
  }

  @Test
  void panningMovesTheCentreWithTheMouse() {
    ViewParams v = Navigation.pan(v0, g, 10, -4, 200, 100);
    Camera before = new Camera(g, v0.rotation(), 0, 0, 0, 200, 100);
    Camera after = new Camera(g, v.rotation(), 0, v.pan()[0], v.pan()[1], 200, 100);
    // The volume centre's projection moves by (10, −4) pixels.
    Vec3 e0 = before.toEye(Vec3.ZERO);
    Vec3 e1 = after.toEye(Vec3.ZERO);
    double pxPerWorld = 100 / (2 * Camera.TAN_HALF_FOV * e0.z());
    assertEquals(10, (e1.x() - e0.x()) * pxPerWorld, 1e-9);
    assertEquals(-4, (e1.y() - e0.y()) * pxPerWorld, 1e-9);
  }

  @Test
  void thePlaneMovesAlongTheViewByVoxelSteps() {
    ViewParams turned = v0.withWorldRot(Mat3.rotation(0, 1, 0, Math.PI / 2).toColumnMajor4x4());
    ViewParams moved = Navigation.movePlane(turned, g, 3);
    Vec3 d = Vec3.of(moved.planeCenter()).minus(Vec3.of(turned.planeCenter()));
    // Turned 90° about y the view runs along world −x; steps are one finest voxel (1 in x).
    assertEquals(-3, d.x(), 1e-9);
    assertEquals(0, d.y(), 1e-9);
    assertEquals(0, d.z(), 1e-9);
    // …and positive steps go away from the camera: the offset along the view grows.
    assertEquals(
        3 * g.finestSpacingWorld(),
        Navigation.planeOffset(moved, g) - Navigation.planeOffset(turned, g),
        1e-12);
  }

  @Test
  void planeOffsetsRoundTrip() {
    ViewParams v = Navigation.withPlaneOffset(v0, g, 0.3);
    assertEquals(0.3, Navigation.planeOffset(v, g), 1e-12);
  }

  @Test
  void clipModesCycle() {
    assertEquals(ClipMode.BEHIND_PLANE, Navigation.nextClipMode(v0).clipMode());
    assertEquals(ClipMode.OFF, Navigation.nextClipMode(v0.withClipMode(ClipMode.SLICE)).clipMode());
  }
}
