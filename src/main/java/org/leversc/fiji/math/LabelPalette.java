package org.leversc.fiji.math;

/**
 * The colours of a label channel's ids (SPEC §4 "Label channels"): a fixed function of the id, so
 * the same id has the same colour in every frame and figure, shuffled (a hash of the id picks the
 * hue, saturation and value) so that neighbouring ids look different. Id 0 is empty and has no
 * colour. Each component is a multiple of 1/255, which an 8-bit lookup texture holds exactly.
 */
public final class LabelPalette {

  private LabelPalette() {}

  /** The colour of id (≠ 0) as RGB in [0, 1]. */
  public static double[] color(long id) {
    long h = mix(id);
    double hue = (h & 0xffff) / 65536.0;
    double sat = 0.55 + 0.45 * ((h >>> 16) & 0xff) / 255.0;
    double val = 0.75 + 0.25 * ((h >>> 24) & 0xff) / 255.0;
    double[] rgb = hsv(hue, sat, val);
    for (int c = 0; c < 3; c++) {
      rgb[c] = Math.round(rgb[c] * 255) / 255.0;
    }
    return rgb;
  }

  /** A 64-bit finalizer: every bit of the id moves about half the bits of the result. */
  private static long mix(long z) {
    z += 0x9E3779B97F4A7C15L;
    z = (z ^ (z >>> 30)) * 0xBF58476D1CE4E5B9L;
    z = (z ^ (z >>> 27)) * 0x94D049BB133111EBL;
    return z ^ (z >>> 31);
  }

  private static double[] hsv(double h, double s, double v) {
    double x = h * 6;
    int sector = (int) Math.floor(x) % 6;
    double f = x - Math.floor(x);
    double p = v * (1 - s);
    double q = v * (1 - s * f);
    double t = v * (1 - s * (1 - f));
    return switch (sector) {
      case 0 -> new double[] {v, t, p};
      case 1 -> new double[] {q, v, p};
      case 2 -> new double[] {p, v, t};
      case 3 -> new double[] {p, q, v};
      case 4 -> new double[] {t, p, v};
      default -> new double[] {v, p, q};
    };
  }
}
