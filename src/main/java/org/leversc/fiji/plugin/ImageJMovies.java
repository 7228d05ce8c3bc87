package org.leversc.fiji.plugin;

import ij.ImagePlus;
import ij.ImageStack;
import ij.plugin.filter.AVI_Writer;
import ij.process.ColorProcessor;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import org.leversc.fiji.render.Frame;
import org.leversc.fiji.ui.MovieOutput;

/**
 * The window's movies written with ImageJ: the frames gathered into an RGB stack (in memory, as an
 * ImageJ stack is), then written as an uncompressed AVI by ImageJ's own {@link AVI_Writer} at the
 * movie's frame rate, or shown as a stack.
 */
public final class ImageJMovies implements MovieOutput {

  @Override
  public Sink open(Path file, int width, int height, double fps, String title) {
    ImageStack stack = new ImageStack(width, height);
    return new Sink() {
      @Override
      public void frame(int index, Frame f) {
        if (f.width() != width || f.height() != height) {
          throw new IllegalArgumentException(
              "frame "
                  + index
                  + " is "
                  + f.width()
                  + "×"
                  + f.height()
                  + ", not "
                  + width
                  + "×"
                  + height);
        }
        stack.addSlice("frame " + (index + 1), new ColorProcessor(width, height, f.rgb().clone()));
      }

      @Override
      public void finish() throws IOException {
        ImagePlus imp = new ImagePlus(title, stack);
        imp.getCalibration().fps = fps;
        if (file == null) {
          imp.show();
          return;
        }
        writeAvi(imp, file);
      }

      @Override
      public void abort() {
        // Nothing was written: the frames go with the stack.
      }
    };
  }

  /** Writes an RGB stack as an uncompressed AVI at its calibration's frame rate. */
  public static void writeAvi(ImagePlus imp, Path file) throws IOException {
    Path dir = file.toAbsolutePath().getParent();
    if (dir != null && !Files.isDirectory(dir)) {
      throw new IOException("no folder " + dir);
    }
    new AVI_Writer().writeImage(imp, file.toString(), AVI_Writer.NO_COMPRESSION, 0);
  }
}
