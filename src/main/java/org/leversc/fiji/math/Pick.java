package org.leversc.fiji.math;

/**
 * Where a frame pixel's ray meets the sampling plane, in voxel coordinates of a grid.
 *
 * @param position the continuous voxel coordinate of the meeting point
 * @param voxel the nearest voxel centre (rounded position)
 * @param inside whether the point lies inside the volume box [-0.5, N-0.5]³
 */
public record Pick(Vec3 position, int[] voxel, boolean inside) {

  /**
   * Picks the point under a pixel position (pixel units, (0, 0) the top-left corner; pixel (i, j)
   * has its centre at (i + 0.5, j + 0.5)).
   *
   * @return the pick, or null where the ray does not meet the plane in front of the camera, or
   *     meets it so far away that the point is not a finite voxel coordinate within int range
   */
  public static Pick at(
      Camera camera, SamplingPlane plane, VolumeGeometry geometry, double px, double py) {
    Ray ray = camera.ray(px, py);
    double t = plane.intersect(ray);
    if (Double.isNaN(t)) {
      return null;
    }
    Vec3 v = geometry.worldToVoxel(ray.at(t));
    for (int a = 0; a < 3; a++) {
      // NaN fails both tests; ±Infinity and what would round to a voxel past int range too.
      if (!(Math.abs(v.get(a)) < Integer.MAX_VALUE - 1)) {
        return null;
      }
    }
    int[] voxel = {
      (int) Math.floor(v.x() + 0.5), (int) Math.floor(v.y() + 0.5), (int) Math.floor(v.z() + 0.5)
    };
    return new Pick(v, voxel, geometry.containsVoxel(v));
  }
}
