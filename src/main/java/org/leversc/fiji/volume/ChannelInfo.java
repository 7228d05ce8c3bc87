package org.leversc.fiji.volume;

import org.leversc.fiji.math.ColorMap;

/**
 * What a volume says about one channel: its initial render parameters and how its stored values map
 * back to the source's own (raw) values (SPEC §2).
 *
 * @param name channel name
 * @param color RGB in [0, 1]
 * @param dark initial dark level, normalized to [0, 1]
 * @param bright initial bright level, normalized to [0, 1], ≥ dark
 * @param min raw value that normalizes to 0 ({@code min_c})
 * @param max raw value that normalizes to 1 ({@code max_c}); equal to min for a constant channel
 * @param full the stored value that means 1 (v = stored / full): {@code max − min} where storage is
 *     exact, else the storage's largest value (255 or 65535)
 * @param exact whether raw = min + stored holds exactly at every voxel centre (integer data whose
 *     range fits the storage)
 * @param rangeFixed whether min and max were given (lbin {@code ValueRange}, 8-bit data) rather
 *     than measured, so that a replaced time point is clamped to them instead of widening them
 * @param alpha initial opacity in (0, 1]: 1, or the first look's (SPEC §2, {@link AutoLevels})
 * @param lut the colour map the source gives the channel (an ImageJ LUT that is not one colour's
 *     ramp), or null for its solid colour
 * @param labels whether the source marks the values as label ids (SPEC §4 "Label channels")
 */
public record ChannelInfo(
    String name,
    double[] color,
    double dark,
    double bright,
    double min,
    double max,
    int full,
    boolean exact,
    boolean rangeFixed,
    double alpha,
    ColorMap lut,
    boolean labels) {

  public ChannelInfo {
    color = color.clone();
    if (full < 1) {
      throw new IllegalArgumentException("full must be ≥ 1, got " + full);
    }
    if (!(alpha > 0 && alpha <= 1)) {
      throw new IllegalArgumentException("alpha must be in (0, 1], got " + alpha);
    }
  }

  /** The same channel with the source's colour map and label marking. */
  public ChannelInfo withDisplay(ColorMap map, boolean labelIds) {
    return new ChannelInfo(
        name, color, dark, bright, min, max, full, exact, rangeFixed, alpha, map, labelIds);
  }

  @Override
  public double[] color() {
    return color.clone();
  }

  /** Whether every voxel of the channel has the same value (v = 0 throughout). */
  public boolean constant() {
    return !(max > min);
  }

  /** The raw value of a stored one: exact where {@link #exact()}, else within one stored level. */
  public double rawOf(double stored) {
    if (exact) {
      return min + stored;
    }
    return constant() ? min : min + stored * (max - min) / full;
  }

  /** The same channel with other initial levels. */
  public ChannelInfo withLevels(double newDark, double newBright) {
    return new ChannelInfo(
        name, color, newDark, newBright, min, max, full, exact, rangeFixed, alpha, lut, labels);
  }

  /** The same channel with the initial levels and opacity of a first look. */
  public ChannelInfo withLook(AutoLevels.Look look) {
    return new ChannelInfo(
        name,
        color,
        look.dark(),
        look.bright(),
        min,
        max,
        full,
        exact,
        rangeFixed,
        look.alpha(),
        lut,
        labels);
  }
}
