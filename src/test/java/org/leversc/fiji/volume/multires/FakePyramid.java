package org.leversc.fiji.volume.multires;

import java.util.ArrayList;
import java.util.List;

/**
 * A small in-memory multiresolution source for API tests: {@code levels} levels, each half the
 * previous along every axis (at least 1), one channel, one time point, value x + y + z of level 0's
 * voxel nearest the level's voxel centre.
 */
public final class FakePyramid implements MultiResolutionSource {

  private final String title;
  private final int[][] dims;
  private final double[] voxelSize;
  private volatile boolean closed;

  public FakePyramid(String title, int x, int y, int z, int levels) {
    this.title = title;
    this.dims = new int[levels][];
    for (int l = 0; l < levels; l++) {
      dims[l] = new int[] {Math.max(1, x >> l), Math.max(1, y >> l), Math.max(1, z >> l)};
    }
    this.voxelSize = new double[] {0.5, 0.5, 2};
  }

  @Override
  public String title() {
    return title;
  }

  @Override
  public int levels() {
    return dims.length;
  }

  @Override
  public int[] dims(int level) {
    return dims[level].clone();
  }

  @Override
  public double[] voxelSize(int level) {
    double[] s = voxelSize.clone();
    for (int a = 0; a < 3; a++) {
      s[a] *= dims[0][a] / (double) dims[level][a];
    }
    return s;
  }

  @Override
  public int channels() {
    return 1;
  }

  @Override
  public int frames() {
    return 1;
  }

  @Override
  public List<SourceChannel> channelInfo() {
    List<SourceChannel> out = new ArrayList<>();
    out.add(new SourceChannel("fake", null, 0, 255, 0, 255));
    return out;
  }

  @Override
  public boolean integer() {
    return true;
  }

  @Override
  public void read(int level, int time, int channel, int[] min, int[] size, float[] out) {
    int f = 1 << level;
    for (int z = 0; z < size[2]; z++) {
      for (int y = 0; y < size[1]; y++) {
        for (int x = 0; x < size[0]; x++) {
          out[x + size[0] * (y + size[1] * z)] = ((min[0] + x) + (min[1] + y) + (min[2] + z)) * f;
        }
      }
    }
  }

  /** Whether {@link #close()} was called. */
  public boolean closed() {
    return closed;
  }

  @Override
  public void close() {
    closed = true;
  }
}
