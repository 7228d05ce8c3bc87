package org.leversc.fiji.math;

import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.api.Test;

class QuaternionTest {

  private static void assertSame(Mat3 a, Mat3 b) {
    for (int r = 0; r < 3; r++) {
      for (int c = 0; c < 3; c++) {
        assertEquals(a.get(r, c), b.get(r, c), 1e-9, "(" + r + "," + c + ")");
      }
    }
  }

  @Test
  void matricesRoundTripForEveryBranch() {
    double[][] axes = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 2, -3}};
    for (double[] a : axes) {
      for (double deg : new double[] {0, 30, 90, 179, 180, 250}) {
        Mat3 m = Mat3.rotation(a[0], a[1], a[2], Math.toRadians(deg));
        assertSame(m, Quaternion.of(m).toMatrix());
      }
    }
  }

  @Test
  void slerpTurnsAtConstantSpeedAboutTheCommonAxisTheShortWay() {
    Mat3 a = Mat3.rotation(0, 1, 0, Math.toRadians(10));
    Mat3 b = Mat3.rotation(0, 1, 0, Math.toRadians(100));
    Quaternion qa = Quaternion.of(a);
    Quaternion qb = Quaternion.of(b);
    assertSame(
        Mat3.rotation(0, 1, 0, Math.toRadians(32.5)), Quaternion.slerp(qa, qb, 0.25).toMatrix());
    assertSame(a, Quaternion.slerp(qa, qb, 0).toMatrix());
    assertSame(b, Quaternion.slerp(qa, qb, 1).toMatrix());
    // 350° is −10°: half way from 0 is −5°, not 175°.
    Quaternion q350 = Quaternion.of(Mat3.rotation(0, 0, 1, Math.toRadians(350)));
    assertSame(
        Mat3.rotation(0, 0, 1, Math.toRadians(-5)),
        Quaternion.slerp(Quaternion.of(Mat3.identity()), q350, 0.5).toMatrix());
  }
}
