package org.leversc.fiji.volume;

import java.util.List;
import org.leversc.fiji.math.Vec3;
import org.leversc.fiji.math.VolumeGeometry;

/**
 * A multichannel, multi-time-point volume normalized to [0, 1] per channel and stored as 8-bit
 * ({@code byte[]}) or 16-bit unsigned ({@code short[]}) arrays, one per (time, channel), indexed
 * {@code x + X·(y + Y·z)}: the layout the GPU textures take.
 *
 * <p>A volume may be a downsampled copy of a larger original; {@link #sourceGeometry()} is then the
 * original grid, in which all coordinates are reported, and both grids span the same world box.
 */
public final class Volume {

  private final VolumeGeometry geometry;
  private final VolumeGeometry sourceGeometry;
  private final int channels;
  private final int frames;
  private final int bitDepth;
  private final Object[][] data;
  private final List<ChannelInfo> channelInfo;
  private final String note;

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
    this.channels = data[0].length;
    this.data = data;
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

  /** The 8-bit data of one channel at one time point (shared, not copied: do not modify). */
  public byte[] bytes(int t, int c) {
    if (bitDepth != 8) {
      throw new IllegalStateException("volume is " + bitDepth + "-bit");
    }
    return (byte[]) data[t][c];
  }

  /** The 16-bit data of one channel at one time point (shared, not copied: do not modify). */
  public short[] shorts(int t, int c) {
    if (bitDepth != 16) {
      throw new IllegalStateException("volume is " + bitDepth + "-bit");
    }
    return (short[]) data[t][c];
  }

  /** Stored value at a flat index, 0…{@link #maxRaw()}. */
  public int raw(int t, int c, int index) {
    return bitDepth == 8
        ? ((byte[]) data[t][c])[index] & 0xff
        : ((short[]) data[t][c])[index] & 0xffff;
  }

  /** Normalized value at a voxel of the stored grid. */
  public double value(int t, int c, int x, int y, int z) {
    return raw(t, c, x + sizeX() * (y + sizeY() * z)) / (double) maxRaw();
  }

  /**
   * Normalized value of each channel at the nearest stored voxel to a position in the original
   * grid, or null where the position is outside the volume.
   */
  public double[] valuesAtSource(int t, Vec3 sourceVoxel) {
    if (!sourceGeometry.containsVoxel(sourceVoxel)) {
      return null;
    }
    Vec3 v = sourceToStored(sourceVoxel);
    int x = clampRound(v.x(), sizeX());
    int y = clampRound(v.y(), sizeY());
    int z = clampRound(v.z(), sizeZ());
    double[] out = new double[channels];
    for (int c = 0; c < channels; c++) {
      out[c] = value(t, c, x, y, z);
    }
    return out;
  }

  private static int clampRound(double v, int n) {
    return (int) Math.max(0, Math.min(n - 1, Math.floor(v + 0.5)));
  }

  /** Maps a continuous coordinate of the original grid to the stored grid. */
  public Vec3 sourceToStored(Vec3 sourceVoxel) {
    return geometry.worldToVoxel(sourceGeometry.voxelToWorld(sourceVoxel));
  }

  /** Maps a continuous coordinate of the stored grid to the original grid. */
  public Vec3 storedToSource(Vec3 storedVoxel) {
    return sourceGeometry.worldToVoxel(geometry.voxelToWorld(storedVoxel));
  }
}
