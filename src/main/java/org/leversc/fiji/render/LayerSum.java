package org.leversc.fiji.render;

/**
 * SPEC §4's combination of the channels at one point, shared by the intensity channels ({@code
 * CpuRenderer}) and the label surfaces ({@link Labels}): each channel adds its colour weighted by
 * its opacity a, C = clamp(Σ colour·a) and A = 1 − Π(1 − a). The sum is kept in the caller's array
 * {r, g, b, a}, so that a sample allocates nothing; between {@link #begin} and {@link #end} its
 * fourth place holds Π(1 − a).
 */
final class LayerSum {

  private LayerSum() {}

  /** Starts an empty sum in {@code out}. */
  static void begin(double[] out) {
    out[0] = 0;
    out[1] = 0;
    out[2] = 0;
    out[3] = 1;
  }

  /** Adds a channel of colour (r, g, b) at opacity a. */
  static void add(double[] out, double r, double g, double b, double a) {
    out[0] += r * a;
    out[1] += g * a;
    out[2] += b * a;
    out[3] *= 1 - a;
  }

  /** Ends the sum: {@code out} is the layer {C, A}, C premultiplied and clamped. */
  static void end(double[] out) {
    out[0] = Math.min(1, out[0]);
    out[1] = Math.min(1, out[1]);
    out[2] = Math.min(1, out[2]);
    out[3] = 1 - out[3];
  }
}
