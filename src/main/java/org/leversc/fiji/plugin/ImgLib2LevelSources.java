package org.leversc.fiji.plugin;

import java.util.List;
import net.imglib2.RandomAccessibleInterval;
import net.imglib2.type.numeric.RealType;
import org.leversc.fiji.volume.multires.MultiResolutionSource;

/**
 * How a script's list of imglib2 images becomes one multiresolution source ({@code lsc.show(levels,
 * axes, voxelSize, title)}, SPEC §2a, §7). The arguments are checked here, so a script learns what
 * is wrong with them before anything is read.
 */
final class ImgLib2LevelSources {

  private ImgLib2LevelSources() {}

  /**
   * @throws IllegalArgumentException naming what is wrong with the arguments
   * @throws UnsupportedOperationException where this build has no imglib2 multiresolution source
   */
  static MultiResolutionSource of(
      List<? extends RandomAccessibleInterval<? extends RealType<?>>> levels,
      String axes,
      double[] voxelSize,
      String title) {
    if (levels == null || levels.isEmpty()) {
      throw new IllegalArgumentException("levels: give at least one image (finest first)");
    }
    if (axes == null || !axes.toUpperCase(java.util.Locale.ROOT).matches("[XYZCT]+")) {
      throw new IllegalArgumentException("axes: letters from X, Y, Z, C, T, got " + axes);
    }
    for (int l = 0; l < levels.size(); l++) {
      RandomAccessibleInterval<? extends RealType<?>> r = levels.get(l);
      if (r == null || r.numDimensions() != axes.length()) {
        throw new IllegalArgumentException(
            "levels["
                + l
                + "] has "
                + (r == null ? "no image" : r.numDimensions() + " dimensions")
                + ", axes \""
                + axes
                + "\" name "
                + axes.length());
      }
    }
    if (voxelSize == null || voxelSize.length != 3) {
      throw new IllegalArgumentException("voxelSize: give [sx, sy, sz]");
    }
    for (double s : voxelSize) {
      if (!(s > 0) || Double.isInfinite(s)) {
        throw new IllegalArgumentException("voxelSize: sizes must be > 0, got " + s);
      }
    }
    return new org.leversc.fiji.volume.multires.ImgLib2Levels(title, levels, axes, voxelSize);
  }
}
