package org.leversc.fiji.volume.multires;

import java.io.IOException;
import java.util.ArrayList;
import java.util.List;

/**
 * A multiresolution source held in float arrays, one per level, time point and channel, for the
 * tests of the out-of-core path. {@link #pyramid} builds the coarser levels from level 0 by the 2×
 * averaging of {@link DownsampledLevels}, so its levels equal that wrapper's.
 */
public final class InMemoryLevels implements MultiResolutionSource {

  private final SourceMetadata metadata;
  private final int[][] dims;
  private final int channels;
  private final float[][][] data; // [level][time·channels + channel], x fastest

  /**
   * @param dims [X, Y, Z] per level, finest first
   * @param voxelSizes voxel size per level
   * @param data per level, per {@code time·channels + channel}, the level's values x fastest
   * @param integer whether every value is an integer
   * @param info per channel metadata, or null for none
   * @throws IllegalArgumentException where the arrays disagree with the dims
   */
  public InMemoryLevels(
      String title,
      int[][] dims,
      double[][] voxelSizes,
      int channels,
      int frames,
      float[][][] data,
      boolean integer,
      List<SourceChannel> info) {
    if (dims.length < 1 || voxelSizes.length != dims.length || data.length != dims.length) {
      throw new IllegalArgumentException("dims, voxel sizes and data need one entry per level");
    }
    for (int l = 0; l < dims.length; l++) {
      long n = (long) dims[l][0] * dims[l][1] * dims[l][2];
      if (data[l].length != channels * frames) {
        throw new IllegalArgumentException("level " + l + " needs channels·frames arrays");
      }
      for (float[] a : data[l]) {
        if (a.length != n) {
          throw new IllegalArgumentException(
              "level " + l + ": an array of " + a.length + " for " + n + " voxels");
        }
      }
    }
    this.metadata = new SourceMetadata(title, dims, voxelSizes, channels, frames, info, integer);
    this.dims = metadata.dims();
    this.channels = channels;
    this.data = data;
  }

  /**
   * A pyramid of {@code levels} levels from level 0's arrays (per {@code time·channels + channel}),
   * each coarser level the {@link DownsampledLevels} average of the one above.
   */
  public static InMemoryLevels pyramid(
      String title,
      int[] dims,
      double[] voxelSize,
      int channels,
      int frames,
      float[][] level0,
      int levels,
      boolean integer,
      List<SourceChannel> info) {
    InMemoryLevels one =
        new InMemoryLevels(
            title,
            new int[][] {dims.clone()},
            new double[][] {voxelSize.clone()},
            channels,
            frames,
            new float[][][] {level0},
            integer,
            info);
    DownsampledLevels d = new DownsampledLevels(one, levels - 1);
    List<float[][]> all = new ArrayList<>();
    int[][] ds = new int[d.levels()][];
    double[][] ss = new double[d.levels()][];
    for (int l = 0; l < d.levels(); l++) {
      ds[l] = d.dims(l);
      ss[l] = d.voxelSize(l);
      float[][] arrays = new float[channels * frames][];
      for (int i = 0; i < arrays.length; i++) {
        arrays[i] = new float[ds[l][0] * ds[l][1] * ds[l][2]];
        try {
          d.read(l, i / channels, i % channels, new int[3], ds[l], arrays[i]);
        } catch (IOException e) {
          throw new IllegalStateException(e); // arrays in memory never fail
        }
      }
      all.add(arrays);
    }
    return new InMemoryLevels(
        title, ds, ss, channels, frames, all.toArray(new float[0][][]), integer, info);
  }

  /** The array of one level, time point and channel (shared: do not modify). */
  public float[] array(int level, int time, int channel) {
    return data[level][time * channels + channel];
  }

  @Override
  public SourceMetadata sourceMetadata() {
    return metadata;
  }

  @Override
  public void read(int level, int time, int channel, int[] min, int[] size, float[] out) {
    Boxes.check(this, level, time, channel, min, size, out);
    float[] a = array(level, time, channel);
    int[] d = dims[level];
    int i = 0;
    for (int z = 0; z < size[2]; z++) {
      for (int y = 0; y < size[1]; y++) {
        int from = min[0] + d[0] * (min[1] + y + d[1] * (min[2] + z));
        System.arraycopy(a, from, out, i, size[0]);
        i += size[0];
      }
    }
  }
}
