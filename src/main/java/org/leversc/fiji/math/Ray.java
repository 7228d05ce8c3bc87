package org.leversc.fiji.math;

/** A ray in world space with a unit direction; distances along it are world units. */
public record Ray(Vec3 origin, Vec3 direction) {

  public Vec3 at(double t) {
    return origin.plus(direction.times(t));
  }

  /**
   * The part of the ray inside the axis-aligned box [-h, h], starting no earlier than the origin (a
   * camera inside the box starts there).
   *
   * @return {tEnter, tExit}, or null where the ray misses the box
   */
  public double[] clipToBox(Vec3 h) {
    double t0 = 0;
    double t1 = Double.POSITIVE_INFINITY;
    for (int a = 0; a < 3; a++) {
      double o = origin.get(a);
      double d = direction.get(a);
      double half = h.get(a);
      if (d == 0) {
        if (o < -half || o > half) {
          return null;
        }
        continue;
      }
      double ta = (-half - o) / d;
      double tb = (half - o) / d;
      t0 = Math.max(t0, Math.min(ta, tb));
      t1 = Math.min(t1, Math.max(ta, tb));
    }
    return t1 > t0 ? new double[] {t0, t1} : null;
  }
}
