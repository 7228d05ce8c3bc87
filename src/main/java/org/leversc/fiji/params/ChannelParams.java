package org.leversc.fiji.params;

import java.util.Arrays;

/**
 * The render parameters of one channel (SPEC §5), immutable.
 *
 * @param alpha channel opacity in [0, 1]
 * @param dark transfer-function start in [0, 1]
 * @param medium intensity at the midpoint in [0, 1]
 * @param bright transfer-function end in [dark, 1]
 * @param color RGB in [0, 1] (wire name {@code color_})
 * @param visible whether the channel is shown
 */
public record ChannelParams(
    double alpha, double dark, double medium, double bright, double[] color, boolean visible) {

  public ChannelParams {
    color = color.clone();
  }

  @Override
  public double[] color() {
    return color.clone();
  }

  public ChannelParams withAlpha(double a) {
    return new ChannelParams(a, dark, medium, bright, color, visible);
  }

  public ChannelParams withLevels(double d, double m, double b) {
    return new ChannelParams(alpha, d, m, b, color, visible);
  }

  public ChannelParams withColor(double[] rgb) {
    return new ChannelParams(alpha, dark, medium, bright, rgb, visible);
  }

  public ChannelParams withVisible(boolean v) {
    return new ChannelParams(alpha, dark, medium, bright, color, v);
  }

  /** The opacity the renderers use: alpha, or 0 for a hidden channel. */
  public double effectiveAlpha() {
    return visible ? alpha : 0;
  }

  /**
   * @throws InvalidParameterException naming the bad field of {@code renderParams[index]}
   */
  public void validate(int index) {
    String p = "renderParams[" + index + "].";
    unit(p + "alpha", alpha);
    unit(p + "dark", dark);
    unit(p + "medium", medium);
    unit(p + "bright", bright);
    if (dark > bright) {
      throw new InvalidParameterException(
          p + "dark", "must not exceed bright (" + bright + "), got " + dark);
    }
    ViewParams.requireUnit(p + "color_", color, 3);
  }

  private static void unit(String field, double v) {
    if (!(v >= 0 && v <= 1)) {
      throw new InvalidParameterException(field, "must be in [0, 1], got " + v);
    }
  }

  @Override
  public boolean equals(Object o) {
    return o instanceof ChannelParams c
        && alpha == c.alpha
        && dark == c.dark
        && medium == c.medium
        && bright == c.bright
        && Arrays.equals(color, c.color)
        && visible == c.visible;
  }

  @Override
  public int hashCode() {
    return Double.hashCode(alpha) * 31 + Double.hashCode(dark) * 7 + Arrays.hashCode(color);
  }

  @Override
  public String toString() {
    return "ChannelParams[alpha="
        + alpha
        + ", dark="
        + dark
        + ", medium="
        + medium
        + ", bright="
        + bright
        + ", color="
        + Arrays.toString(color)
        + ", visible="
        + visible
        + "]";
  }
}
