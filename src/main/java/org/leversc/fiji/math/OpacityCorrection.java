package org.leversc.fiji.math;

/**
 * SPEC §4's opacity correction for the step, A' = 1 − (1 − A)^(1/sampleRate), as the ratio g(A) =
 * A'/A, and polynomials that stand for g within float precision where a frame's sample opacities
 * are bounded away from 1.
 *
 * <p>Why: the GL raycaster needs A' and C_s·A'/A_s for every sample, a power and a division. Where
 * every sample's opacity is at most aMax < 1 (the channels' opacities bound it: A_s ≤ 1 − Π(1 −
 * alpha_c)), g is analytic on [0, aMax] (its only singularity is at A = 1) and a polynomial of low
 * degree matches it to float rounding; then A' = A·g(A) and the colour weight is T·g(A), a few
 * multiply-adds instead (a software rasterizer pays for every operation of a power). Each fit is
 * checked against g before it is used, and frames where none is close enough keep the power.
 */
public final class OpacityCorrection {

  private OpacityCorrection() {}

  /**
   * The degrees tried, cheapest first. The raycaster compiles a program per degree (about 0.2 s
   * each under llvmpipe, once), so a few well spread degrees rather than every one.
   */
  public static final int[] DEGREES = {3, 6, 12};

  /**
   * The largest relative error of a fit, in float coefficients and over [0, aMax], for it to be
   * used: that of a float32 power, so that frames stay what the power draws.
   */
  public static final double TOLERANCE = 3e-7;

  /**
   * g(a) = (1 − (1 − a)^k)/a for a in (0, 1], and its limit k at a = 0.
   *
   * @param k 1/sampleRate
   */
  public static double ratio(double k, double a) {
    if (a == 0) {
      return k;
    }
    return -Math.expm1(k * Math.log1p(-a)) / a;
  }

  /**
   * The coefficients c_0…c_n, as floats, of the cheapest polynomial Σ c_i·a^i within {@link
   * #TOLERANCE} of {@link #ratio} over [0, aMax], or null where none of {@link #DEGREES} is.
   *
   * @param k 1/sampleRate
   * @param aMax the largest sample opacity of the frame, below 1
   */
  public static float[] fit(double k, double aMax) {
    if (!(aMax < 1) || !(k > 0)) {
      return null;
    }
    // Each frame asks (a fit and its check take up to 2 ms); views change far more often than
    // opacities and sample rates, so the last few answers are kept.
    Key key = new Key(k, aMax);
    synchronized (RECENT) {
      if (RECENT.containsKey(key)) {
        float[] c = RECENT.get(key);
        return c == null ? null : c.clone();
      }
    }
    float[] found = null;
    double span = Math.max(aMax, 1e-3); // a tiny range fits as well as its neighbourhood
    for (int degree : DEGREES) {
      float[] c = interpolate(k, span, degree);
      if (maxRelativeError(c, k, span) <= TOLERANCE) {
        found = c;
        break;
      }
    }
    synchronized (RECENT) {
      RECENT.put(key, found);
    }
    return found == null ? null : found.clone();
  }

  private record Key(double k, double aMax) {}

  private static final java.util.Map<Key, float[]> RECENT =
      new java.util.LinkedHashMap<>(16, 0.75f, true) {
        @Override
        protected boolean removeEldestEntry(java.util.Map.Entry<Key, float[]> eldest) {
          return size() > 32;
        }
      };

  /** Σ c_i·a^i by Horner's rule in float, as the shader evaluates it. */
  public static float evaluate(float[] c, float a) {
    float g = c[c.length - 1];
    for (int i = c.length - 2; i >= 0; i--) {
      g = g * a + c[i];
    }
    return g;
  }

  /** The largest relative difference between the polynomial (in float) and g over [0, aMax]. */
  public static double maxRelativeError(float[] c, double k, double aMax) {
    double worst = 0;
    int n = 4000;
    for (int i = 0; i <= n; i++) {
      double a = aMax * i / n;
      double g = ratio(k, a);
      worst = Math.max(worst, Math.abs(evaluate(c, (float) a) - g) / g);
    }
    return worst;
  }

  /**
   * The polynomial of the given degree through g at the Chebyshev points of [0, span], in monomial
   * coefficients (solved in double by Gaussian elimination: at these degrees and on [0, 1) the
   * system is well enough conditioned, and the check afterwards catches any loss).
   */
  private static float[] interpolate(double k, double span, int degree) {
    int n = degree + 1;
    double[][] m = new double[n][n + 1];
    for (int j = 0; j < n; j++) {
      double a = span * 0.5 * (1 - Math.cos(Math.PI * (j + 0.5) / n));
      double p = 1;
      for (int i = 0; i < n; i++) {
        m[j][i] = p;
        p *= a;
      }
      m[j][n] = ratio(k, a);
    }
    for (int col = 0; col < n; col++) {
      int pivot = col;
      for (int r = col + 1; r < n; r++) {
        if (Math.abs(m[r][col]) > Math.abs(m[pivot][col])) {
          pivot = r;
        }
      }
      double[] t = m[col];
      m[col] = m[pivot];
      m[pivot] = t;
      for (int r = 0; r < n; r++) {
        if (r != col) {
          double f = m[r][col] / m[col][col];
          for (int i = col; i <= n; i++) {
            m[r][i] -= f * m[col][i];
          }
        }
      }
    }
    float[] c = new float[n];
    for (int i = 0; i < n; i++) {
      c[i] = (float) (m[i][n] / m[i][i]);
    }
    return c;
  }
}
