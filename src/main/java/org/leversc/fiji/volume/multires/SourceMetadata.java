package org.leversc.fiji.volume.multires;

import java.util.Arrays;
import java.util.Collections;
import java.util.List;
import java.util.Objects;
import org.leversc.fiji.math.LengthUnit;

/**
 * What a {@link MultiResolutionSource} says about its image apart from its values: one immutable
 * value that every source builds once, so that the interface's getters ({@link
 * MultiResolutionSource#title()}, {@link MultiResolutionSource#dims(int)}, …) are written once,
 * over it. Arrays are copied in and out.
 *
 * @param title a title for the window and {@code /info}
 * @param dims [X, Y, Z] per level, finest first, each 1…65535
 * @param voxelSizes physical voxel size [sx, sy, sz] per level (> 0)
 * @param channels number of channels, ≥ 1
 * @param frames number of time points, ≥ 1
 * @param channelInfo what the source says about each channel, in channel order; null for nothing
 *     (every channel {@link SourceChannel#unknown()})
 * @param integer whether every raw value is an integer, so 16 bits hold it exactly
 * @param unit the length unit of the voxel sizes, in any common spelling; null for µm
 */
public record SourceMetadata(
    String title,
    int[][] dims,
    double[][] voxelSizes,
    int channels,
    int frames,
    List<SourceChannel> channelInfo,
    boolean integer,
    String unit) {

  /**
   * @throws IllegalArgumentException where there is no level, the voxel sizes do not match the
   *     levels or the channel descriptions do not match the channels
   */
  public SourceMetadata {
    if (dims.length < 1 || voxelSizes.length != dims.length) {
      throw new IllegalArgumentException("dims and voxel sizes need one entry per level");
    }
    dims = deepCopy(dims);
    voxelSizes = deepCopy(voxelSizes);
    channelInfo =
        channelInfo == null
            ? Collections.nCopies(Math.max(0, channels), SourceChannel.unknown())
            : List.copyOf(channelInfo);
    if (channelInfo.size() != channels) {
      throw new IllegalArgumentException(
          channelInfo.size() + " channel descriptions for " + channels);
    }
    unit = unit == null ? LengthUnit.MICROMETRE : unit;
  }

  /** Metadata in µm. */
  public SourceMetadata(
      String title,
      int[][] dims,
      double[][] voxelSizes,
      int channels,
      int frames,
      List<SourceChannel> channelInfo,
      boolean integer) {
    this(title, dims, voxelSizes, channels, frames, channelInfo, integer, null);
  }

  /** Number of resolution levels, ≥ 1. */
  public int levels() {
    return dims.length;
  }

  /**
   * [X, Y, Z] of a level.
   *
   * @throws IllegalArgumentException where the source has no such level
   */
  public int[] dims(int level) {
    return dims[check(level)].clone();
  }

  /**
   * The voxel size of a level.
   *
   * @throws IllegalArgumentException where the source has no such level
   */
  public double[] voxelSize(int level) {
    return voxelSizes[check(level)].clone();
  }

  @Override
  public int[][] dims() {
    return deepCopy(dims);
  }

  @Override
  public double[][] voxelSizes() {
    return deepCopy(voxelSizes);
  }

  /** The same image with other levels (a source that derives coarser ones). */
  public SourceMetadata withLevels(int[][] levelDims, double[][] levelVoxelSizes) {
    return new SourceMetadata(
        title, levelDims, levelVoxelSizes, channels, frames, channelInfo, integer, unit);
  }

  /** The same image with other channels (a source that adds some). */
  public SourceMetadata withChannels(List<SourceChannel> info, boolean integerValues) {
    return new SourceMetadata(
        title, dims, voxelSizes, info.size(), frames, info, integerValues, unit);
  }

  private int check(int level) {
    if (level < 0 || level >= dims.length) {
      throw new IllegalArgumentException("level " + level + " of " + dims.length);
    }
    return level;
  }

  private static int[][] deepCopy(int[][] a) {
    int[][] out = new int[a.length][];
    for (int i = 0; i < a.length; i++) {
      out[i] = a[i].clone();
    }
    return out;
  }

  private static double[][] deepCopy(double[][] a) {
    double[][] out = new double[a.length][];
    for (int i = 0; i < a.length; i++) {
      out[i] = a[i].clone();
    }
    return out;
  }

  @Override
  public boolean equals(Object o) {
    return o instanceof SourceMetadata m
        && Objects.equals(title, m.title)
        && Arrays.deepEquals(dims, m.dims)
        && Arrays.deepEquals(voxelSizes, m.voxelSizes)
        && channels == m.channels
        && frames == m.frames
        && channelInfo.equals(m.channelInfo)
        && integer == m.integer
        && unit.equals(m.unit);
  }

  @Override
  public int hashCode() {
    return Objects.hash(
        title,
        Arrays.deepHashCode(dims),
        Arrays.deepHashCode(voxelSizes),
        channels,
        frames,
        channelInfo,
        integer,
        unit);
  }

  @Override
  public String toString() {
    return "SourceMetadata["
        + title
        + ", "
        + Arrays.deepToString(dims)
        + ", "
        + channels
        + " channels, "
        + frames
        + " time points]";
  }
}
