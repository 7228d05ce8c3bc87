package org.leversc.fiji.volume.multires;

import java.io.IOException;
import java.util.List;

/**
 * A multichannel, multi-time-point image stored as resolution levels, finest (0) first, read a box
 * at a time: an OME-Zarr pyramid, a list of imglib2 images, an ImageJ virtual stack. Nothing here
 * holds the image in memory; {@link #read} may do I/O and is called from background threads, so
 * implementations are thread-safe.
 *
 * <p>Level L's voxel i (per axis) has its centre at level-0 voxel coordinate {@code (i + 0.5) · f −
 * 0.5} with {@code f = voxelSize(L)[axis] / voxelSize(0)[axis]}: a level spans the same box as
 * level 0 where level 0's size is a multiple of f.
 */
public interface MultiResolutionSource extends AutoCloseable {

  /**
   * What the source says about its image apart from its values; the same value on every call. The
   * getters below read it.
   */
  SourceMetadata sourceMetadata();

  /** A title for the window and {@code /info}. */
  default String title() {
    return sourceMetadata().title();
  }

  /** Number of resolution levels, ≥ 1. */
  default int levels() {
    return sourceMetadata().levels();
  }

  /** [X, Y, Z] of a level, each 1…65535. */
  default int[] dims(int level) {
    return sourceMetadata().dims(level);
  }

  /** Physical voxel size [sx, sy, sz] of a level (> 0); level 0's is {@code PixelPhysicalSize}. */
  default double[] voxelSize(int level) {
    return sourceMetadata().voxelSize(level);
  }

  /** Number of channels, ≥ 1. */
  default int channels() {
    return sourceMetadata().channels();
  }

  /** Number of time points, ≥ 1. */
  default int frames() {
    return sourceMetadata().frames();
  }

  /** What the source says about each channel, in channel order. */
  default List<SourceChannel> channelInfo() {
    return sourceMetadata().channelInfo();
  }

  /**
   * Whether every raw value is an integer (uint8, uint16, int16 data), so 16 bits hold it exactly.
   */
  default boolean integer() {
    return sourceMetadata().integer();
  }

  /**
   * Reads the raw values of a box of one level, channel and time point into {@code out}, x fastest,
   * then y, then z ({@code out[x + sx·(y + sy·z)]}, box-relative). The box lies inside the level.
   * Parts that the store does not hold (a missing chunk) read as the store's fill value.
   *
   * @throws IOException naming the chunk or file that could not be read or decoded
   */
  void read(int level, int time, int channel, int[] min, int[] size, float[] out)
      throws IOException;

  /**
   * Reads a box as {@link #read} does, into stored 16-bit values of integer data: {@code clamp(raw
   * − offset, 0, full)} (NaN as raw 0), which is how a channel stored exactly maps its raw values
   * ({@code offset} its min). Sources that hold integers (OME-Zarr arrays of 8- and 16-bit
   * integers) override it so that their values never pass through float; by default the box is read
   * as floats and converted, with the same result.
   *
   * @param out stored values, x fastest, as {@link #read} lays out its floats
   * @throws IOException as {@link #read}
   */
  default void readStored(
      int level, int time, int channel, int[] min, int[] size, long offset, int full, short[] out)
      throws IOException {
    float[] f = new float[out.length];
    read(level, time, channel, min, size, f);
    for (int i = 0; i < f.length; i++) {
      out[i] = (short) storedOf(Float.isNaN(f[i]) ? 0 : Math.round((double) f[i]), offset, full);
    }
  }

  /** {@code clamp(raw − offset, 0, full)}: the stored value of an integer raw one. */
  static int storedOf(long raw, long offset, int full) {
    return (int) Math.max(0, Math.min(full, raw - offset));
  }

  /** [X, Y, Z] of each level, finest first (SPEC §2a {@code ResolutionLevels}). */
  default List<int[]> resolutionLevels() {
    List<int[]> out = new java.util.ArrayList<>();
    for (int l = 0; l < levels(); l++) {
      out.add(dims(l).clone());
    }
    return out;
  }

  /**
   * The length unit of {@link #voxelSize} (SPEC §2 "Units"), in any common spelling; µm where the
   * source names none.
   */
  default String unit() {
    return sourceMetadata().unit();
  }

  /** Releases files, connections and threads. Does nothing by default. */
  @Override
  default void close() {}

  /**
   * Ends the open: called once the image is read and just before it is shown. Throws where what
   * reading it has cost refuses the whole image (an http store past its open's byte budget), though
   * each read that failed was tolerated (a box of the level-0 sample left out); otherwise the
   * open's bounds end here, and the reads of the image being viewed are bounded per read only. Does
   * nothing by default.
   *
   * @throws IOException saying which bound refuses it
   */
  default void finishOpen() throws IOException {}

  /**
   * Checks at open that a read of all of a level after {@link #finishOpen()} (the background fill
   * of a preview derived from it) fits the open's bound, which no longer counts it then: throws
   * where it does not (an http store whose byte budget has less left than the level's values take
   * uncompressed). Does nothing by default.
   *
   * @throws IOException naming the bound and the bytes the level takes
   */
  default void checkWholeLevelRead(int level) throws IOException {}
}
