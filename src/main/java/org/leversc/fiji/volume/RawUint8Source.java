package org.leversc.fiji.volume;

import java.util.List;

/**
 * Channels already scaled to uint8, one {@code byte[]} per channel indexed {@code x + X·(y + Y·z)}:
 * what {@code /loadfig} delivers. They pass through unchanged.
 */
public final class RawUint8Source implements VoxelSource {

  private final int[] dims;
  private final double[] voxelSize;
  private final List<String> names;
  private final List<byte[]> data;

  /**
   * @throws IllegalArgumentException naming what disagrees, where the arrays, names or sizes do not
   *     match the dimensions
   */
  public RawUint8Source(int[] dims, double[] voxelSize, List<String> names, List<byte[]> data) {
    if (dims.length != 3) {
      throw new IllegalArgumentException("Dimensions needs 3 entries, got " + dims.length);
    }
    if (voxelSize.length != 3) {
      throw new IllegalArgumentException(
          "PixelPhysicalSize needs 3 entries, got " + voxelSize.length);
    }
    if (data.isEmpty()) {
      throw new IllegalArgumentException("no channel data");
    }
    if (names.size() != data.size()) {
      throw new IllegalArgumentException(
          "ChannelNames has " + names.size() + " entries for " + data.size() + " channels");
    }
    long voxels = (long) dims[0] * dims[1] * dims[2];
    for (int c = 0; c < data.size(); c++) {
      if (data.get(c).length != voxels) {
        throw new IllegalArgumentException(
            "channel "
                + (c + 1)
                + " has "
                + data.get(c).length
                + " bytes, Dimensions need "
                + voxels);
      }
    }
    this.dims = dims.clone();
    this.voxelSize = voxelSize.clone();
    this.names = List.copyOf(names);
    this.data = List.copyOf(data);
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
    return data.size();
  }

  @Override
  public int frames() {
    return 1;
  }

  @Override
  public double[] voxelSize() {
    return voxelSize.clone();
  }

  @Override
  public void readPlane(int t, int c, int z, float[] dest) {
    byte[] d = data.get(c);
    int plane = dims[0] * dims[1];
    int base = plane * z;
    for (int i = 0; i < plane; i++) {
      dest[i] = d[base + i] & 0xff;
    }
  }

  /** Hands the channel array to the loader, which keeps it: the caller must not change it. */
  @Override
  public byte[] adoptUint8(int t, int c) {
    return data.get(c);
  }

  @Override
  public double[] fixedRange(int c) {
    return new double[] {0, 255};
  }

  @Override
  public String channelName(int c) {
    return names.get(c);
  }
}
