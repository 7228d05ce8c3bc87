package org.leversc.fiji.params;

import java.util.Arrays;
import org.leversc.fiji.math.Mat3;

/**
 * The view parameters of SPEC §5, immutable. Arrays are copied in and out.
 *
 * @param worldRot 16 numbers, column-major 4×4; only the upper-left 3×3 rotation is used
 * @param zoom camera distance factor in [−10, 0.99]
 * @param pan [pan_x, pan_y] in world units
 * @param bgColor background RGB in [0, 1]
 * @param clipMode what is drawn relative to the sampling plane
 * @param planeCenter a point of the sampling plane, in voxel coordinates of the original grid
 * @param sampleRate samples per finest voxel spacing, > 0
 * @param time the time point shown, 0-based
 * @param renderMode compositing or maximum intensity projection
 * @param level the resolution level of a multiresolution image (SPEC §2a): {@link #LEVEL_AUTO}, or
 *     a fixed level ≥ 0 (0 the finest); in-core images have one level, so only auto or 0 apply
 */
public record ViewParams(
    double[] worldRot,
    double zoom,
    double[] pan,
    double[] bgColor,
    ClipMode clipMode,
    double[] planeCenter,
    double sampleRate,
    int time,
    RenderMode renderMode,
    int level) {

  /** {@code level} "auto": each brick from the coarsest level that is fine enough (SPEC §2a). */
  public static final int LEVEL_AUTO = -1;

  public static final double MIN_ZOOM = -10;
  public static final double MAX_ZOOM = 0.99;

  /**
   * Upper bound on {@code sampleRate}. SPEC §5 sets none; past this a frame takes minutes on a CPU
   * and gains nothing visible, so larger values are refused rather than hanging a figure.
   */
  public static final double MAX_SAMPLE_RATE = 64;

  /**
   * Bound on |pan_x| and |pan_y| in world units. The volume spans [-1, 1]; a pan of a thousand such
   * units already puts it a fraction of a pixel in size far off screen, and a bound keeps every
   * camera position and picked point finite.
   */
  public static final double MAX_PAN = 1e3;

  /**
   * Bound on |planeCenter| in voxels. A volume is at most 65535 voxels a side; a plane through a
   * point a hundred times further is far off the volume, and a bound keeps every plane computation
   * finite (1e308 was accepted, and every frame after it failed).
   */
  public static final double MAX_PLANE_CENTER = 1e7;

  /** How far RᵀR may stray from I before worldRot is refused as not a rotation. */
  public static final double ROTATION_TOLERANCE = 1e-3;

  public ViewParams {
    worldRot = worldRot.clone();
    pan = pan.clone();
    bgColor = bgColor.clone();
    planeCenter = planeCenter.clone();
    java.util.Objects.requireNonNull(clipMode, "clipMode");
    java.util.Objects.requireNonNull(renderMode, "renderMode");
  }

  /** The view at level "auto". */
  public ViewParams(
      double[] worldRot,
      double zoom,
      double[] pan,
      double[] bgColor,
      ClipMode clipMode,
      double[] planeCenter,
      double sampleRate,
      int time,
      RenderMode renderMode) {
    this(
        worldRot,
        zoom,
        pan,
        bgColor,
        clipMode,
        planeCenter,
        sampleRate,
        time,
        renderMode,
        LEVEL_AUTO);
  }

  /** The view in the default render mode (composite). */
  public ViewParams(
      double[] worldRot,
      double zoom,
      double[] pan,
      double[] bgColor,
      ClipMode clipMode,
      double[] planeCenter,
      double sampleRate,
      int time) {
    this(
        worldRot,
        zoom,
        pan,
        bgColor,
        clipMode,
        planeCenter,
        sampleRate,
        time,
        RenderMode.COMPOSITE);
  }

  /**
   * The defaults: identity, zoom 0, no pan, black, clip off, plane at the centre, rate 1,
   * compositing.
   */
  public static ViewParams defaults(double[] volumeCentre) {
    return new ViewParams(
        Mat3.identity().toColumnMajor4x4(),
        0,
        new double[2],
        new double[3],
        ClipMode.OFF,
        volumeCentre,
        1,
        0);
  }

  @Override
  public double[] worldRot() {
    return worldRot.clone();
  }

  @Override
  public double[] pan() {
    return pan.clone();
  }

  @Override
  public double[] bgColor() {
    return bgColor.clone();
  }

  @Override
  public double[] planeCenter() {
    return planeCenter.clone();
  }

  /** The rotation R (upper-left 3×3 of worldRot). */
  public Mat3 rotation() {
    return Mat3.fromColumnMajor4x4(worldRot);
  }

  public ViewParams withWorldRot(double[] m16) {
    return new ViewParams(
        m16, zoom, pan, bgColor, clipMode, planeCenter, sampleRate, time, renderMode, level);
  }

  public ViewParams withZoom(double z) {
    return new ViewParams(
        worldRot, z, pan, bgColor, clipMode, planeCenter, sampleRate, time, renderMode, level);
  }

  public ViewParams withPan(double x, double y) {
    return new ViewParams(
        worldRot,
        zoom,
        new double[] {x, y},
        bgColor,
        clipMode,
        planeCenter,
        sampleRate,
        time,
        renderMode,
        level);
  }

  public ViewParams withBgColor(double[] rgb) {
    return new ViewParams(
        worldRot, zoom, pan, rgb, clipMode, planeCenter, sampleRate, time, renderMode, level);
  }

  public ViewParams withClipMode(ClipMode mode) {
    return new ViewParams(
        worldRot, zoom, pan, bgColor, mode, planeCenter, sampleRate, time, renderMode, level);
  }

  public ViewParams withPlaneCenter(double[] p) {
    return new ViewParams(
        worldRot, zoom, pan, bgColor, clipMode, p, sampleRate, time, renderMode, level);
  }

  public ViewParams withSampleRate(double rate) {
    return new ViewParams(
        worldRot, zoom, pan, bgColor, clipMode, planeCenter, rate, time, renderMode, level);
  }

  public ViewParams withTime(int t) {
    return new ViewParams(
        worldRot, zoom, pan, bgColor, clipMode, planeCenter, sampleRate, t, renderMode, level);
  }

  public ViewParams withRenderMode(RenderMode mode) {
    return new ViewParams(
        worldRot, zoom, pan, bgColor, clipMode, planeCenter, sampleRate, time, mode, level);
  }

  public ViewParams withLevel(int l) {
    return new ViewParams(
        worldRot, zoom, pan, bgColor, clipMode, planeCenter, sampleRate, time, renderMode, l);
  }

  /** Whether {@code level} is "auto". */
  public boolean autoLevel() {
    return level == LEVEL_AUTO;
  }

  /**
   * Checks every field against SPEC §5.
   *
   * @param frames the number of time points of the figure's volume
   * @throws InvalidParameterException naming the first bad field
   */
  public void validate(int frames) {
    String p = "viewParams.";
    requireFinite(p + "worldRot", worldRot, 16);
    Mat3 r = rotation();
    if (r.orthonormalityError() > ROTATION_TOLERANCE || r.determinant() <= 0) {
      throw new InvalidParameterException(
          p + "worldRot", "the upper-left 3×3 must be a rotation (orthonormal, determinant 1)");
    }
    if (!(zoom >= MIN_ZOOM && zoom <= MAX_ZOOM)) {
      throw new InvalidParameterException(
          p + "zoom", "must be between " + MIN_ZOOM + " and " + MAX_ZOOM + ", got " + zoom);
    }
    requireFinite(p + "pan", pan, 2);
    for (double v : pan) {
      if (Math.abs(v) > MAX_PAN) {
        throw new InvalidParameterException(
            p + "pan", "values must be within ±" + MAX_PAN + " world units, got " + v);
      }
    }
    requireUnit(p + "bgColor", bgColor, 3);
    requireFinite(p + "planeCenter", planeCenter, 3);
    for (double v : planeCenter) {
      if (Math.abs(v) > MAX_PLANE_CENTER) {
        throw new InvalidParameterException(
            p + "planeCenter", "values must be within ±" + MAX_PLANE_CENTER + " voxels, got " + v);
      }
    }
    if (!(sampleRate > 0 && sampleRate <= MAX_SAMPLE_RATE)) {
      throw new InvalidParameterException(
          p + "sampleRate", "must be > 0 and ≤ " + MAX_SAMPLE_RATE + ", got " + sampleRate);
    }
    if (level < LEVEL_AUTO) {
      throw new InvalidParameterException(
          p + "level", "must be \"auto\" or an integer ≥ 0, got " + level);
    }
    if (time < 0 || time >= frames) {
      throw new InvalidParameterException(
          p + "time", "must be between 0 and " + (frames - 1) + ", got " + time);
    }
  }

  static void requireFinite(String field, double[] a, int n) {
    if (a.length != n) {
      throw new InvalidParameterException(field, "needs " + n + " numbers, got " + a.length);
    }
    for (double v : a) {
      if (!Double.isFinite(v)) {
        throw new InvalidParameterException(field, "must hold finite numbers");
      }
    }
  }

  static void requireUnit(String field, double[] a, int n) {
    requireFinite(field, a, n);
    for (double v : a) {
      if (v < 0 || v > 1) {
        throw new InvalidParameterException(field, "values must be in [0, 1], got " + v);
      }
    }
  }

  @Override
  public boolean equals(Object o) {
    return o instanceof ViewParams v
        && Arrays.equals(worldRot, v.worldRot)
        && zoom == v.zoom
        && Arrays.equals(pan, v.pan)
        && Arrays.equals(bgColor, v.bgColor)
        && clipMode == v.clipMode
        && Arrays.equals(planeCenter, v.planeCenter)
        && sampleRate == v.sampleRate
        && time == v.time
        && renderMode == v.renderMode
        && level == v.level;
  }

  @Override
  public int hashCode() {
    return Arrays.hashCode(worldRot) * 31 + Double.hashCode(zoom) * 17 + clipMode.hashCode() + time;
  }

  @Override
  public String toString() {
    return "ViewParams[worldRot="
        + Arrays.toString(worldRot)
        + ", zoom="
        + zoom
        + ", pan="
        + Arrays.toString(pan)
        + ", bgColor="
        + Arrays.toString(bgColor)
        + ", clipMode="
        + clipMode.code()
        + ", planeCenter="
        + Arrays.toString(planeCenter)
        + ", sampleRate="
        + sampleRate
        + ", time="
        + time
        + ", renderMode="
        + renderMode.wireName()
        + ", level="
        + (level == LEVEL_AUTO ? "auto" : Integer.toString(level))
        + "]";
  }
}
