package org.leversc.fiji.params;

import org.leversc.fiji.math.Camera;
import org.leversc.fiji.math.Pick;
import org.leversc.fiji.math.SamplingPlane;
import org.leversc.fiji.math.Vec3;
import org.leversc.fiji.math.VolumeGeometry;

/**
 * The camera and sampling plane that view parameters define for a frame (SPEC §3–4), in one place:
 * the renderers march with them and picking reads them, so what is picked is what is drawn.
 */
public final class ViewCamera {

  private ViewCamera() {}

  /** The camera of a W×H frame of a volume with this grid. */
  public static Camera camera(VolumeGeometry grid, ViewParams view, int width, int height) {
    double[] pan = view.pan();
    return new Camera(grid, view.rotation(), view.zoom(), pan[0], pan[1], width, height);
  }

  /** The view-aligned sampling plane through {@code view.planeCenter()}. */
  public static SamplingPlane plane(Camera camera, VolumeGeometry grid, ViewParams view) {
    return new SamplingPlane(camera, grid, Vec3.of(view.planeCenter()));
  }

  /**
   * Where the ray of a frame position (pixel units, pixel (i, j) centred at (i + 0.5, j + 0.5))
   * meets the sampling plane, in the grid's voxel coordinates.
   *
   * @return the pick, or null where the ray does not meet the plane in front of the camera
   */
  public static Pick pick(
      VolumeGeometry grid, ViewParams view, int width, int height, double px, double py) {
    Camera cam = camera(grid, view, width, height);
    return Pick.at(cam, plane(cam, grid, view), grid, px, py);
  }
}
