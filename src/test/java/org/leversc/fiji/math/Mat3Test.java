package org.leversc.fiji.math;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import org.junit.jupiter.api.Test;

class Mat3Test {

  @Test
  void readsTheUpperLeftOfAColumnMajor4x4() {
    double[] m16 = new double[16];
    for (int i = 0; i < 16; i++) {
      m16[i] = i;
    }
    Mat3 m = Mat3.fromColumnMajor4x4(m16);
    // Column-major: element (row r, col c) is m16[c*4 + r].
    assertEquals(4, m.get(0, 1));
    assertEquals(1, m.get(1, 0));
    assertEquals(10, m.get(2, 2));
    assertEquals(9, m.get(1, 2));
  }

  @Test
  void roundTripsThroughColumnMajor() {
    Mat3 r = Mat3.rotation(0.3, -1, 2, 1.1);
    Mat3 back = Mat3.fromColumnMajor4x4(r.toColumnMajor4x4());
    for (int i = 0; i < 3; i++) {
      for (int j = 0; j < 3; j++) {
        assertEquals(r.get(i, j), back.get(i, j), 0);
      }
    }
    assertEquals(1, r.toColumnMajor4x4()[15]);
  }

  @Test
  void rotationsAreOrthonormalAndRightHanded() {
    Mat3 r = Mat3.rotation(0, 1, 0, Math.PI / 2);
    assertEquals(0, r.orthonormalityError(), 1e-15);
    assertEquals(1, r.determinant(), 1e-15);
    Vec3 x = r.times(new Vec3(1, 0, 0));
    assertEquals(-1, x.z(), 1e-15); // about +y, x turns towards −z
  }

  @Test
  void inverseUndoes() {
    Mat3 m = Mat3.ofRows(2, 0, 1, 0, 3, 0, 1, 0, 1);
    Mat3 p = m.times(m.inverse());
    assertEquals(0, p.orthonormalityError(), 1e-12);
    assertThrows(ArithmeticException.class, () -> Mat3.ofRows(1, 2, 3, 2, 4, 6, 0, 0, 1).inverse());
  }
}
