package org.leversc.fiji.math;

/**
 * The view-aligned sampling plane P = { e.z = z_p } through a point given in voxel coordinates
 * (SPEC §4), and where rays meet it.
 */
public final class SamplingPlane {

  private final Camera camera;
  private final Vec3 centreEye;

  /**
   * @param camera the view
   * @param geometry the voxel grid {@code centreVoxel} is given in
   * @param centreVoxel {@code planeCenter}, a point of the plane in voxel coordinates
   */
  public SamplingPlane(Camera camera, VolumeGeometry geometry, Vec3 centreVoxel) {
    this.camera = camera;
    this.centreEye = camera.toEye(geometry.voxelToWorld(centreVoxel));
  }

  /** z_p, the plane's eye-space depth. */
  public double depth() {
    return centreEye.z();
  }

  /** The plane centre in eye space; the grid is laid out around its x and y. */
  public Vec3 centreEye() {
    return centreEye;
  }

  /**
   * Distance along the ray to the plane, or NaN where the ray runs parallel to it or meets it
   * behind the camera.
   */
  public double intersect(Ray ray) {
    Vec3 zRow = camera.rotation().row(2);
    double ez0 = zRow.dot(ray.origin()) + camera.distance();
    double ezd = zRow.dot(ray.direction());
    if (ezd == 0) {
      return Double.NaN;
    }
    double t = (depth() - ez0) / ezd;
    return t >= 0 ? t : Double.NaN;
  }
}
