package org.leversc.fiji.ui;

import org.leversc.fiji.math.Camera;
import org.leversc.fiji.math.Mat3;
import org.leversc.fiji.math.Vec3;
import org.leversc.fiji.math.VolumeGeometry;
import org.leversc.fiji.params.ViewParams;

/**
 * What mouse and keyboard gestures do to the view, as pure functions of {@link ViewParams}, so that
 * they are tested without a window. Pixel positions are in the render area, (0, 0) at the top-left.
 */
public final class Navigation {

  /** Zoom factor per wheel click: the camera distance changes by this ratio. */
  public static final double ZOOM_STEP = 1.1;

  private Navigation() {}

  /** The point of a virtual trackball under a pixel, in eye space (the front faces −z). */
  static Vec3 ballPoint(double px, double py, int w, int h) {
    double s = Math.min(w, h) / 2.0;
    double x = (px - w / 2.0) / s;
    double y = (py - h / 2.0) / s;
    double r2 = x * x + y * y;
    if (r2 > 1) {
      double r = Math.sqrt(r2);
      x /= r;
      y /= r;
      r2 = 1;
    }
    return new Vec3(x, y, -Math.sqrt(1 - r2));
  }

  /** Arcball rotation: the point under (x0, y0) follows the mouse to (x1, y1). */
  public static ViewParams rotate(
      ViewParams v, double x0, double y0, double x1, double y1, int w, int h) {
    Vec3 a = ballPoint(x0, y0, w, h);
    Vec3 b = ballPoint(x1, y1, w, h);
    Vec3 axis = a.cross(b);
    double len = axis.length();
    if (len < 1e-12) {
      return v;
    }
    double angle = Math.atan2(len, a.dot(b));
    Mat3 delta = Mat3.rotation(axis.x(), axis.y(), axis.z(), angle);
    return v.withWorldRot(delta.times(v.rotation()).orthonormalized().toColumnMajor4x4());
  }

  /** Zooms by wheel clicks: positive clicks move the camera away, negative closer. */
  public static ViewParams zoom(ViewParams v, double clicks) {
    double z = 1 - (1 - v.zoom()) * Math.pow(ZOOM_STEP, clicks);
    return v.withZoom(Math.max(ViewParams.MIN_ZOOM, Math.min(ViewParams.MAX_ZOOM, z)));
  }

  /** Pans so that what lies at the volume centre's depth follows the mouse by (dx, dy). */
  public static ViewParams pan(ViewParams v, VolumeGeometry g, double dx, double dy, int w, int h) {
    double d = Camera.fitDistance(g, w, h) * (1 - v.zoom());
    double perPixel = 2 * Camera.TAN_HALF_FOV * d / h;
    double[] p = v.pan();
    double m = ViewParams.MAX_PAN;
    return v.withPan(
        Math.max(-m, Math.min(m, p[0] + dx * perPixel)),
        Math.max(-m, Math.min(m, p[1] + dy * perPixel)));
  }

  /** The viewing direction in world space (eye +z). */
  static Vec3 viewDirection(ViewParams v) {
    return v.rotation().inverse().times(new Vec3(0, 0, 1)).normalized();
  }

  /** The plane's signed distance from the volume centre along the view, in world units. */
  public static double planeOffset(ViewParams v, VolumeGeometry g) {
    return g.voxelToWorld(Vec3.of(v.planeCenter())).dot(viewDirection(v));
  }

  /**
   * Moves the plane to a signed distance from the volume centre along the view (positive: away from
   * the camera), through the centre of the view axis.
   */
  public static ViewParams withPlaneOffset(ViewParams v, VolumeGeometry g, double offset) {
    Vec3 world = viewDirection(v).times(offset);
    return v.withPlaneCenter(g.worldToVoxel(world).toArray());
  }

  /** Moves the plane by {@code steps} finest voxel spacings along the view. */
  public static ViewParams movePlane(ViewParams v, VolumeGeometry g, double steps) {
    Vec3 world =
        g.voxelToWorld(Vec3.of(v.planeCenter()))
            .plus(viewDirection(v).times(steps * g.finestSpacingWorld()));
    return v.withPlaneCenter(g.worldToVoxel(world).toArray());
  }

  /** Off → behind-plane → slice → off. */
  public static ViewParams nextClipMode(ViewParams v) {
    return v.withClipMode(v.clipMode().next());
  }
}
