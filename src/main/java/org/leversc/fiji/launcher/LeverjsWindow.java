package org.leversc.fiji.launcher;

import ij.ImagePlus;
import ij.process.ColorProcessor;
import java.awt.GraphicsEnvironment;
import java.awt.Rectangle;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.function.Consumer;
import javax.swing.SwingUtilities;
import org.leversc.fiji.DaemonThreads;
import org.leversc.fiji.figure.Figure;
import org.leversc.fiji.figure.PickResult;
import org.leversc.fiji.plugin.ImageJMovies;
import org.leversc.fiji.render.Frame;
import org.leversc.fiji.ui.FigureWindow;
import org.leversc.fiji.ui.MovieOutput;

/**
 * The viewer window of a {@code leverjs --window} process (SPEC §9: the Python client's {@code
 * Viewer()} under a display): the same window as Fiji's, on the figure the process serves. Snapshot
 * opens the frame as an ImageJ image; closing the window ends the process, as closing a Fiji figure
 * window closes the figure.
 */
final class LeverjsWindow {

  private LeverjsWindow() {}

  /**
   * Opens the window on the event thread and waits until it is shown.
   *
   * @param closed runs (on the event thread) once the user closed the window
   * @throws IllegalStateException where there is no display to open it on
   */
  static FigureWindow open(Figure figure, String title, Runnable closed, Consumer<String> warn)
      throws Exception {
    if (GraphicsEnvironment.isHeadless()) {
      throw new IllegalStateException("no display to open the viewer window on");
    }
    ExecutorService worker =
        Executors.newSingleThreadExecutor(DaemonThreads.named("leverjs-window-actions"));
    FigureWindow.Actions actions =
        new FigureWindow.Actions() {
          @Override
          public void voxelClicked(PickResult pick) {}

          @Override
          public void snapshot() {
            worker.execute( // waits for a frame, which the event thread must not
                () -> {
                  try {
                    Frame f = figure.capture();
                    new ImagePlus(
                            "Snapshot of " + title,
                            new ColorProcessor(f.width(), f.height(), f.rgb()))
                        .show();
                  } catch (RuntimeException e) {
                    warn.accept("snapshot failed: " + e.getMessage());
                  }
                });
          }

          @Override
          public void resend() {}

          @Override
          public boolean canResend() {
            return false; // the image came from a client, which sends it again itself
          }

          @Override
          public MovieOutput movieOutput() {
            return new ImageJMovies();
          }

          @Override
          public void closed() {
            worker.shutdown();
            closed.run();
          }
        };
    FigureWindow[] window = new FigureWindow[1];
    SwingUtilities.invokeAndWait(
        () -> {
          FigureWindow w = new FigureWindow(figure, title, actions);
          Rectangle screen = w.getGraphicsConfiguration().getBounds();
          w.setLocation(
              screen.x + Math.max(0, (screen.width - w.getWidth()) / 2),
              screen.y + Math.max(0, (screen.height - w.getHeight()) / 2));
          w.setVisible(true);
          window[0] = w;
        });
    SwingUtilities.invokeAndWait(() -> {}); // after the window-opened event setVisible posted
    return window[0];
  }
}
