package org.leversc.fiji.volume;

import java.util.List;
import org.leversc.fiji.math.LengthUnit;
import org.leversc.fiji.math.Vec3;
import org.leversc.fiji.math.VolumeGeometry;

/**
 * A multichannel, multi-time-point volume stored as 8-bit ({@code byte[]}) or 16-bit unsigned
 * ({@code short[]}) arrays. A stored value s of channel c means the normalized value {@code v = s /
 * full_c} and the raw value {@link ChannelInfo#rawOf} (SPEC §2); {@code full_c} is the storage's
 * largest value, or {@code max_c − min_c} where 16-bit storage holds integer data exactly. Channels
 * are kept in groups of {@value #GROUP} (the last group may hold fewer), one array per (time,
 * group), interleaved fastest: channel {@code c} of group {@code g} at voxel {@code i = x + X·(y +
 * Y·z)} is element {@code (c − GROUP·g) + n·i}, {@code n} the group's channel count. That is the
 * layout of a {@code /loadfig} lbin part and of an R/RG/RGB/RGBA texture, so uploads from either
 * end need no reshuffling.
 *
 * <p>A volume may be a downsampled copy of a larger original; {@link #sourceGeometry()} is then the
 * original grid, in which all coordinates are reported, and both grids span the same world box.
 */
public final class Volume {

  /** Channels per stored group: an RGBA texture's worth. */
  public static final int GROUP = ChannelLayout.GROUP;

  private final VolumeGeometry geometry;
  private final VolumeGeometry sourceGeometry;
  private final int channels;
  private final int frames;
  private final int bitDepth;
  private final Object[][] data;
  private final List<ChannelInfo> channelInfo;
  private final String note;
  private int sourceBits = 8;
  private String unit = LengthUnit.MICROMETRE;
  private volatile Object[] changed; // per time point, a token once written in place

  Volume(
      VolumeGeometry geometry,
      VolumeGeometry sourceGeometry,
      int bitDepth,
      Object[][] data,
      List<ChannelInfo> channelInfo,
      String note) {
    this.geometry = geometry;
    this.sourceGeometry = sourceGeometry;
    this.bitDepth = bitDepth;
    this.frames = data.length;
    this.channels = channelInfo.size();
    this.data = data;
    if (data[0].length != groupsOf(channels)) {
      throw new IllegalArgumentException(
          data[0].length + " arrays for " + channels + " channels in groups of " + GROUP);
    }
    this.channelInfo = List.copyOf(channelInfo);
    this.note = note;
  }

  /** The stored voxel grid (what the textures hold). */
  public VolumeGeometry geometry() {
    return geometry;
  }

  /** The original voxel grid, in which coordinates are shown and reported. */
  public VolumeGeometry sourceGeometry() {
    return sourceGeometry;
  }

  public int sizeX() {
    return geometry.dim(0);
  }

  public int sizeY() {
    return geometry.dim(1);
  }

  public int sizeZ() {
    return geometry.dim(2);
  }

  public int channels() {
    return channels;
  }

  public int frames() {
    return frames;
  }

  /** 8 or 16. */
  public int bitDepth() {
    return bitDepth;
  }

  /** The stored value that means 1.0: 255 or 65535. */
  public int maxRaw() {
    return bitDepth == 8 ? 255 : 65535;
  }

  public long voxelsPerChannel() {
    return (long) sizeX() * sizeY() * sizeZ();
  }

  /** Bytes of one time point of all channels as textures. */
  public long bytesPerFrame() {
    return voxelsPerChannel() * channels * (bitDepth / 8);
  }

  public List<ChannelInfo> channelInfo() {
    return channelInfo;
  }

  /** Why this volume differs from its source (it was downsampled), or null. */
  public String note() {
    return note;
  }

  public boolean isDownsampled() {
    return !java.util.Arrays.equals(geometry.dims(), sourceGeometry.dims());
  }

  /** Groups of channels stored for {@code channels} channels. */
  public static int groupsOf(int channels) {
    return new ChannelLayout(channels).groups();
  }

