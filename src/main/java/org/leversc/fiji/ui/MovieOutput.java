package org.leversc.fiji.ui;

import java.io.IOException;
import java.nio.file.Path;
import org.leversc.fiji.render.Frame;

/** Where the window's movies go (the plugin writes them with ImageJ: an AVI file, a stack). */
public interface MovieOutput {

  /** One movie being written. */
  interface Sink {
    /** Frame {@code index} (0, 1, … in order). */
    void frame(int index, Frame f) throws IOException;

    /** All frames were given: write the file, or show the stack. */
    void finish() throws IOException;

    /** Recording stopped early: drop what was gathered, write nothing. */
    void abort();
  }

  /**
   * Starts a movie.
   *
   * @param file the AVI file to write, or null for an ImageJ stack shown when done
   * @param title the stack's title
   */
  Sink open(Path file, int width, int height, double fps, String title) throws IOException;
}
