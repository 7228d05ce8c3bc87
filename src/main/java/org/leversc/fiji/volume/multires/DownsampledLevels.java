package org.leversc.fiji.volume.multires;

import java.io.IOException;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

/**
 * A source with coarser levels added below another's coarsest: level L + 1 is level L averaged 2×
 * along each halved axis, voxel (i, j, k) the mean of level L's voxels [2i, 2i + 2) × … clipped at
 * the border (a last odd voxel averages alone), so a level's voxel size along a halved axis is
 * exactly twice its parent's and its side {@code ceil(N / 2)}. Integer data is rounded to the
 * nearest integer at every level (halves up), so the levels stay integer; NaN counts as 0, as the
 * in-core loader averages. An axis is halved where it has more than one voxel and its voxel is less
 * than twice the smallest such voxel, so anisotropic data becomes isotropic first (a thick z stays
 * until x and y catch up). Derived levels are computed on every read, from the parent's box, a slab
 * at a time, so reading a whole derived level never holds its parent in memory.
 */
public final class DownsampledLevels implements MultiResolutionSource {

  /** Parent values one slab of a derived read may hold at once (floats). */
  static final int SLAB_VALUES = 1 << 20;

  private final MultiResolutionSource base;
  private final int baseLevels;
  private final SourceMetadata metadata;
  private final List<boolean[]> halved = new ArrayList<>(); // per derived level

  /**
   * Adds {@code extra} derived levels below {@code base}'s coarsest (fewer where every side reaches
   * 1 first).
   */
  public DownsampledLevels(MultiResolutionSource base, int extra) {
    this.base = base;
    this.baseLevels = base.levels();
    List<int[]> dims = new ArrayList<>();
    List<double[]> sizes = new ArrayList<>();
    for (int l = 0; l < baseLevels; l++) {
      dims.add(base.dims(l).clone());
      sizes.add(base.voxelSize(l).clone());
    }
    for (int i = 0; i < extra; i++) {
      boolean[] h = halving(dims.get(dims.size() - 1), sizes.get(sizes.size() - 1));
      if (h == null) {
        break;
      }
      int[] d = dims.get(dims.size() - 1).clone();
      double[] s = sizes.get(sizes.size() - 1).clone();
      for (int a = 0; a < 3; a++) {
        if (h[a]) {
          d[a] = (d[a] + 1) / 2;
          s[a] *= 2;
        }
      }
      dims.add(d);
      sizes.add(s);
      halved.add(h);
    }
    this.metadata =
        base.sourceMetadata()
            .withLevels(dims.toArray(new int[0][]), sizes.toArray(new double[0][]));
  }

  /**
   * {@code source} itself where its coarsest level has no side over {@code maxSide} and its stored
   * 16-bit volume (all channels and time points) takes at most {@code maxBytes}; else the source
   * with as many derived levels as it takes (none past every side 1). Nothing is read.
   */
  public static MultiResolutionSource toFit(
      MultiResolutionSource source, int maxSide, long maxBytes) {
    int n = 0;
    int[] d = source.dims(source.levels() - 1).clone();
    double[] s = source.voxelSize(source.levels() - 1).clone();
    while (!fits(d, source.channels(), source.frames(), maxSide, maxBytes)) {
      boolean[] h = halving(d, s);
      if (h == null) {
        break;
      }
      for (int a = 0; a < 3; a++) {
        if (h[a]) {
          d[a] = (d[a] + 1) / 2;
          s[a] *= 2;
        }
      }
      n++;
    }
    return n == 0 ? source : new DownsampledLevels(source, n);
  }

  /**
   * Refuses a source of more time points than a multiresolution image may have (its in-core preview
   * keeps each).
   *
   * @throws IllegalArgumentException saying how many it has and may have
   */
  static void checkFrames(MultiResolutionSource source, int maxFrames) {
    if (source.frames() > maxFrames) {
      throw new IllegalArgumentException(
          "the image has "
              + source.frames()
              + " time points; a multiresolution image may have at most "
              + maxFrames);
    }
  }

  /**
   * Refuses a source whose preview, derived from its coarsest level in the background, would read
   * more than {@code maxVoxels} voxels (all channels and time points): that could not finish in a
   * bounded time (a single 65535³ level would take weeks).
   *
   * @throws IllegalArgumentException naming the sizes, and what would make it open
   */
  static void checkFill(MultiResolutionSource source, long maxVoxels) {
    int coarsest = source.levels() - 1;
    int[] d = source.dims(coarsest);
    double voxels = (double) d[0] * d[1] * d[2] * source.channels() * source.frames();
    if (voxels > maxVoxels) {
      throw new IllegalArgumentException(
          String.format(
              java.util.Locale.ROOT,
              "the coarsest level the image has (level %d, %d×%d×%d, %d channels, %d time points)"
                  + " holds %.3g voxels; its preview is derived from all of them, at most %d:"
                  + " give the image coarser levels (a pyramid) to open it",
              coarsest,
              d[0],
              d[1],
              d[2],
              source.channels(),
              source.frames(),
              voxels,
              maxVoxels));
    }
  }

