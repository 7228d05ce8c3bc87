package org.leversc.fiji.math;

/** An immutable 3×3 matrix of doubles, stored row-major. */
public final class Mat3 {

  private final double[] m;

  private Mat3(double[] rowMajor) {
    this.m = rowMajor;
  }

  public static Mat3 identity() {
    return new Mat3(new double[] {1, 0, 0, 0, 1, 0, 0, 0, 1});
  }

  /** From nine numbers in row-major order. */
  public static Mat3 ofRows(double... rowMajor) {
    if (rowMajor.length != 9) {
      throw new IllegalArgumentException("a 3×3 matrix needs 9 numbers, got " + rowMajor.length);
    }
    return new Mat3(rowMajor.clone());
  }

  /**
   * The upper-left 3×3 of a 4×4 matrix given as 16 numbers in column-major order (MATLAB's {@code
   * R(:)}, the wire form of {@code worldRot}).
   */
  public static Mat3 fromColumnMajor4x4(double[] m16) {
    if (m16.length != 16) {
      throw new IllegalArgumentException("a 4×4 matrix needs 16 numbers, got " + m16.length);
    }
    double[] r = new double[9];
    for (int row = 0; row < 3; row++) {
      for (int col = 0; col < 3; col++) {
        r[row * 3 + col] = m16[col * 4 + row];
      }
    }
    return new Mat3(r);
  }

  /** Rotation by {@code radians} about the unit axis (ax, ay, az), right-handed. */
  public static Mat3 rotation(double ax, double ay, double az, double radians) {
    double l = Math.sqrt(ax * ax + ay * ay + az * az);
    double x = ax / l;
    double y = ay / l;
    double z = az / l;
    double c = Math.cos(radians);
    double s = Math.sin(radians);
    double t = 1 - c;
    return new Mat3(
        new double[] {
          t * x * x + c,
          t * x * y - s * z,
          t * x * z + s * y,
          t * x * y + s * z,
          t * y * y + c,
          t * y * z - s * x,
          t * x * z - s * y,
          t * y * z + s * x,
          t * z * z + c
        });
  }

  /** This matrix as the 16 column-major numbers of a 4×4 with [0 0 0 1] completing it. */
  public double[] toColumnMajor4x4() {
    double[] out = new double[16];
    for (int row = 0; row < 3; row++) {
      for (int col = 0; col < 3; col++) {
        out[col * 4 + row] = m[row * 3 + col];
      }
    }
    out[15] = 1;
    return out;
  }

  public double get(int row, int col) {
    return m[row * 3 + col];
  }

  public Vec3 row(int r) {
    return new Vec3(m[r * 3], m[r * 3 + 1], m[r * 3 + 2]);
  }

  public Vec3 times(Vec3 v) {
    return new Vec3(
        m[0] * v.x() + m[1] * v.y() + m[2] * v.z(),
        m[3] * v.x() + m[4] * v.y() + m[5] * v.z(),
        m[6] * v.x() + m[7] * v.y() + m[8] * v.z());
  }

  public Mat3 times(Mat3 o) {
    double[] r = new double[9];
    for (int i = 0; i < 3; i++) {
      for (int j = 0; j < 3; j++) {
        double s = 0;
        for (int k = 0; k < 3; k++) {
          s += m[i * 3 + k] * o.m[k * 3 + j];
        }
        r[i * 3 + j] = s;
      }
    }
    return new Mat3(r);
  }

  public double determinant() {
    return m[0] * (m[4] * m[8] - m[5] * m[7])
        - m[1] * (m[3] * m[8] - m[5] * m[6])
        + m[2] * (m[3] * m[7] - m[4] * m[6]);
  }

  /** The inverse; throws if the matrix is singular. */
  public Mat3 inverse() {
    double det = determinant();
    if (!(Math.abs(det) > 1e-12)) {
      throw new ArithmeticException("matrix is singular");
    }
    double[] r = {
      (m[4] * m[8] - m[5] * m[7]) / det,
      (m[2] * m[7] - m[1] * m[8]) / det,
      (m[1] * m[5] - m[2] * m[4]) / det,
      (m[5] * m[6] - m[3] * m[8]) / det,
      (m[0] * m[8] - m[2] * m[6]) / det,
      (m[2] * m[3] - m[0] * m[5]) / det,
      (m[3] * m[7] - m[4] * m[6]) / det,
      (m[1] * m[6] - m[0] * m[7]) / det,
      (m[0] * m[4] - m[1] * m[3]) / det
    };
    return new Mat3(r);
  }

  /** Largest absolute entry of RᵀR − I: how far this is from a rotation (or reflection). */
  public double orthonormalityError() {
    double worst = 0;
    for (int i = 0; i < 3; i++) {
      for (int j = 0; j < 3; j++) {
        double s = 0;
        for (int k = 0; k < 3; k++) {
          s += m[k * 3 + i] * m[k * 3 + j];
        }
        worst = Math.max(worst, Math.abs(s - (i == j ? 1 : 0)));
      }
    }
    return worst;
  }

  /**
   * The nearest rotation by Gram–Schmidt on the rows, to stop rounding drift from piling up over
   * many small interactive rotations.
   */
  public Mat3 orthonormalized() {
    Vec3 r0 = row(0).normalized();
    Vec3 r1 = row(1).minus(r0.times(r0.dot(row(1)))).normalized();
    Vec3 r2 = r0.cross(r1);
    return ofRows(r0.x(), r0.y(), r0.z(), r1.x(), r1.y(), r1.z(), r2.x(), r2.y(), r2.z());
  }

  /** Row-major copy, e.g. for a GL uniform. */
  public double[] toRowMajor() {
    return m.clone();
  }
}
