package org.leversc.fiji.ui;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Dimension;
import java.awt.Graphics;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.geom.Path2D;
import javax.swing.JComponent;
import org.leversc.fiji.math.TransferFunction;
import org.leversc.fiji.params.ChannelParams;

/** A small plot of one channel's transfer function, in the channel's colour. */
final class TransferPlot extends JComponent {

  private static final long serialVersionUID = 1L;
  private transient ChannelParams params;

  TransferPlot() {
    setPreferredSize(new Dimension(160, 40));
    setMinimumSize(new Dimension(60, 30));
  }

  void show(ChannelParams p) {
    params = p;
    repaint();
  }

  @Override
  protected void paintComponent(Graphics g0) {
    Graphics2D g = (Graphics2D) g0.create();
    int w = getWidth();
    int h = getHeight();
    g.setColor(new Color(30, 30, 30));
    g.fillRect(0, 0, w, h);
    if (params != null) {
      g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
      double[] c = params.color();
      g.setColor(new Color((float) c[0], (float) c[1], (float) c[2]));
      g.setStroke(new BasicStroke(1.5f));
      Path2D path = new Path2D.Double();
      for (int x = 0; x < w; x++) {
        double v = x / (double) Math.max(1, w - 1);
        double i =
            TransferFunction.intensity(v, params.dark(), params.medium(), params.bright())
                * params.alpha();
        double y = (h - 2) - i * (h - 4);
        if (x == 0) {
          path.moveTo(x, y);
        } else {
          path.lineTo(x, y);
        }
      }
      g.draw(path);
    }
    g.dispose();
  }
}