  /** How this volume's channels are laid out in its arrays. */
  public ChannelLayout layout() {
    return new ChannelLayout(channels);
  }

  /** Number of channel groups: one array (and one texture) per group and time point. */
  public int groups() {
    return data[0].length;
  }

  /** Channels in group {@code g}: {@value #GROUP}, or fewer in the last group. */
  public int groupChannels(int g) {
    return channelsInGroup(channels, g);
  }

  /** Channels in group {@code g} of an image of {@code channels} channels. */
  public static int channelsInGroup(int channels, int g) {
    return new ChannelLayout(channels).groupChannels(g);
  }

  /**
   * The 8-bit data of one group at one time point, its channels interleaved (shared, not copied: do
   * not modify).
   */
  public byte[] groupBytes(int t, int g) {
    if (bitDepth != 8) {
      throw new IllegalStateException("volume is " + bitDepth + "-bit");
    }
    return (byte[]) data[t][g];
  }

  /**
   * The 16-bit data of one group at one time point, its channels interleaved (shared, not copied:
   * do not modify).
   */
  public short[] groupShorts(int t, int g) {
    if (bitDepth != 16) {
      throw new IllegalStateException("volume is " + bitDepth + "-bit");
    }
    return (short[]) data[t][g];
  }

  /** A copy of one 8-bit channel at one time point, indexed {@code x + X·(y + Y·z)}. */
  public byte[] channelBytes(int t, int c) {
    byte[] out = new byte[(int) voxelsPerChannel()];
    copyChannel(t, c, 0, out);
    return out;
  }

  /** Copies {@code dest.length} voxels of one 8-bit channel, from voxel index {@code start} on. */
  public void copyChannel(int t, int c, int start, byte[] dest) {
    ChannelLayout l = layout();
    byte[] group = groupBytes(t, ChannelLayout.group(c));
    int n = l.stride(c);
    if (n == 1) {
      System.arraycopy(group, start, dest, 0, dest.length);
      return;
    }
    for (int i = 0, j = l.index(c, start); i < dest.length; i++, j += n) {
      dest[i] = group[j];
    }
  }

  /** Stored value at a flat voxel index, 0…{@link #maxRaw()}. */
  public int raw(int t, int c, int index) {
    int g = ChannelLayout.group(c);
    int at = layout().index(c, index);
    return bitDepth == 8 ? ((byte[]) data[t][g])[at] & 0xff : ((short[]) data[t][g])[at] & 0xffff;
  }

  /** Normalized value at a voxel of the stored grid. */
  public double value(int t, int c, int x, int y, int z) {
    return Math.min(1, raw(t, c, x + sizeX() * (y + sizeY() * z)) / (double) full(c));
  }

  /** The source's own (raw) value at a voxel of the stored grid (SPEC §2). */
  public double sourceValue(int t, int c, int x, int y, int z) {
    return channelInfo.get(c).rawOf(raw(t, c, x + sizeX() * (y + sizeY() * z)));
  }

  private int full(int c) {
    return channelInfo.get(c).full();
  }

  /**
   * What part of the texture range channel c's normalized range [0, 1] spans: {@code full_c /}
   * {@link #maxRaw()}. A renderer that samples {@code s / maxRaw} compares it with levels scaled by
   * this, so exact storage needs no other change to the ray march.
   */
  public double textureFraction(int c) {
    return full(c) / (double) maxRaw();
  }

  /** Whether channel c's raw values are stored exactly (SPEC §2). */
  public boolean isExact(int c) {
    return channelInfo.get(c).exact();
  }

  /** A value of one channel at a stored voxel. */
  @FunctionalInterface
  private interface VoxelValue {
    double at(int t, int c, int x, int y, int z);
  }

