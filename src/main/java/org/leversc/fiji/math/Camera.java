package org.leversc.fiji.math;

/**
 * The perspective camera of SPEC §3 for one frame size: eye space has the camera at the origin
 * looking along +z, screen right = +x, screen down = +y, and {@code e = R·w + (pan_x, pan_y, d)}.
 */
public final class Camera {

  /** Half the vertical field of view, in degrees. */
  public static final double HALF_FOV_DEGREES = 15;

  /** tan(15°). */
  public static final double TAN_HALF_FOV = Math.tan(Math.toRadians(HALF_FOV_DEGREES));

  private final Mat3 rotation;
  private final Mat3 eyeToWorld;
  private final Vec3 translation;
  private final int width;
  private final int height;
  private final Vec3 originWorld;

  /**
   * @param geometry the volume's world placement (for the bounding radius)
   * @param rotation R, the upper-left 3×3 of {@code worldRot}
   * @param zoom camera distance factor, d = D0·(1 − zoom)
   * @param panX world units along screen x
   * @param panY world units along screen y
   * @param width frame width in pixels
   * @param height frame height in pixels
   */
  public Camera(
      VolumeGeometry geometry,
      Mat3 rotation,
      double zoom,
      double panX,
      double panY,
      int width,
      int height) {
    if (width < 1 || height < 1) {
      throw new IllegalArgumentException("frame size must be at least 1×1");
    }
    this.rotation = rotation;
    this.eyeToWorld = rotation.inverse();
    this.width = width;
    this.height = height;
    this.translation = new Vec3(panX, panY, fitDistance(geometry, width, height) * (1 - zoom));
    this.originWorld = toWorld(Vec3.ZERO);
  }

  /**
   * D0 = r / sin(θ): the distance at which the bounding sphere just fits the view, θ being 15° or,
   * for frames narrower than tall, the horizontal half-angle.
   */
  public static double fitDistance(VolumeGeometry geometry, int width, int height) {
    double theta =
        width < height
            ? Math.atan((double) width / height * TAN_HALF_FOV)
            : Math.toRadians(HALF_FOV_DEGREES);
    return geometry.boundingRadius() / Math.sin(theta);
  }

  public int width() {
    return width;
  }

  public int height() {
    return height;
  }

  public Mat3 rotation() {
    return rotation;
  }

  /** World-from-eye linear part, R⁻¹. */
  public Mat3 eyeToWorld() {
    return eyeToWorld;
  }

  /** (pan_x, pan_y, d). */
  public Vec3 translation() {
    return translation;
  }

  /** The camera distance d. */
  public double distance() {
    return translation.z();
  }

  /** The camera position in world space. */
  public Vec3 positionWorld() {
    return originWorld;
  }

  public Vec3 toEye(Vec3 world) {
    return rotation.times(world).plus(translation);
  }

  public Vec3 toWorld(Vec3 eye) {
    return eyeToWorld.times(eye.minus(translation));
  }

  /**
   * The unit eye-space direction through a point of the frame, in pixel units with (0, 0) the
   * top-left corner: pixel (i, j) has its centre at (i + 0.5, j + 0.5).
   */
  public Vec3 eyeDirection(double px, double py) {
    double x = (2 * px / width - 1) * ((double) width / height) * TAN_HALF_FOV;
    double y = (2 * py / height - 1) * TAN_HALF_FOV;
    return new Vec3(x, y, 1).normalized();
  }

  /** The world-space ray through a point of the frame (see {@link #eyeDirection}). */
  public Ray ray(double px, double py) {
    return new Ray(originWorld, eyeToWorld.times(eyeDirection(px, py)).normalized());
  }

  /** The ray through the centre of pixel (i, j). */
  public Ray pixelRay(int i, int j) {
    return ray(i + 0.5, j + 0.5);
  }

  /** Eye-space depth of a world point. */
  public double eyeZ(Vec3 world) {
    return rotation.row(2).dot(world) + translation.z();
  }
}
