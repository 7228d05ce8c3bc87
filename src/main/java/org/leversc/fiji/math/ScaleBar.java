package org.leversc.fiji.math;

/**
 * The scale bar's length: a round physical length (1, 2 or 5 × 10ⁿ) at the sampling plane's depth,
 * where a frame pixel spans a known physical size.
 */
public final class ScaleBar {

  private ScaleBar() {}

  /**
   * The physical size one frame pixel spans at an eye depth: the frame's height covers 2·z·tan(15°)
   * world units there, and a world unit is E/2 physical units (SPEC §3).
   *
   * @return the size, or NaN where the depth is not in front of the camera
   */
  public static double physicalPerPixel(VolumeGeometry grid, double eyeDepth, int height) {
    if (!(eyeDepth > 0)) {
      return Double.NaN;
    }
    double worldPerPixel = 2 * eyeDepth * Camera.TAN_HALF_FOV / height;
    return worldPerPixel * grid.physicalExtent() / 2;
  }

  /** The largest 1, 2 or 5 × 10ⁿ not above {@code max} (> 0). */
  public static double roundLength(double max) {
    if (!(max > 0) || Double.isInfinite(max)) {
      throw new IllegalArgumentException("length must be positive and finite, got " + max);
    }
    double decade = Math.pow(10, Math.floor(Math.log10(max)));
    if (decade * 10 <= max * (1 + 1e-12)) {
      decade *= 10; // log10 rounding just below a power of ten
    }
    for (double m : new double[] {5, 2, 1}) {
      if (m * decade <= max * (1 + 1e-12)) {
        return m * decade;
      }
    }
    return decade / 2; // unreachable for max ≥ decade; kept for rounding at the decade's edge
  }

  /** A length as a label: "20 µm", "0.5 mm"-style numbers without trailing zeros. */
  public static String label(double length, String unit) {
    String n =
        length >= 1 && length < 1e7 && length == Math.rint(length)
            ? Long.toString((long) length)
            : new java.math.BigDecimal(length)
                .round(new java.math.MathContext(3))
                .stripTrailingZeros()
                .toPlainString();
    return n + " " + unit;
  }
}
