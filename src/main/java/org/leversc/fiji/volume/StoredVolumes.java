package org.leversc.fiji.volume;

import java.util.List;
import java.util.function.DoubleToIntFunction;
import org.leversc.fiji.math.VolumeGeometry;

/**
 * 16-bit volumes whose stored arrays are filled outside {@link VolumeLoader}, under exactly the
 * loader's raw → stored mapping: the in-core preview of a multiresolution image (its coarsest
 * level, placed in level 0's grid) and the bricks of its finer levels share that mapping, so a
 * brick of the coarsest level holds the volume's own stored values.
 */
public final class StoredVolumes {

  private StoredVolumes() {}

  /**
   * A channel stored at 16 bits over the raw range [min, max] as the loader stores one: exactly as
   * {@code raw − min} where the data are integers and the range spans at most 65535, else quantized
   * onto 0…65535. The range is fixed: raw values outside it are clamped.
   *
   * @param dark initial dark level, normalized
   * @param bright initial bright level, normalized, ≥ dark
   * @param integral whether every raw value is an integer
   */
  public static ChannelInfo channel16(
      String name,
      double[] color,
      double dark,
      double bright,
      double min,
      double max,
      boolean integral) {
    if (!(max >= min) || Double.isInfinite(min) || Double.isInfinite(max)) {
      throw new IllegalArgumentException(
          "channel range must be finite, min ≤ max: " + min + "…" + max);
    }
    return VolumeLoader.Mapping.of(min, max, integral, 16, 65535, true)
        .info(name, color, dark, bright);
  }

  /**
   * The stored value of a raw one under a channel's mapping, as {@link VolumeLoader} stores it (NaN
   * as 0, as the loader reads it).
   */
  public static DoubleToIntFunction storing(ChannelInfo c) {
    VolumeLoader.Mapping m =
        new VolumeLoader.Mapping(c.min(), c.max(), c.full(), c.exact(), c.rangeFixed());
    return raw -> m.store(Double.isNaN(raw) ? 0 : raw);
  }

  /**
   * A 16-bit volume from stored arrays.
   *
   * @param stored the grid the arrays hold
   * @param original the grid coordinates are reported in, spanning the same world box
   * @param data per time point, per channel group, the group's channels interleaved as {@link
   *     Volume} keeps them (taken, not copied)
   * @param info each channel's description ({@link #channel16})
   * @param note why the volume differs from its source, or null
   * @throws IllegalArgumentException where an array's length does not match the grid
   */
  public static Volume volume16(
      VolumeGeometry stored,
      VolumeGeometry original,
      short[][][] data,
      List<ChannelInfo> info,
      String note) {
    ChannelLayout layout = new ChannelLayout(info.size());
    long voxels = (long) stored.dim(0) * stored.dim(1) * stored.dim(2);
    if (data.length < 1) {
      throw new IllegalArgumentException("a volume needs at least one time point");
    }
    Object[][] d = new Object[data.length][];
    for (int t = 0; t < data.length; t++) {
      if (data[t].length != layout.groups()) {
        throw new IllegalArgumentException(
            data[t].length + " arrays at time " + t + " for " + info.size() + " channels");
      }
      for (int g = 0; g < layout.groups(); g++) {
        if (data[t][g].length != layout.groupLength(g, voxels)) {
          throw new IllegalArgumentException(
              "group "
                  + g
                  + " at time "
                  + t
                  + " holds "
                  + data[t][g].length
                  + " values, the grid "
                  + layout.groupLength(g, voxels));
        }
      }
      d[t] = data[t].clone();
    }
    return new Volume(stored, original, 16, d, info, note).fromBits(16);
  }

  /** {@link #volume16} with the voxel size in a length unit (any common spelling). */
  public static Volume volume16(
      VolumeGeometry stored,
      VolumeGeometry original,
      short[][][] data,
      List<ChannelInfo> info,
      String note,
      String unit) {
    return volume16(stored, original, data, info, note).inUnit(unit);
  }
}
