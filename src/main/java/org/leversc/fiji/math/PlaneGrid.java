package org.leversc.fiji.math;

/**
 * The yellow grid drawn on the sampling plane. SPEC §4 leaves its look open; this class is the one
 * definition both renderers follow: lines every {@link #SPACING} world units along the plane's
 * screen axes through the plane centre, {@link #HALF_WIDTH_PIXELS} pixels either side, composited
 * at the plane's depth with opacity {@link #OPACITY}, and only inside the volume box.
 */
public final class PlaneGrid {

  /** Line spacing in world units: ten cells across the volume's largest side. */
  public static final double SPACING = 0.2;

  /** Half the line width, in pixels at the plane's depth. */
  public static final double HALF_WIDTH_PIXELS = 0.75;

  public static final double OPACITY = 0.6;

  /** The grid colour, yellow. */
  public static final double[] COLOR = {1, 1, 0};

  private PlaneGrid() {}

  /**
   * Half the line width in world units at eye depth {@code depth} for a frame {@code height} pixels
   * tall (a pixel covers 2·tan(15°)·depth / height there).
   */
  public static double halfWidthWorld(double depth, int height) {
    return HALF_WIDTH_PIXELS * 2 * Camera.TAN_HALF_FOV * depth / height;
  }

  /**
   * Whether the plane point with eye-space (x, y) offsets {@code dx, dy} from the plane centre lies
   * on a grid line of half-width {@code halfWidth}.
   */
  public static boolean onLine(double dx, double dy, double halfWidth) {
    return distanceToLine(dx) <= halfWidth || distanceToLine(dy) <= halfWidth;
  }

  private static double distanceToLine(double q) {
    double cells = q / SPACING;
    return Math.abs(cells - Math.floor(cells + 0.5)) * SPACING;
  }
}
