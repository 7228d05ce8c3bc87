package org.leversc.fiji.volume.multires;

import java.util.List;

/**
 * A small in-memory multiresolution source for API tests: {@code levels} levels, each half the
 * previous along every axis (at least 1), one channel, one time point, value x + y + z of level 0's
 * voxel nearest the level's voxel centre.
 */
public final class FakePyramid implements MultiResolutionSource {

  private final SourceMetadata metadata;
  private volatile boolean closed;

  public FakePyramid(String title, int x, int y, int z, int levels) {
    int[][] dims = new int[levels][];
    double[][] sizes = new double[levels][];
    double[] voxelSize = {0.5, 0.5, 2};
    for (int l = 0; l < levels; l++) {
      dims[l] = new int[] {Math.max(1, x >> l), Math.max(1, y >> l), Math.max(1, z >> l)};
      sizes[l] = voxelSize.clone();
      for (int a = 0; a < 3; a++) {
        sizes[l][a] *= dims[0][a] / (double) dims[l][a];
      }
    }
    this.metadata =
        new SourceMetadata(
            title,
            dims,
            sizes,
            1,
            1,
            List.of(new SourceChannel("fake", null, 0, 255, 0, 255)),
            true);
  }

  @Override
  public SourceMetadata sourceMetadata() {
    return metadata;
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
