package org.leversc.fiji.math;

/**
 * A voxel grid placed in world space (SPEC §3): voxel centres at integer coordinates, the grid
 * spanning [-0.5, N-0.5] per axis, centred on the origin and scaled so that its largest physical
 * side spans [-1, 1].
 */
public final class VolumeGeometry {

  private final int[] dims;
  private final double[] voxelSize;
  private final double extent;

  /**
   * @param dims voxels along x, y, z (each ≥ 1)
   * @param voxelSize physical size of a voxel along x, y, z (each > 0)
   */
  public VolumeGeometry(int[] dims, double[] voxelSize) {
    if (dims.length != 3 || voxelSize.length != 3) {
      throw new IllegalArgumentException("dims and voxelSize need 3 entries each");
    }
    for (int i = 0; i < 3; i++) {
      if (dims[i] < 1) {
        throw new IllegalArgumentException("dimension " + "xyz".charAt(i) + " must be ≥ 1");
      }
      if (!(voxelSize[i] > 0) || Double.isInfinite(voxelSize[i])) {
        throw new IllegalArgumentException("voxel size " + "xyz".charAt(i) + " must be > 0");
      }
    }
    this.dims = dims.clone();
    this.voxelSize = voxelSize.clone();
    this.extent =
        Math.max(dims[0] * voxelSize[0], Math.max(dims[1] * voxelSize[1], dims[2] * voxelSize[2]));
  }

  public int dim(int axis) {
    return dims[axis];
  }

  public int[] dims() {
    return dims.clone();
  }

  public double voxelSize(int axis) {
    return voxelSize[axis];
  }

  public double[] voxelSize() {
    return voxelSize.clone();
  }

  /** E: the largest physical side, max(X·sx, Y·sy, Z·sz). */
  public double physicalExtent() {
    return extent;
  }

  /** Half the box's side along {@code axis} in world units: N·s / E. */
  public double halfExtent(int axis) {
    return dims[axis] * voxelSize[axis] / extent;
  }

  public Vec3 halfExtents() {
    return new Vec3(halfExtent(0), halfExtent(1), halfExtent(2));
  }

  /** r = |(X·sx, Y·sy, Z·sz)| / E, the radius of the box's bounding sphere in world units. */
  public double boundingRadius() {
    return halfExtents().length();
  }

  /** The finest voxel spacing in world units: min(s) · 2 / E. */
  public double finestSpacingWorld() {
    return Math.min(voxelSize[0], Math.min(voxelSize[1], voxelSize[2])) * 2 / extent;
  }

  /** w = (v + 0.5 − N/2) · s · 2/E. */
  public Vec3 voxelToWorld(Vec3 v) {
    return new Vec3(toWorld(v.x(), 0), toWorld(v.y(), 1), toWorld(v.z(), 2));
  }

  /** The inverse of {@link #voxelToWorld}. */
  public Vec3 worldToVoxel(Vec3 w) {
    return new Vec3(toVoxel(w.x(), 0), toVoxel(w.y(), 1), toVoxel(w.z(), 2));
  }

  private double toWorld(double v, int axis) {
    return (v + 0.5 - dims[axis] / 2.0) * voxelSize[axis] * 2 / extent;
  }

  private double toVoxel(double w, int axis) {
    return w * extent / (2 * voxelSize[axis]) + dims[axis] / 2.0 - 0.5;
  }

  /** The grid's centre in voxel coordinates, ((X−1)/2, (Y−1)/2, (Z−1)/2). */
  public Vec3 centreVoxel() {
    return new Vec3((dims[0] - 1) / 2.0, (dims[1] - 1) / 2.0, (dims[2] - 1) / 2.0);
  }

  /** Whether a continuous voxel coordinate lies in the box [-0.5, N-0.5]³. */
  public boolean containsVoxel(Vec3 v) {
    for (int i = 0; i < 3; i++) {
      double c = v.get(i);
      if (!(c >= -0.5 && c <= dims[i] - 0.5)) {
        return false;
      }
    }
    return true;
  }
}
