package org.leversc.fiji.math;

/**
 * The per-channel quadratic transfer function of SPEC §4: the quadratic through (dark, 0), ((dark +
 * bright)/2, medium) and (bright, 1), clamped so that it stays monotonic.
 */
public final class TransferFunction {

  private TransferFunction() {}

  /**
   * Intensity for a normalized value.
   *
   * @param v the voxel value in [0, 1]
   * @param dark value mapped to 0 (dark ≤ bright)
   * @param medium intensity at the midpoint, in [0, 1]
   * @param bright value mapped to 1; dark = bright is a step at dark
   */
  public static double intensity(double v, double dark, double medium, double bright) {
    if (bright <= dark) {
      return v > dark ? 1 : 0;
    }
    double u = (v - dark) / (bright - dark);
    if (u <= 0) {
      return 0;
    }
    if (u >= 1) {
      return 1;
    }
    double i = (2 - 4 * medium) * u * u + (4 * medium - 1) * u;
    return i < 0 ? 0 : i > 1 ? 1 : i;
  }

  /**
   * The scale that stands for a step (dark = bright) in {@link #shaderCoefficients}: a power of
   * two, so that dark·scale is exact and v·scale − dark·scale has the sign of v − dark.
   */
  public static final double STEP_SCALE = 0x1p100;

  /**
   * The same function as four numbers for a branch-free evaluation (the GL raycaster's): {scale,
   * offset, qa, qb} with u = clamp(v·scale + offset, 0, 1) and i = clamp(u·(qa·u + qb), 0, 1).
   */
  public static double[] shaderCoefficients(double dark, double medium, double bright) {
    if (bright <= dark) {
      return new double[] {STEP_SCALE, -dark * STEP_SCALE, 0, 1};
    }
    double scale = 1 / (bright - dark);
    return new double[] {scale, -dark * scale, 2 - 4 * medium, 4 * medium - 1};
  }
}
