package org.leversc.fiji.math;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertNull;

import org.junit.jupiter.api.Test;

class RayTest {

  private final Vec3 h = new Vec3(1, 0.5, 0.25);

  @Test
  void entersAndLeavesTheBox() {
    Ray r = new Ray(new Vec3(0, 0, -3), new Vec3(0, 0, 1));
    assertArrayEquals(new double[] {2.75, 3.25}, r.clipToBox(h), 1e-15);
  }

  @Test
  void startsAtTheOriginWhenInside() {
    Ray r = new Ray(new Vec3(0.5, 0, 0), new Vec3(1, 0, 0));
    assertArrayEquals(new double[] {0, 0.5}, r.clipToBox(h), 1e-15);
  }

  @Test
  void missesBesideOrBehind() {
    assertNull(new Ray(new Vec3(0, 2, -3), new Vec3(0, 0, 1)).clipToBox(h));
    assertNull(new Ray(new Vec3(0, 0, 3), new Vec3(0, 0, 1)).clipToBox(h));
  }

  @Test
  void handlesDiagonalRays() {
    Vec3 d = new Vec3(1, 1, 0).normalized();
    double[] span = new Ray(new Vec3(-2, -1.5, 0), d).clipToBox(h);
    // Enters x at t√½ = 1 → t = √2; enters y at t/√2 = 1 → t = √2; leaves y at 2√2.
    assertArrayEquals(new double[] {Math.sqrt(2), 2 * Math.sqrt(2)}, span, 1e-12);
  }
}
