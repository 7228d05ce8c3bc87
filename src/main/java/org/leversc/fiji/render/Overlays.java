package org.leversc.fiji.render;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Font;
import java.awt.FontMetrics;
import java.awt.Graphics2D;
import java.awt.Rectangle;
import java.awt.RenderingHints;
import java.util.Arrays;
import java.util.Comparator;
import org.leversc.fiji.math.Camera;
import org.leversc.fiji.math.LengthUnit;
import org.leversc.fiji.math.Mat3;
import org.leversc.fiji.math.ScaleBar;
import org.leversc.fiji.math.Vec3;
import org.leversc.fiji.math.VolumeGeometry;
import org.leversc.fiji.params.FigureState;
import org.leversc.fiji.params.UiElement;
import org.leversc.fiji.params.ViewCamera;
import org.leversc.fiji.params.ViewParams;

/**
 * The 2-D overlays drawn on a frame after rendering, whichever renderer drew it (so GL and CPU
 * frames stay comparable): the scale bar at the bottom right, in physical units at the sampling
 * plane's depth, and the x/y/z orientation triad at the top left. Each is hidden by its {@code
 * uiParams} field ({@code scaleBar}, {@code axes}); with both hidden the frame is left untouched.
 */
public final class Overlays {

  /** The unit a bar is labelled in where no image names one (SPEC §2: lbin's default). */
  public static final String UNIT = "µm";

  /** The bar is at most this fraction of the frame width. */
  static final double BAR_FRACTION = 0.2;

  private Overlays() {}

  /** Colours of the x, y and z arms. */
  private static final Color[] AXIS_COLORS = {
    new Color(255, 80, 80), new Color(80, 230, 80), new Color(90, 150, 255)
  };

  /**
   * Draws the overlays the state shows into {@code frame}'s own pixels (a frame just rendered for
   * this state, not yet handed out) and returns it.
   */
  public static Frame draw(Frame frame, FigureState s) {
    if (s.volume() == null) {
      return frame;
    }
    boolean bar = s.isShown(UiElement.SCALE_BAR);
    boolean axes = s.isShown(UiElement.AXES);
    if (!bar && !axes) {
      return frame;
    }
    Graphics2D g = frame.toImage().createGraphics();
    try {
      g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
      g.setRenderingHint(
          RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
      g.setFont(font(frame.height()));
      if (bar) {
        Bar b =
            scaleBar(
                s.volume().sourceGeometry(),
                s.view(),
                frame.width(),
                frame.height(),
                s.volume().unit());
        if (b != null) {
          drawBar(g, b, foreground(s.view().bgColor()), frame.width(), frame.height());
        }
      }
      if (axes) {
        drawAxes(g, s.view(), frame.width(), frame.height());
      }
    } finally {
      g.dispose();
    }
    int[] px = frame.rgb();
    for (int i = 0; i < px.length; i++) {
      px[i] &= 0xffffff; // Java 2D writes an opaque alpha byte into the packed pixels it draws
    }
    return frame;
  }

  /** A scale bar: its physical length and its pixel length. */
  public record Bar(double length, double pixels, String label) {}

  /**
   * The scale bar of a frame: the round length at most {@value #BAR_FRACTION} of the width at the
   * plane's depth, or null where the plane is not in front of the camera.
   */
  public static Bar scaleBar(VolumeGeometry grid, ViewParams view, int width, int height) {
    return scaleBar(grid, view, width, height, UNIT);
  }

  /**
   * The scale bar of a frame of an image whose voxel size is in {@code unit}, labelled in it (or
   * the metric prefix its length reads best in: "200 nm", "1 mm"; "10 voxels" for an uncalibrated
   * image).
   */
  public static Bar scaleBar(
      VolumeGeometry grid, ViewParams view, int width, int height, String unit) {
    Camera cam = ViewCamera.camera(grid, view, width, height);
    double depth = cam.eyeZ(grid.voxelToWorld(Vec3.of(view.planeCenter())));
    double perPixel = ScaleBar.physicalPerPixel(grid, depth, height);
    if (Double.isNaN(perPixel)) {
      return null;
    }
    double length = ScaleBar.roundLength(perPixel * width * BAR_FRACTION);
    return new Bar(length, length / perPixel, LengthUnit.label(length, unit));
  }

  /** Where the scale bar and its label may draw (for tests: nothing outside changes). */
  public static Rectangle scaleBarBounds(int width, int height) {
    int m = margin(height);
    int w = (int) Math.ceil(width * BAR_FRACTION) + 2 * m;
    int h = 3 * fontSize(height) + 3 * m;
    return new Rectangle(width - w, height - h, w, h);
  }

  /** Where the triad may draw. */
  public static Rectangle axesBounds(int width, int height) {
    int size = 2 * (armLength(width, height) + fontSize(height)) + 2 * margin(height);
    return new Rectangle(0, 0, size, size);
  }

  private static void drawBar(Graphics2D g, Bar b, Color fg, int width, int height) {
    int m = margin(height);
    int thick = Math.max(2, height / 120);
    int px = (int) Math.round(b.pixels());
    int x1 = width - m;
    int x0 = x1 - px;
    int y = height - m - thick;
    g.setColor(fg);
    g.fillRect(x0, y, px, thick);
    FontMetrics fm = g.getFontMetrics();
    int tw = fm.stringWidth(b.label());
    g.drawString(b.label(), x0 + (px - tw) / 2, y - fm.getDescent() - 2);
  }

  private static void drawAxes(Graphics2D g, ViewParams view, int width, int height) {
    Mat3 r = view.rotation();
    int arm = armLength(width, height);
    int m = margin(height);
    int fs = fontSize(height);
    double ox = m + fs + arm;
    double oy = m + fs + arm;
    Integer[] order = {0, 1, 2};
    // Far arms first, so the nearer ones are drawn over them (eye +z points away).
    Arrays.sort(order, Comparator.comparingDouble((Integer a) -> -r.get(2, a)));
    g.setStroke(new BasicStroke(Math.max(1.5f, height / 300f)));
    FontMetrics fm = g.getFontMetrics();
    for (int a : order) {
      double ex = r.get(0, a);
      double ey = r.get(1, a);
      int tx = (int) Math.round(ox + arm * ex);
      int ty = (int) Math.round(oy + arm * ey);
      g.setColor(AXIS_COLORS[a]);
      g.drawLine((int) Math.round(ox), (int) Math.round(oy), tx, ty);
      String name = "xyz".substring(a, a + 1);
      double len = Math.hypot(ex, ey);
      double lx = len > 1e-6 ? ex / len : 0;
      double ly = len > 1e-6 ? ey / len : 0;
      int sx = (int) Math.round(tx + lx * fs * 0.6 - fm.stringWidth(name) / 2.0);
      int sy = (int) Math.round(ty + ly * fs * 0.6 + fm.getAscent() / 2.0 - 1);
      g.drawString(name, sx, sy);
    }
  }

  /** White on dark backgrounds, black on light ones. */
  static Color foreground(double[] bg) {
    double luma = 0.299 * bg[0] + 0.587 * bg[1] + 0.114 * bg[2];
    return luma > 0.5 ? Color.BLACK : Color.WHITE;
  }

  private static int fontSize(int height) {
    return Math.max(9, Math.min(24, height / 40));
  }

  private static Font font(int height) {
    return new Font(Font.SANS_SERIF, Font.PLAIN, fontSize(height));
  }

  private static int margin(int height) {
    return Math.max(4, height / 60);
  }

  private static int armLength(int width, int height) {
    return Math.max(10, Math.min(48, Math.min(width, height) / 14));
  }
}
