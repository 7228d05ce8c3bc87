package org.leversc.fiji.ui;

import java.io.IOException;
import java.util.concurrent.CancellationException;
import java.util.function.BooleanSupplier;
import java.util.function.IntConsumer;
import org.leversc.fiji.figure.Figure;
import org.leversc.fiji.params.FigureState;
import org.leversc.fiji.params.Movie;

/**
 * Renders a movie's frames through a figure, one capture per frame at the chosen size (with the
 * overlays the figure shows, as every capture has). The figure's view follows the movie while it
 * records, and its view and render parameters are restored afterwards. Runs on the caller's thread,
 * never the event thread.
 */
public final class MovieRecorder {

  private MovieRecorder() {}

  /**
   * Records every frame of {@code movie} into {@code sink}.
   *
   * @throws CancellationException where {@code cancelled} turned true (the sink was aborted)
   */
  public static void record(
      Figure figure,
      Movie movie,
      int width,
      int height,
      MovieOutput.Sink sink,
      IntConsumer progress,
      BooleanSupplier cancelled)
      throws IOException {
    FigureState before = figure.state();
    boolean done = false;
    try {
      int n = movie.frames();
      for (int k = 0; k < n; k++) {
        if (cancelled.getAsBoolean()) {
          throw new CancellationException("cancelled at frame " + (k + 1) + " of " + n);
        }
        int frame = k;
        figure.model().update(s -> s.volume() == null ? s : movie.frame(s, frame));
        sink.frame(k, figure.capture(width, height));
        progress.accept(k + 1);
      }
      sink.finish();
      done = true;
    } finally {
      if (!done) {
        sink.abort();
      }
      figure
          .model()
          .update(
              s ->
                  s.volume() != before.volume()
                      ? s
                      : s.withView(before.view()).withRender(before.render()));
    }
  }
}