  static boolean fits(int[] d, int channels, int frames, int maxSide, long maxBytes) {
    long bytes = 2L * d[0] * d[1] * d[2] * channels * frames;
    return d[0] <= maxSide && d[1] <= maxSide && d[2] <= maxSide && bytes <= maxBytes;
  }

  /** Which axes the next level halves, or null where none can be. */
  static boolean[] halving(int[] d, double[] s) {
    double smallest = Double.POSITIVE_INFINITY;
    for (int a = 0; a < 3; a++) {
      if (d[a] > 1) {
        smallest = Math.min(smallest, s[a]);
      }
    }
    if (smallest == Double.POSITIVE_INFINITY) {
      return null;
    }
    boolean[] h = new boolean[3];
    for (int a = 0; a < 3; a++) {
      h[a] = d[a] > 1 && s[a] < 2 * smallest;
    }
    return h;
  }

  @Override
  public SourceMetadata sourceMetadata() {
    return metadata;
  }

  @Override
  public void readStored(
      int level, int time, int channel, int[] min, int[] size, long offset, int full, short[] out)
      throws IOException {
    if (level < baseLevels) { // the source's own levels: as the source reads them
      base.readStored(level, time, channel, min, size, offset, full, out);
    } else {
      MultiResolutionSource.super.readStored(level, time, channel, min, size, offset, full, out);
    }
  }

  @Override
  public void read(int level, int time, int channel, int[] min, int[] size, float[] out)
      throws IOException {
    if (level < baseLevels) {
      base.read(level, time, channel, min, size, out);
      return;
    }
    Boxes.check(this, level, time, channel, min, size, out);
    boolean[] h = halved.get(level - baseLevels);
    int[] pd = metadata.dims(level - 1);
    int[] f = new int[3];
    for (int a = 0; a < 3; a++) {
      f[a] = h[a] ? 2 : 1;
    }
    // Parent box of the whole request along x; slabs of output planes (and rows) bound memory.
    int px0 = min[0] * f[0];
    int px1 = Math.min(pd[0], (min[0] + size[0]) * f[0]);
    int pxn = px1 - px0;
    long rowCost = (long) pxn * f[1] * f[2];
    int rows = (int) Math.max(1, Math.min(size[1], SLAB_VALUES / rowCost));
    int planes =
        rows < size[1]
            ? 1
            : (int) Math.max(1, Math.min(size[2], SLAB_VALUES / (rowCost * size[1])));
    float[] buf = null;
    for (int z0 = 0; z0 < size[2]; z0 += planes) {
      int zn = Math.min(planes, size[2] - z0);
      int pz0 = (min[2] + z0) * f[2];
      int pz1 = Math.min(pd[2], (min[2] + z0 + zn) * f[2]);
      for (int y0 = 0; y0 < size[1]; y0 += rows) {
        int yn = Math.min(rows, size[1] - y0);
        int py0 = (min[1] + y0) * f[1];
        int py1 = Math.min(pd[1], (min[1] + y0 + yn) * f[1]);
        int[] pmin = {px0, py0, pz0};
        int[] psize = {pxn, py1 - py0, pz1 - pz0};
        int need = psize[0] * psize[1] * psize[2];
        if (buf == null || buf.length < need) {
          buf = new float[need];
        }
        read(level - 1, time, channel, pmin, psize, buf);
        average(
            buf,
            pmin,
            psize,
            f,
            integer(),
            out,
            min,
            size,
            new int[] {0, y0, z0},
            new int[] {size[0], yn, zn});
      }
    }
  }

  /**
   * Averages a parent box {@code in} (at {@code pmin}, {@code psize}) into the output voxels {@code
   * [from, from + count)} of a box {@code out} (at {@code min}, {@code size}), factors {@code f}
   * per axis.
   */
  static void average(
      float[] in,
      int[] pmin,
      int[] psize,
      int[] f,
      boolean integer,
      float[] out,
      int[] min,
      int[] size,
      int[] from,
      int[] count) {
    for (int z = from[2]; z < from[2] + count[2]; z++) {
      int qz0 = (min[2] + z) * f[2] - pmin[2];
      int qz1 = Math.min(psize[2], qz0 + f[2]);
      for (int y = from[1]; y < from[1] + count[1]; y++) {
        int qy0 = (min[1] + y) * f[1] - pmin[1];
        int qy1 = Math.min(psize[1], qy0 + f[1]);
        for (int x = from[0]; x < from[0] + count[0]; x++) {
          int qx0 = (min[0] + x) * f[0] - pmin[0];
          int qx1 = Math.min(psize[0], qx0 + f[0]);
          double sum = 0;
          int n = 0;
          for (int qz = qz0; qz < qz1; qz++) {
            for (int qy = qy0; qy < qy1; qy++) {
              int row = psize[0] * (qy + psize[1] * qz);
              for (int qx = qx0; qx < qx1; qx++) {
                float v = in[row + qx];
                sum += Float.isNaN(v) ? 0 : v;
                n++;
              }
            }
          }
          double mean = sum / n;
          out[x + size[0] * (y + size[1] * z)] =
              integer ? (float) Math.floor(mean + 0.5) : (float) mean;
        }
      }
    }
  }

  @Override
  public void close() {
    base.close();
  }

  @Override
  public String toString() {
    return "DownsampledLevels" + Arrays.toString(new int[] {baseLevels, levels()});
  }
}
