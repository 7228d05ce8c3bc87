package org.leversc.fiji.volume;

/** Default channel colours where the data brings none. */
public final class ChannelColors {

  private static final double[][] PALETTE = {
    {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, 1, 1}, {1, 0, 1}, {1, 1, 0}, {1, 0.5, 0}, {0.5, 0, 1}
  };

  private ChannelColors() {}

  /**
   * White for a single channel; for several, ImageJ's composite order (red, green, blue, cyan,
   * magenta, yellow), then further distinct hues.
   */
  public static double[] defaultColor(int channel, int channels) {
    if (channels == 1) {
      return new double[] {1, 1, 1};
    }
    if (channel < PALETTE.length) {
      return PALETTE[channel].clone();
    }
    // Golden-angle hues keep later channels apart from each other.
    double hue = (channel * 0.381966) % 1.0;
    java.awt.Color c = java.awt.Color.getHSBColor((float) hue, 1f, 1f);
    return new double[] {c.getRed() / 255.0, c.getGreen() / 255.0, c.getBlue() / 255.0};
  }
}
