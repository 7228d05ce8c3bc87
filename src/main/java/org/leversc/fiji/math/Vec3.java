package org.leversc.fiji.math;

/** An immutable 3-vector of doubles. */
public record Vec3(double x, double y, double z) {

  public static final Vec3 ZERO = new Vec3(0, 0, 0);

  public Vec3 plus(Vec3 o) {
    return new Vec3(x + o.x, y + o.y, z + o.z);
  }

  public Vec3 minus(Vec3 o) {
    return new Vec3(x - o.x, y - o.y, z - o.z);
  }

  public Vec3 times(double s) {
    return new Vec3(x * s, y * s, z * s);
  }

  public double dot(Vec3 o) {
    return x * o.x + y * o.y + z * o.z;
  }

  public Vec3 cross(Vec3 o) {
    return new Vec3(y * o.z - z * o.y, z * o.x - x * o.z, x * o.y - y * o.x);
  }

  public double length() {
    return Math.sqrt(dot(this));
  }

  public Vec3 normalized() {
    double l = length();
    return new Vec3(x / l, y / l, z / l);
  }

  /** Component {@code i} (0 = x, 1 = y, 2 = z). */
  public double get(int i) {
    return i == 0 ? x : i == 1 ? y : z;
  }

  public static Vec3 of(double[] a) {
    return new Vec3(a[0], a[1], a[2]);
  }

  public double[] toArray() {
    return new double[] {x, y, z};
  }
}
