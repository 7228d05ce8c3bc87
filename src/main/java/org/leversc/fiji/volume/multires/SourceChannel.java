package org.leversc.fiji.volume.multires;

import org.leversc.fiji.math.ColorMap;

/**
 * What a multiresolution source's metadata says about one channel (OME-Zarr {@code omero}); NaN or
 * null where it says nothing.
 *
 * @param name channel name, or null
 * @param color RGB in [0, 1], or null
 * @param min the raw value that normalizes to 0 ({@code window.min}), or NaN
 * @param max the raw value that normalizes to 1 ({@code window.max}), or NaN
 * @param start the initial dark level as a raw value ({@code window.start}), or NaN
 * @param end the initial bright level as a raw value ({@code window.end}), or NaN
 * @param labels whether the values are label ids (an OME-Zarr {@code labels} image, a label LUT)
 * @param lut the colour map the source gives the channel (an ImageJ LUT that is not one colour's
 *     ramp), or null for its solid colour
 */
public record SourceChannel(
    String name,
    double[] color,
    double min,
    double max,
    double start,
    double end,
    boolean labels,
    ColorMap lut) {

  /** A channel with no colour map of its own. */
  public SourceChannel(
      String name,
      double[] color,
      double min,
      double max,
      double start,
      double end,
      boolean labels) {
    this(name, color, min, max, start, end, labels, null);
  }

  /** A channel of intensities. */
  public SourceChannel(
      String name, double[] color, double min, double max, double start, double end) {
    this(name, color, min, max, start, end, false);
  }

  /** A channel of label ids, named. */
  public static SourceChannel labelIds(String name) {
    return new SourceChannel(name, null, Double.NaN, Double.NaN, Double.NaN, Double.NaN, true);
  }

  public SourceChannel {
    color = color == null ? null : color.clone();
  }

  /** A channel the metadata says nothing about. */
  public static SourceChannel unknown() {
    return new SourceChannel(null, null, Double.NaN, Double.NaN, Double.NaN, Double.NaN);
  }

  @Override
  public double[] color() {
    return color == null ? null : color.clone();
  }
}
