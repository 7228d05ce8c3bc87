package org.leversc.fiji.plugin;

import ij.ImagePlus;
import ij.gui.PointRoi;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.function.Consumer;
import java.util.function.IntConsumer;
import javax.swing.SwingUtilities;
import org.leversc.fiji.figure.PickResult;
import org.leversc.fiji.ui.FigureWindow;
import org.leversc.fiji.ui.WindowPlacement;

/**
 * Opens the window of a figure where there is a display, and carries out what the window asks:
 * clicks move the source ImagePlus, Snapshot and Re-send run on a worker thread (they wait for a
 * frame or load an image, which the event thread must never do).
 */
final class FigureWindows {

  private final ExecutorService worker =
      Executors.newSingleThreadExecutor(
          r -> {
            Thread t = new Thread(r, "leversc-window-actions");
            t.setDaemon(true);
            return t;
          });
  private final Consumer<LeverscFigure> resend;
  private final IntConsumer closed;
  private final Consumer<String> warn;
  private final Consumer<LeverscFigure> open;

  /**
   * @param resend shows a figure's source image again in that figure
   * @param closed hears the number of a figure whose window the user closed
   * @param warn hears failures of window actions
   * @param open asks for the location of a multiresolution image and shows it in a figure (the
   *     window's Open OME-Zarr button; called off the event thread), or null for no such button
   */
  FigureWindows(
      Consumer<LeverscFigure> resend,
      IntConsumer closed,
      Consumer<String> warn,
      Consumer<LeverscFigure> open) {
    this.resend = resend;
    this.closed = closed;
    this.warn = warn;
    this.open = open;
  }

  /** Opens the figure's window (on the event thread, waiting for it where called elsewhere). */
  void open(LeverscFigure f) {
    Runnable create =
        () -> {
          FigureWindow w = new FigureWindow(f.figure(), "Leversc " + f.number(), actions(f));
          f.setWindow(w);
          java.awt.Rectangle at = placement(f, w);
          w.setBounds(at);
          w.setVisible(true);
          w.setLocation(at.getLocation()); // again once mapped: X11 may map it at its own place
        };
    try {
      if (SwingUtilities.isEventDispatchThread()) {
        create.run();
      } else {
        SwingUtilities.invokeAndWait(create);
      }
    } catch (Exception e) {
      throw new IllegalStateException("cannot open the viewer window: " + e, e);
    }
  }

  /** Beside the source image's window (or below ImageJ's), on the screen the window is on. */
  private static java.awt.Rectangle placement(LeverscFigure f, FigureWindow w) {
    ImagePlus imp = f.source();
    java.awt.Window source = imp == null ? null : imp.getWindow();
    java.awt.Window anchor = ij.IJ.getInstance();
    java.awt.GraphicsConfiguration gc =
        source != null && source.isShowing()
            ? source.getGraphicsConfiguration()
            : w.getGraphicsConfiguration();
    java.awt.Rectangle screen = gc.getBounds();
    java.awt.Insets in = java.awt.Toolkit.getDefaultToolkit().getScreenInsets(gc);
    screen =
        new java.awt.Rectangle(
            screen.x + in.left,
            screen.y + in.top,
            screen.width - in.left - in.right,
            screen.height - in.top - in.bottom);
    return WindowPlacement.bounds(
        source != null && source.isShowing() ? source.getBounds() : null,
        anchor != null && anchor.isShowing() ? anchor.getBounds() : null,
        w.getSize(),
        screen);
  }

  /** Closes a figure's window, if it has one. */
  static void dispose(LeverscFigure f) {
    FigureWindow w = f.window();
    if (w != null) {
      SwingUtilities.invokeLater(w::dispose);
    }
  }

  private void offEventThread(String what, Runnable r) {
    worker.execute(
        () -> {
          try {
            r.run();
          } catch (RuntimeException e) {
            warn.accept(what + " failed: " + e.getMessage());
          }
        });
  }

  private FigureWindow.Actions actions(LeverscFigure f) {
    return new FigureWindow.Actions() {
      @Override
      public void voxelClicked(PickResult pick) {
        moveSourceTo(f, pick);
      }

      @Override
      public void snapshot() {
        offEventThread(
            "snapshot",
            () -> {
              ImagePlus shot = f.capture();
              shot.setTitle("Snapshot of figure " + f.number());
              shot.show();
            });
      }

      @Override
      public void resend() {
        offEventThread("re-send", () -> resend.accept(f));
      }

      @Override
      public boolean canResend() {
        return true;
      }

      @Override
      public boolean canOpen() {
        return open != null;
      }

      @Override
      public void open() {
        offEventThread("open", () -> open.accept(f));
      }

      @Override
      public org.leversc.fiji.ui.MovieOutput movieOutput() {
        return new ImageJMovies();
      }

      @Override
      public void closed() {
        closed.accept(f.number());
      }
    };
  }

  /** Moves the source image to the clicked voxel's slice and time point and marks it. */
  static void moveSourceTo(LeverscFigure f, PickResult pick) {
    ImagePlus imp = f.source(); // null once a script replaced the image
    if (imp == null || pick.voxel() == null) {
      return;
    }
    int[] v = pick.voxel();
    int t = f.figure().state().view().time();
    imp.setPosition(imp.getC(), v[2] + 1, Math.min(imp.getNFrames(), t + 1));
    imp.setRoi(new PointRoi(v[0], v[1]));
  }

  void shutdown() {
    worker.shutdown();
  }
}
