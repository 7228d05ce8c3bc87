package org.leversc.fiji.ui;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Cursor;
import java.awt.Dimension;
import java.awt.Font;
import java.awt.Graphics;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.event.MouseAdapter;
import java.awt.event.MouseEvent;
import java.awt.geom.Path2D;
import javax.swing.JComponent;
import org.leversc.fiji.math.TransferFunction;
import org.leversc.fiji.params.ChannelParams;

/**
 * A plot of one channel: its histogram (log counts, grey, behind), its transfer function in the
 * channel's colour, and the dark, medium and bright levels as handles that can be dragged (dark and
 * bright sideways, medium up and down), with the raw values of the axis's ends below.
 */
final class TransferPlot extends JComponent {

  private static final long serialVersionUID = 1L;

  /** Hears a level dragged on the plot. */
  interface LevelDrag {
    /**
     * @param level "dark", "medium" or "bright"
     * @param value its new value in [0, 1]
     */
    void moved(String level, double value);
  }

  /** How near (pixels) a press must be to a handle to take it. */
  static final int GRAB = 6;

  private static final int AXIS = 12; // rows under the plot for the axis labels

  private transient ChannelParams params;
  private double[] logCounts; // per bin, log(1 + count) / its largest, or null
  private String axisMin = "";
  private String axisMax = "";
  private transient LevelDrag drag;
  private String dragging;

  TransferPlot() {
    setPreferredSize(new Dimension(160, 64));
    setMinimumSize(new Dimension(60, 40));
    MouseAdapter mouse =
        new MouseAdapter() {
          @Override
          public void mousePressed(MouseEvent e) {
            dragging = handleAt(e.getX(), e.getY());
          }

          @Override
          public void mouseDragged(MouseEvent e) {
            if (dragging != null && drag != null) {
              double v =
                  dragging.equals("medium")
                      ? 1 - (e.getY() - 2) / (double) Math.max(1, plotHeight() - 4)
                      : e.getX() / (double) Math.max(1, getWidth() - 1);
              drag.moved(dragging, Math.max(0, Math.min(1, v)));
            }
          }

          @Override
          public void mouseReleased(MouseEvent e) {
            dragging = null;
          }

          @Override
          public void mouseMoved(MouseEvent e) {
            String h = handleAt(e.getX(), e.getY());
            setCursor(
                Cursor.getPredefinedCursor(
                    h == null
                        ? Cursor.DEFAULT_CURSOR
                        : h.equals("medium") ? Cursor.N_RESIZE_CURSOR : Cursor.E_RESIZE_CURSOR));
          }
        };
    addMouseListener(mouse);
    addMouseMotionListener(mouse);
  }

  void onDrag(LevelDrag d) {
    drag = d;
  }

  void show(ChannelParams p) {
    params = p;
    repaint();
  }

  /**
   * The histogram to draw: counts per bin over [0, 1] (shown as log(1 + count)), and the raw values
   * of the axis's ends.
   */
  void histogram(long[] counts, String rawMin, String rawMax) {
    double top = 0;
    for (long n : counts) {
      top = Math.max(top, Math.log1p(n));
    }
    logCounts = new double[counts.length];
    for (int i = 0; i < counts.length; i++) {
      logCounts[i] = top > 0 ? Math.log1p(counts[i]) / top : 0;
    }
    axisMin = rawMin;
    axisMax = rawMax;
    repaint();
  }

  private int plotHeight() {
    return getHeight() - AXIS;
  }

  /** x of a level in [0, 1]. */
  int xOf(double level) {
    return (int) Math.round(level * (getWidth() - 1));
  }

  /** y of an intensity in [0, 1]. */
  int yOf(double intensity) {
    return (int) Math.round((plotHeight() - 2) - intensity * (plotHeight() - 4));
  }

  /** The handle under a point: medium's (at the levels' midpoint) first, then dark's, bright's. */
  String handleAt(int x, int y) {
    if (params == null) {
      return null;
    }
    int mx = xOf((params.dark() + params.bright()) / 2);
    if (Math.abs(x - mx) <= GRAB && Math.abs(y - yOf(params.medium())) <= GRAB) {
      return "medium";
    }
    int dx = Math.abs(x - xOf(params.dark()));
    int bx = Math.abs(x - xOf(params.bright()));
    if (Math.min(dx, bx) > GRAB) {
      return null;
    }
    return dx <= bx ? "dark" : "bright";
  }

  @Override
  protected void paintComponent(Graphics g0) {
    Graphics2D g = (Graphics2D) g0.create();
    int w = getWidth();
    int h = plotHeight();
    g.setColor(new Color(30, 30, 30));
    g.fillRect(0, 0, w, h);
    if (logCounts != null) {
      g.setColor(new Color(95, 95, 95));
      int n = logCounts.length;
      for (int x = 0; x < w; x++) {
        int bin = Math.min(n - 1, (int) (x / (double) w * n));
        int bar = (int) Math.round(logCounts[bin] * (h - 2));
        g.drawLine(x, h - 1, x, h - 1 - bar);
      }
    }
    if (params != null) {
      g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
      double[] c = params.color();
      Color colour = new Color((float) c[0], (float) c[1], (float) c[2]);
      g.setColor(colour);
      g.setStroke(new BasicStroke(1.5f));
      Path2D path = new Path2D.Double();
      for (int x = 0; x < w; x++) {
        double v = x / (double) Math.max(1, w - 1);
        double i =
            Math.pow(
                    TransferFunction.intensity(v, params.dark(), params.medium(), params.bright()),
                    params.gamma())
                * params.alpha();
        double y = (h - 2) - i * (h - 4);
        if (x == 0) {
          path.moveTo(x, y);
        } else {
          path.lineTo(x, y);
        }
      }
      g.draw(path);
      g.setStroke(new BasicStroke(1f));
      g.setColor(new Color(220, 220, 220));
      g.drawLine(xOf(params.dark()), 0, xOf(params.dark()), h);
      g.drawLine(xOf(params.bright()), 0, xOf(params.bright()), h);
      int mx = xOf((params.dark() + params.bright()) / 2);
      int my = yOf(params.medium());
      g.fillOval(mx - 3, my - 3, 7, 7);
    }
    g.setColor(getForeground());
    g.setFont(getFont().deriveFont(Font.PLAIN, 10f));
    int base = getHeight() - 2;
    g.drawString(axisMin, 1, base);
    int mw = g.getFontMetrics().stringWidth(axisMax);
    g.drawString(axisMax, w - mw - 1, base);
    g.dispose();
  }
}
