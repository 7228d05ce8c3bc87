package org.leversc.fiji.volume.multires;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import net.imglib2.RandomAccess;
import net.imglib2.RandomAccessibleInterval;
import net.imglib2.type.numeric.IntegerType;
import net.imglib2.type.numeric.RealType;
import org.leversc.fiji.volume.ImgLib2Source;

/**
 * imglib2 images as resolution levels, finest first: what Fiji's N5 and OME-Zarr readers return
 * (lazily loaded cell images), read a box at a time through one {@link RandomAccess} per read, so
 * reads from several threads are safe wherever the images' own random accesses are (cell images'
 * are). Plain imglib2 carries no axis metadata: the caller names the axes in dimension order with
 * the letters X, Y, Z, C and T (any case; X and Y required, the others size 1 where absent), the
 * same for every level. Level L's voxel size, unless given, is level 0's times the ratio of the
 * sides: the integer k with {@code N_L = floor(N_0 / k)} or {@code ceil(N_0 / k)} where one exists
 * (so 1001 → 501 is a factor of 2), else {@code N_0 / N_L} itself.
 */
public final class ImgLib2Levels implements MultiResolutionSource {

  private final List<RandomAccessibleInterval<? extends RealType<?>>> levels;
  private final int[] axisDim; // X, Y, Z, C, T → image dimension
  private final SourceMetadata metadata;

  /** Levels with voxel sizes from the ratio of their sides and no channel metadata. */
  public ImgLib2Levels(
      String title,
      List<? extends RandomAccessibleInterval<? extends RealType<?>>> levels,
      String axes,
      double[] voxelSize) {
    this(title, levels, axes, voxelSize, null, null);
  }

  /**
   * @param levels the images, finest first, each with the dimensions {@code axes} names
   * @param axes one letter per dimension, from X, Y, Z, C, T, each at most once
   * @param voxelSize level 0's [sx, sy, sz]
   * @param levelVoxelSizes each level's voxel size, or null to derive them from the sides
   * @param channelInfo per channel metadata, or null for none
   * @throws IllegalArgumentException naming what does not fit
   */
  public ImgLib2Levels(
      String title,
      List<? extends RandomAccessibleInterval<? extends RealType<?>>> levels,
      String axes,
      double[] voxelSize,
      double[][] levelVoxelSizes,
      List<SourceChannel> channelInfo) {
    if (levels.isEmpty()) {
      throw new IllegalArgumentException("no resolution levels");
    }
    this.levels = new ArrayList<>(levels);
    String a = axes.toUpperCase(Locale.ROOT);
    this.axisDim = ImgLib2Source.axisDimensions(axes);
    if (voxelSize == null || voxelSize.length != 3) {
      throw new IllegalArgumentException("voxelSize needs 3 entries");
    }
    if (levelVoxelSizes != null && levelVoxelSizes.length != levels.size()) {
      throw new IllegalArgumentException(
          levelVoxelSizes.length + " voxel sizes for " + levels.size() + " levels");
    }
    int[][] dims = new int[levels.size()][];
    double[][] sizes = new double[levels.size()][];
    int c = -1;
    int t = -1;
    boolean ints = true;
    for (int l = 0; l < levels.size(); l++) {
      RandomAccessibleInterval<? extends RealType<?>> img = levels.get(l);
      if (img.numDimensions() != a.length()) {
        throw new IllegalArgumentException(
            "axes \""
                + axes
                + "\" name "
                + a.length()
                + " dimensions, level "
                + l
                + " has "
                + img.numDimensions());
      }
      int[] d = new int[5];
      for (int r = 0; r < 5; r++) {
        long n = axisDim[r] < 0 ? 1 : img.dimension(axisDim[r]);
        if (n < 1 || (r < 3 && n > 65535) || n > Integer.MAX_VALUE) {
          throw new IllegalArgumentException(
              "level " + l + " has " + n + " along " + "XYZCT".charAt(r));
        }
        d[r] = (int) n;
      }
      if (l == 0) {
        c = d[3];
        t = d[4];
      } else if (d[3] != c || d[4] != t) {
        throw new IllegalArgumentException(
            "level "
                + l
                + " has "
                + d[3]
                + " channels and "
                + d[4]
                + " time points, level 0 "
                + c
                + " and "
                + t);
      }
      dims[l] = new int[] {d[0], d[1], d[2]};
      ints &= img.getType() instanceof IntegerType<?>;
    }
    for (int l = 0; l < levels.size(); l++) {
      if (levelVoxelSizes != null) {
        if (levelVoxelSizes[l] == null || levelVoxelSizes[l].length != 3) {
          throw new IllegalArgumentException("level " + l + "'s voxel size needs 3 entries");
        }
        sizes[l] = levelVoxelSizes[l].clone();
      } else {
        sizes[l] = new double[3];
        for (int ax = 0; ax < 3; ax++) {
          sizes[l][ax] = voxelSize[ax] * factor(dims[0][ax], dims[l][ax]);
        }
      }
    }
    this.metadata = new SourceMetadata(title, dims, sizes, c, t, channelInfo, ints);
  }

  /** Level L's voxel size over level 0's along an axis of sides n0 and n. */
  static double factor(int n0, int n) {
    long k = Math.round((double) n0 / n);
    if (k >= 1 && (n0 / k == n || (n0 + k - 1) / k == n)) {
      return k;
    }
    return (double) n0 / n;
  }

  @Override
  public SourceMetadata sourceMetadata() {
    return metadata;
  }

  @Override
  public void read(int level, int time, int channel, int[] min, int[] size, float[] out) {
    Boxes.check(this, level, time, channel, min, size, out);
    RandomAccessibleInterval<? extends RealType<?>> img = levels.get(level);
    RandomAccess<? extends RealType<?>> ra = img.randomAccess();
    long[] origin = img.minAsLongArray();
    long[] pos = origin.clone();
    set(pos, origin, 3, channel);
    set(pos, origin, 4, time);
    int dx = axisDim[0];
    int dy = axisDim[1];
    int i = 0;
    for (int z = 0; z < size[2]; z++) {
      set(pos, origin, 2, min[2] + z);
      for (int y = 0; y < size[1]; y++) {
        pos[dy] = origin[dy] + min[1] + y;
        pos[dx] = origin[dx] + min[0];
        ra.setPosition(pos);
        for (int x = 0; x < size[0]; x++) {
          out[i++] = ra.get().getRealFloat();
          ra.fwd(dx);
        }
      }
    }
  }

  private void set(long[] pos, long[] origin, int role, int value) {
    if (axisDim[role] >= 0) {
      pos[axisDim[role]] = origin[axisDim[role]] + value;
    }
  }
}
