package org.leversc.fiji.volume;

import java.util.ArrayList;
import java.util.List;
import java.util.Random;

/**
 * A generated nuclei stack beside its segmentation, for demonstrations: channel 0 bright, slightly
 * textured ellipsoidal nuclei packed so that many touch, channel 1 their label ids (each voxel of a
 * nucleus the id of the nearest centre, 0 elsewhere), as a segmentation tool writes them. Channel 1
 * is a {@link #labelChannel label channel}.
 */
public final class SampleNuclei implements VoxelSource {

  private final int nx;
  private final int ny;
  private final int nz;
  private final List<double[]> centres = new ArrayList<>(); // x, y, z, radius
  private final int[] ids;

  /** 160 × 128 × 48 voxels, about a hundred and sixty nuclei. */
  public SampleNuclei() {
    this(160, 128, 48);
  }

  public SampleNuclei(int nx, int ny, int nz) {
    this.nx = nx;
    this.ny = ny;
    this.nz = nz;
    Random rnd = new Random(11);
    double spacing = 15;
    for (double z = 8; z < nz - 6; z += 12) {
      for (double y = 9; y < ny - 6; y += spacing) {
        for (double x = 9; x < nx - 6; x += spacing) {
          if (rnd.nextDouble() < 0.85) {
            centres.add(
                new double[] {
                  x + rnd.nextGaussian() * 2.5,
                  y + rnd.nextGaussian() * 2.5,
                  z + rnd.nextGaussian() * 1.5,
                  6.5 + rnd.nextDouble() * 2.5
                });
          }
        }
      }
    }
    ids = new int[centres.size()];
    for (int k = 0; k < ids.length; k++) {
      ids[k] = k + 1;
    }
  }

  /** The nuclei as {x, y, z, radius} in voxels, nucleus k having id k + 1 (tests). */
  List<double[]> centres() {
    return java.util.Collections.unmodifiableList(centres);
  }

  /** The number of nuclei (ids 1…n). */
  public int nuclei() {
    return ids.length;
  }

  @Override
  public int sizeX() {
    return nx;
  }

  @Override
  public int sizeY() {
    return ny;
  }

  @Override
  public int sizeZ() {
    return nz;
  }

  @Override
  public int channels() {
    return 2;
  }

  @Override
  public int frames() {
    return 1;
  }

  @Override
  public double[] voxelSize() {
    return new double[] {0.5, 0.5, 1.0};
  }

  /**
   * How far, in radii, a nucleus is looked for around a voxel. Beyond it (a normalized squared
   * distance d over 4) the interior's 200·exp(−1.5·d²) is below 1e-8, so a voxel there is the
   * background's 10 to float precision and outside every label: only the nuclei whose box of this
   * reach holds a voxel can decide its value.
   */
  private static final double REACH = 2;

  @Override
  public void readPlane(int t, int c, int z, float[] dest) {
    // Per voxel of the plane the nucleus of least normalized distance (the first on ties), among
    // those that reach it.
    double[] bestD = new double[nx * ny];
    int[] best = new int[nx * ny];
    java.util.Arrays.fill(bestD, Double.POSITIVE_INFINITY);
    java.util.Arrays.fill(best, -1);
    for (int k = 0; k < ids.length; k++) {
      double[] p = centres.get(k);
      if (!BlobSpan.of(p[2], REACH * p[3] / 2, 1, nz).contains(z)) {
        continue;
      }
      BlobSpan xs = BlobSpan.of(p[0], REACH * p[3], 1, nx);
      BlobSpan ys = BlobSpan.of(p[1], REACH * p[3], 1, ny);
      for (int y = ys.first(); y <= ys.last(); y++) {
        for (int x = xs.first(); x <= xs.last(); x++) {
          double dx = (x - p[0]) / p[3];
          double dy = (y - p[1]) / p[3];
          double dz = (z - p[2]) * 2 / p[3];
          double d = dx * dx + dy * dy + dz * dz;
          int i = x + nx * y;
          if (d < bestD[i]) {
            bestD[i] = d;
            best[i] = k;
          }
        }
      }
    }
    for (int y = 0; y < ny; y++) {
      for (int x = 0; x < nx; x++) {
        int i = x + nx * y;
        float v;
        if (c == 1) {
          v = bestD[i] < 1 ? ids[best[i]] : 0;
        } else if (best[i] < 0) {
          v = 10; // beyond every nucleus's reach
        } else {
          double texture = 0.8 + 0.2 * Math.sin(0.9 * x + 0.5 * y + 1.3 * z + best[i]);
          v = (float) (10 + 200 * Math.exp(-bestD[i] * bestD[i] * 1.5) * texture);
        }
        dest[i] = v;
      }
    }
  }

  @Override
  public String channelName(int c) {
    return c == 0 ? "nuclei" : "labels";
  }

  @Override
  public double[] channelColor(int c) {
    return c == 0 ? new double[] {0.2, 0.6, 1.0} : null;
  }

  @Override
  public boolean labelChannel(int c) {
    return c == 1;
  }
}
