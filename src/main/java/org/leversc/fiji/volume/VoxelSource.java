package org.leversc.fiji.volume;

/**
 * Image data as the loader reads it: planes of float values, one (time, channel, z) at a time.
 * Adapters exist for ImageJ, imglib2, raw bytes and the built-in sample.
 */
public interface VoxelSource {

  int sizeX();

  int sizeY();

  int sizeZ();

  int channels();

  int frames();

  /** Physical voxel size [sx, sy, sz], each > 0. */
  double[] voxelSize();

  /** Fills {@code dest} (length X·Y, index x + X·y) with plane z of channel c at time t. */
  void readPlane(int t, int c, int z, float[] dest);

  /**
   * The data range mapped linearly onto the texture range, or null to measure the channel's min and
   * max over all voxels and time points (SPEC §2: 8-bit data passes through as [0, 255]).
   */
  default double[] fixedRange(int c) {
    return null;
  }

  String channelName(int c);

  /**
   * The uint8 data of channel group {@code g} itself, laid out as {@link Volume} stores it
   * (channels {@code Volume.GROUP·g…} interleaved fastest, then {@code x + X·(y + Y·z)}), where the
   * source holds it in that form and hands it over: the loader then stores this array instead of a
   * copy, where no resampling is needed. Null (the default) where the source has no such array.
   */
  default byte[] adoptUint8Group(int t, int g) {
    return null;
  }

  /**
   * Plane z of channel c at time t as the uint8 values themselves (index x + X·y), where the source
   * holds them so (the loader then copies bytes instead of converting through floats, for channels
   * whose {@link #fixedRange} is [0, 255]). Null (the default) where it has no such plane. The
   * loader only reads the array.
   */
  default byte[] uint8Plane(int t, int c, int z) {
    return null;
  }

  /** The channel's colour (from a LUT), or null to use a default. */
  default double[] channelColor(int c) {
    return null;
  }

  /** The channel's display range in data units, or null for the whole range. */
  default double[] displayRange(int c) {
    return null;
  }
}
