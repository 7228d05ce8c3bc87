package org.leversc.fiji.ui;

import java.awt.Color;
import java.awt.Graphics;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.image.BufferedImage;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CompletableFuture;
import javax.swing.JComponent;
import javax.swing.SwingUtilities;
import org.leversc.fiji.figure.Figure;
import org.leversc.fiji.figure.FrameListener;
import org.leversc.fiji.render.Frame;

/**
 * Shows the frames a figure draws, scaled to the component (smoothly for the coarse frames drawn
 * while the user drags). Where drawing fails it says so over the last frame.
 */
public final class FrameView extends JComponent implements FrameListener {

  private static final long serialVersionUID = 1L;

  private final transient Figure figure;

  /** Futures of {@link #nextPaintedFrame()} and the figure version each needs shown. */
  private record Waiter(CompletableFuture<Frame> future, long version) {}

  // Written and read on the event dispatch thread only.
  private final transient List<Waiter> waiting = new ArrayList<>();
  private transient Frame frame;
  private transient long frameVersion = -1;
  private transient boolean preview;
  private transient String error;

  FrameView(Figure figure) {
    this.figure = figure;
    setOpaque(true);
    figure.addFrameListener(this);
  }

  @Override
  public void frameDrawn(Frame f, long version, boolean coarse) {
    SwingUtilities.invokeLater(
        () -> {
          if (version < frameVersion) {
            return; // a newer frame is shown already
          }
          frame = f;
          frameVersion = version;
          preview = coarse;
          error = null;
          repaint();
        });
  }

  @Override
  public void drawFailed(RuntimeException e) {
    String message = "Drawing failed: " + e.getMessage();
    SwingUtilities.invokeLater(
        () -> {
          error = message;
          waiting.forEach(w -> w.future().completeExceptionally(e));
          waiting.clear();
          repaint();
        });
  }

  /**
   * The first full-resolution frame this view paints that shows every change accepted before the
   * call, as the figure drew it.
   */
  public CompletableFuture<Frame> nextPaintedFrame() {
    CompletableFuture<Frame> f = new CompletableFuture<>();
    long version = figure.version();
    SwingUtilities.invokeLater(
        () -> {
          waiting.add(new Waiter(f, version));
          figure.requestRedisplay();
        });
    return f;
  }

  @Override
  protected void paintComponent(Graphics g) {
    g.setColor(Color.BLACK);
    g.fillRect(0, 0, getWidth(), getHeight());
    if (frame != null) {
      BufferedImage image = frame.toImage(); // shares the frame's pixels: no copy
      Graphics2D g2 = (Graphics2D) g.create();
      boolean exact = image.getWidth() == getWidth() && image.getHeight() == getHeight();
      if (!exact) {
        g2.setRenderingHint(
            RenderingHints.KEY_INTERPOLATION, RenderingHints.VALUE_INTERPOLATION_BILINEAR);
      }
      g2.drawImage(image, 0, 0, getWidth(), getHeight(), null);
      g2.dispose();
    }
    if (error != null) {
      g.setColor(new Color(255, 110, 110));
      g.drawString(error, 8, 20);
    }
    if (frame != null && !preview) {
      Frame f = frame;
      waiting.removeIf(
          w -> {
            if (w.version() > frameVersion) {
              return false;
            }
            w.future().complete(f);
            return true;
          });
    }
  }
}
