package org.leversc.fiji.volume.multires;

import org.leversc.fiji.math.VolumeGeometry;

/**
 * The bricks of every level of a multiresolution image: level L is cut into bricks of {@link
 * #SIZE}³ voxels from its origin (the last brick along an axis may hold fewer), brick (bx, by, bz)
 * holding voxels [SIZE·b, SIZE·(b + 1)) of that level. Levels relate to level 0 as {@link
 * MultiResolutionSource} says.
 */
public final class BrickGrid {

  /** Voxels along each side of a brick, without its apron. */
  public static final int SIZE = 32;

  /** Voxels along each side of a stored brick: the brick and a one-voxel apron on both sides. */
  public static final int PADDED = SIZE + 2;

  private final VolumeGeometry[] levels;

  /**
   * Bytes of one stored brick of this many channels: {@link #PADDED}³ voxels of 16 bits each. The
   * one bytes-per-brick formula: the RAM cache's full brick, the selection's cap and the GPU pool's
   * slots all count with it.
   */
  public static long brickBytes(int channels) {
    return (long) PADDED * PADDED * PADDED * channels * 2;
  }

  /** The grid of a source's levels. */
  public BrickGrid(MultiResolutionSource source) {
    levels = new VolumeGeometry[source.levels()];
    for (int l = 0; l < levels.length; l++) {
      levels[l] = new VolumeGeometry(source.dims(l), source.voxelSize(l));
    }
  }

  /** A grid from explicit level geometries, finest first. */
  public BrickGrid(VolumeGeometry... levels) {
    if (levels.length == 0) {
      throw new IllegalArgumentException("a multiresolution image needs at least one level");
    }
    this.levels = levels.clone();
  }

  public int levels() {
    return levels.length;
  }

  /** The voxel grid of a level (its dims and physical voxel size). */
  public VolumeGeometry level(int level) {
    return levels[level];
  }

  /** Level L's voxel size over level 0's along an axis: f of {@link MultiResolutionSource}. */
  public double factor(int level, int axis) {
    return levels[level].voxelSize(axis) / levels[0].voxelSize(axis);
  }

  /** Bricks along an axis of a level. */
  public int bricks(int level, int axis) {
    return (levels[level].dim(axis) + SIZE - 1) / SIZE;
  }

  /** Whether a key names a brick of this grid (its time point is not checked). */
  public boolean contains(BrickKey k) {
    return k.level() >= 0
        && k.level() < levels.length
        && k.bx() >= 0
        && k.by() >= 0
        && k.bz() >= 0
        && k.bx() < bricks(k.level(), 0)
        && k.by() < bricks(k.level(), 1)
        && k.bz() < bricks(k.level(), 2);
  }

  /** The first voxel (in its level's coordinates) of a brick along an axis. */
  public static int origin(BrickKey k, int axis) {
    return SIZE * (axis == 0 ? k.bx() : axis == 1 ? k.by() : k.bz());
  }

  /** Level-0 voxel coordinate of a level's voxel coordinate (centres, as SPEC §3 places them). */
  public double toLevel0(int level, int axis, double coordinate) {
    return (coordinate + 0.5) * factor(level, axis) - 0.5;
  }

  /** A level's voxel coordinate of a level-0 voxel coordinate. */
  public double fromLevel0(int level, int axis, double coordinate) {
    return (coordinate + 0.5) / factor(level, axis) - 0.5;
  }
}