  /** Each channel's value at the stored voxel nearest a source position, or null outside. */
  private double[] atSource(int t, Vec3 sourceVoxel, VoxelValue value) {
    if (!sourceGeometry.containsVoxel(sourceVoxel)) {
      return null;
    }
    Vec3 v = sourceToStored(sourceVoxel);
    int x = clampRound(v.x(), sizeX());
    int y = clampRound(v.y(), sizeY());
    int z = clampRound(v.z(), sizeZ());
    double[] out = new double[channels];
    for (int c = 0; c < channels; c++) {
      out[c] = value.at(t, c, x, y, z);
    }
    return out;
  }

  /**
   * Normalized value of each channel at the nearest stored voxel to a position in the original
   * grid, or null where the position is outside the volume.
   */
  public double[] valuesAtSource(int t, Vec3 sourceVoxel) {
    return atSource(t, sourceVoxel, this::value);
  }

  /**
   * Raw value of each channel at the nearest stored voxel to a position in the original grid, or
   * null where the position is outside the volume.
   */
  public double[] rawAtSource(int t, Vec3 sourceVoxel) {
    return atSource(t, sourceVoxel, this::sourceValue);
  }

  /**
   * This volume with time point t's arrays replaced and the channels described anew (the caller has
   * already rewritten what the new description changes). The other time points' arrays are shared.
   */
  Volume withFrame(int t, Object[] groups, List<ChannelInfo> info, Object[][] others) {
    Object[][] d = others != null ? others : data.clone();
    d[t] = groups;
    return new Volume(geometry, sourceGeometry, bitDepth, d, info, note)
        .fromBits(sourceBits)
        .inUnit(unit);
  }

  /**
   * This one-time-point volume as the first of {@code frames}: the others hold stored 0 (each
   * channel's min) until replaced, in one array per group that they share and nothing writes.
   */
  Volume padded(int frames) {
    if (frames == this.frames) {
      return this;
    }
    Object[][] d = new Object[frames][];
    d[0] = data[0];
    Object[] zeros = new Object[data[0].length];
    for (int g = 0; g < zeros.length; g++) {
      int len = java.lang.reflect.Array.getLength(data[0][g]);
      zeros[g] = bitDepth == 8 ? new byte[len] : (Object) new short[len];
    }
    for (int t = 1; t < frames; t++) {
      d[t] = zeros;
    }
    return new Volume(geometry, sourceGeometry, bitDepth, d, channelInfo, note)
        .fromBits(sourceBits)
        .inUnit(unit);
  }

  Volume fromBits(int bits) {
    sourceBits = bits;
    return this;
  }

  Volume inUnit(String u) {
    unit = LengthUnit.canonical(u);
    return this;
  }

  /**
   * The length unit of the voxel size (SPEC §2 "Units"): canonical, {@link LengthUnit#VOXELS} for
   * an uncalibrated image.
   */
  public String unit() {
    return unit;
  }

  /** Bits of the source's own values: 8 (uint8) or more (stored at 16 unless memory forbids). */
  public int sourceBits() {
    return sourceBits;
  }

  /**
   * An opaque token for time point t's stored data: equal (identical) for two volumes exactly where
   * they share that data, so a renderer can keep what it made from it across volumes.
   */
  public Object frameIdentity(int t) {
    Object[] c = changed;
    return c == null || c[t] == null ? data[t] : c[t];
  }

  /**
   * Says that time point t's arrays were written in place (a multiresolution preview filling in the
   * background): from now on {@link #frameIdentity} is a new token for it, so a renderer makes
   * again what it made from them. Writes before this call are seen by a renderer that reads the new
   * token.
   */
  public synchronized void contentChanged(int t) {
    Object[] c = changed == null ? new Object[frames] : changed.clone();
    c[t] = new Object();
    changed = c;
  }

  /** The arrays of one time point (shared). */
  Object[] frameArrays(int t) {
    return data[t];
  }

  private static int clampRound(double v, int n) {
    return (int) Math.max(0, Math.min(n - 1, Math.floor(v + 0.5)));
  }

  /** Maps a continuous coordinate of the original grid to the stored grid. */
  public Vec3 sourceToStored(Vec3 sourceVoxel) {
    return geometry.worldToVoxel(sourceGeometry.voxelToWorld(sourceVoxel));
  }
}
