package org.leversc.fiji.volume;

import java.util.List;

/**
 * An uploaded image (SPEC §6 {@code /loadfig}): uint8 or uint16 channels held as {@link Volume}
 * stores them, one array per (time point, group of {@link Volume#GROUP} channels), interleaved
 * fastest. The loader adopts the arrays: uint8 ones unchanged, uint16 ones turned into stored
 * values in place. With a raw scale (the header's {@code RawScale}) a value q on the wire stands
 * for {@code offset + step·q}: planes, ranges and everything the volume reports are in those, the
 * image's own, units.
 */
public final class UploadSource implements VoxelSource {

  private final int[] dims;
  private final double[] voxelSize;
  private final List<String> names;
  private final Object[][] groups; // [t][g]: byte[] or short[]
  private final int bits;
  private final double[][] known; // measured [min, max] per channel (uint16), or null
  private final double[][] fixed; // ValueRange per channel, or null
  private final double[][] scale; // RawScale [offset, step] per channel, or null
  private String unit = org.leversc.fiji.math.LengthUnit.MICROMETRE;

  /**
   * @param bits 8 or 16
   * @param groups [t][g] arrays: {@code byte[]} for 8 bits, {@code short[]} for 16
   * @param known per channel the [min, max] of the values sent, or null (8 bits: 0…255)
   * @param fixed per channel the range the header fixed ({@code ValueRange}), or null
   * @throws IllegalArgumentException naming what disagrees with the dimensions
   */
  public UploadSource(
      int[] dims,
      double[] voxelSize,
      List<String> names,
      int bits,
      Object[][] groups,
      double[][] known,
      double[][] fixed) {
    this(dims, voxelSize, names, bits, groups, known, fixed, null);
  }

  /**
   * @param scale per channel [offset, step] (step &gt; 0): wire value q means {@code offset +
   *     step·q}; null for q itself. {@code fixed} is then in those units.
   */
  public UploadSource(
      int[] dims,
      double[] voxelSize,
      List<String> names,
      int bits,
      Object[][] groups,
      double[][] known,
      double[][] fixed,
      double[][] scale) {
    if (bits != 8 && bits != 16) {
      throw new IllegalArgumentException("bits must be 8 or 16, got " + bits);
    }
    long voxels = (long) dims[0] * dims[1] * dims[2];
    int channels = names.size();
    for (int t = 0; t < groups.length; t++) {
      if (groups[t].length != Volume.groupsOf(channels)) {
        throw new IllegalArgumentException(
            groups[t].length + " channel groups for " + channels + " channels");
      }
      for (int g = 0; g < groups[t].length; g++) {
        long want = voxels * Volume.channelsInGroup(channels, g);
        Object a = groups[t][g];
        long len =
            a instanceof byte[] b && bits == 8
                ? b.length
                : a instanceof short[] s && bits == 16 ? s.length : -1;
        if (len != want) {
          throw new IllegalArgumentException(
              "time point "
                  + t
                  + ", channel group "
                  + (g + 1)
                  + " has "
                  + len
                  + " values, needs "
                  + want);
        }
      }
    }
    this.dims = dims.clone();
    this.voxelSize = voxelSize.clone();
    this.names = List.copyOf(names);
    this.groups = groups;
    this.bits = bits;
    this.known = known;
    this.fixed = fixed;
    if (scale != null) {
      if (scale.length != names.size()) {
        throw new IllegalArgumentException(
            "RawScale has " + scale.length + " entries for " + names.size() + " channels");
      }
      for (double[] s : scale) {
        if (s.length != 2 || !Double.isFinite(s[0]) || !(s[1] > 0) || !Double.isFinite(s[1])) {
          throw new IllegalArgumentException(
              "RawScale entries must be [offset, step] with finite offset and step > 0");
        }
      }
    }
    this.scale = scale;
  }

  private double offset(int c) {
    return scale == null ? 0 : scale[c][0];
  }

  private double step(int c) {
    return scale == null ? 1 : scale[c][1];
  }

  @Override
  public int sizeX() {
    return dims[0];
  }

  @Override
  public int sizeY() {
    return dims[1];
  }

  @Override
  public int sizeZ() {
    return dims[2];
  }

  @Override
  public int channels() {
    return names.size();
  }

  @Override
  public int frames() {
    return groups.length;
  }

  @Override
  public double[] voxelSize() {
    return voxelSize.clone();
  }

  /** This source with its voxel size in {@code unit} (the header's {@code PhysicalUnit}). */
  public UploadSource withUnit(String unit) {
    UploadSource u = new UploadSource(dims, voxelSize, names, bits, groups, known, fixed, scale);
    u.unit = org.leversc.fiji.math.LengthUnit.canonical(unit);
    return u;
  }

  @Override
  public String unit() {
    return unit;
  }

  @Override
  public int bitsPerValue() {
    return bits;
  }

  /** True unless a raw scale makes some wire values stand for fractions. */
  @Override
  public boolean integerValues() {
    if (scale != null) {
      for (double[] s : scale) {
        if (s[0] != Math.rint(s[0]) || s[1] != Math.rint(s[1])) {
          return false;
        }
      }
    }
    return true;
  }

  @Override
  public double[] rawScale(int c) {
    return scale == null ? null : scale[c].clone();
  }

  @Override
  public void readPlane(int t, int c, int z, float[] dest) {
    ChannelLayout l = new ChannelLayout(names.size());
    int g = ChannelLayout.group(c);
    int n = l.stride(c);
    int plane = dims[0] * dims[1];
    int at = l.index(c, plane * z);
    if (groups[t][g] instanceof byte[] d) {
      for (int i = 0; i < plane; i++, at += n) {
        dest[i] = d[at] & 0xff;
      }
    } else {
      short[] d = (short[]) groups[t][g];
      for (int i = 0; i < plane; i++, at += n) {
        dest[i] = d[at] & 0xffff;
      }
    }
    if (scale != null) {
      double offset = offset(c);
      double step = step(c);
      for (int i = 0; i < plane; i++) {
        dest[i] = (float) (offset + step * dest[i]);
      }
    }
  }

  /** Hands the group's array to the loader, which keeps it: the caller must not change it. */
  @Override
  public byte[] adoptUint8Group(int t, int g) {
    return groups[t][g] instanceof byte[] b ? b : null;
  }

  /** Hands the group's array to the loader, which rewrites it in place and keeps it. */
  @Override
  public short[] adoptUint16Group(int t, int g) {
    return groups[t][g] instanceof short[] s ? s : null;
  }

  @Override
  public double[] fixedRange(int c) {
    if (fixed != null) {
      return fixed[c].clone();
    }
    return bits == 8 ? new double[] {offset(c), offset(c) + 255 * step(c)} : null;
  }

  @Override
  public double[] knownRange(int c) {
    if (known == null) {
      return null;
    }
    return new double[] {offset(c) + step(c) * known[c][0], offset(c) + step(c) * known[c][1]};
  }

  @Override
  public String channelName(int c) {
    return names.get(c);
  }
}
