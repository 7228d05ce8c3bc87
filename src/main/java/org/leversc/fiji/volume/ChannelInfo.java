package org.leversc.fiji.volume;

/**
 * What a volume says about one channel, used for the initial render parameters.
 *
 * @param name channel name
 * @param color RGB in [0, 1]
 * @param dark initial dark level, normalized to [0, 1]
 * @param bright initial bright level, normalized to [0, 1], ≥ dark
 */
public record ChannelInfo(String name, double[] color, double dark, double bright) {

  public ChannelInfo {
    color = color.clone();
  }

  @Override
  public double[] color() {
    return color.clone();
  }
}
