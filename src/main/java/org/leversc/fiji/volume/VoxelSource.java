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

  /**
   * The length unit of {@link #voxelSize} (SPEC §2 "Units"), in any common spelling ("um",
   * "micron", ImageJ's uncalibrated "pixel" for voxels); µm by default.
   */
  default String unit() {
    return org.leversc.fiji.math.LengthUnit.MICROMETRE;
  }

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
   * The channel's min and max over all time points where the source already knows them (an upload
   * measured them as it arrived), or null (the default) to have the loader measure them. Unlike
   * {@link #fixedRange}, a known range is the data's own and widens when a time point is replaced.
   */
  default double[] knownRange(int c) {
    return null;
  }

  /**
   * Bits of the source's own values: 8 for uint8 data (stored at 8 bits), more for anything wider
   * (stored at 16 bits by default, SPEC §2). The default, 32, suits float planes.
   */
  default int bitsPerValue() {
    return 32;
  }

  /**
   * Whether every value is an integer (uint8/16, int16/32), so that 16-bit storage of a range of at
   * most 65535 is exact. False (the default) makes the loader check the values as it measures them.
   */
  default boolean integerValues() {
    return false;
  }

  /**
   * The uint16 data of channel group {@code g} at time t, laid out as {@link Volume} stores it,
   * where the source holds it so and hands it over: the loader then turns it into stored values in
   * place (subtracting each channel's min, clamping to {@link #fixedRange}) instead of copying it.
   * Null (the default) where the source has no such array.
   */
  default short[] adoptUint16Group(int t, int g) {
    return null;
  }

  /**
   * How the values of the arrays this source hands over ({@link #adoptUint16Group}) map to its own
   * values: [offset, step], a stored value q meaning {@code offset + step·q} (the lbin header's
   * {@code RawScale}, SPEC §6), or null (the default) for q itself. {@link #readPlane}, {@link
   * #knownRange} and {@link #fixedRange} are in the source's own values already.
   */
  default double[] rawScale(int c) {
    return null;
  }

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

  /**
   * The channel's colour map where the source has one that is not a single colour's ramp (an ImageJ
   * LUT such as Fire), or null (the default) for its solid colour.
   */
  default org.leversc.fiji.math.ColorMap channelMap(int c) {
    return null;
  }

  /** Whether the channel's values are label ids (SPEC §4 "Label channels"); false by default. */
  default boolean labelChannel(int c) {
    return false;
  }

  /** The channel's display range in data units, or null for the whole range. */
  default double[] displayRange(int c) {
    return null;
  }
}
