package org.leversc.fiji.math;

/** A unit quaternion (w, x, y, z) for rotations, with spherical linear interpolation. */
public record Quaternion(double w, double x, double y, double z) {

  /** The quaternion of a rotation matrix (Shepperd's method: stable for every angle). */
  public static Quaternion of(Mat3 m) {
    double m00 = m.get(0, 0);
    double m11 = m.get(1, 1);
    double m22 = m.get(2, 2);
    double trace = m00 + m11 + m22;
    Quaternion q;
    if (trace > 0) {
      double s = Math.sqrt(trace + 1) * 2;
      q =
          new Quaternion(
              s / 4,
              (m.get(2, 1) - m.get(1, 2)) / s,
              (m.get(0, 2) - m.get(2, 0)) / s,
              (m.get(1, 0) - m.get(0, 1)) / s);
    } else if (m00 > m11 && m00 > m22) {
      double s = Math.sqrt(1 + m00 - m11 - m22) * 2;
      q =
          new Quaternion(
              (m.get(2, 1) - m.get(1, 2)) / s,
              s / 4,
              (m.get(0, 1) + m.get(1, 0)) / s,
              (m.get(0, 2) + m.get(2, 0)) / s);
    } else if (m11 > m22) {
      double s = Math.sqrt(1 + m11 - m00 - m22) * 2;
      q =
          new Quaternion(
              (m.get(0, 2) - m.get(2, 0)) / s,
              (m.get(0, 1) + m.get(1, 0)) / s,
              s / 4,
              (m.get(1, 2) + m.get(2, 1)) / s);
    } else {
      double s = Math.sqrt(1 + m22 - m00 - m11) * 2;
      q =
          new Quaternion(
              (m.get(1, 0) - m.get(0, 1)) / s,
              (m.get(0, 2) + m.get(2, 0)) / s,
              (m.get(1, 2) + m.get(2, 1)) / s,
              s / 4);
    }
    return q.normalized();
  }

  public Quaternion normalized() {
    double n = Math.sqrt(w * w + x * x + y * y + z * z);
    return new Quaternion(w / n, x / n, y / n, z / n);
  }

  public double dot(Quaternion o) {
    return w * o.w + x * o.x + y * o.y + z * o.z;
  }

  /** The rotation matrix. */
  public Mat3 toMatrix() {
    return Mat3.ofRows(
        1 - 2 * (y * y + z * z),
        2 * (x * y - w * z),
        2 * (x * z + w * y),
        2 * (x * y + w * z),
        1 - 2 * (x * x + z * z),
        2 * (y * z - w * x),
        2 * (x * z - w * y),
        2 * (y * z + w * x),
        1 - 2 * (x * x + y * y));
  }

  /**
   * Spherical linear interpolation from {@code a} (u = 0) to {@code b} (u = 1) along the shorter
   * arc, at constant angular speed.
   */
  public static Quaternion slerp(Quaternion a, Quaternion b, double u) {
    double d = a.dot(b);
    if (d < 0) { // q and −q are one rotation: take the short way
      b = new Quaternion(-b.w, -b.x, -b.y, -b.z);
      d = -d;
    }
    if (d > 0.9995) { // nearly equal: linear, then normalized, avoids dividing by sin ≈ 0
      return new Quaternion(
              a.w + u * (b.w - a.w),
              a.x + u * (b.x - a.x),
              a.y + u * (b.y - a.y),
              a.z + u * (b.z - a.z))
          .normalized();
    }
    double theta = Math.acos(Math.min(1, d));
    double s = Math.sin(theta);
    double ka = Math.sin((1 - u) * theta) / s;
    double kb = Math.sin(u * theta) / s;
    return new Quaternion(
        ka * a.w + kb * b.w, ka * a.x + kb * b.x, ka * a.y + kb * b.y, ka * a.z + kb * b.z);
  }
}
