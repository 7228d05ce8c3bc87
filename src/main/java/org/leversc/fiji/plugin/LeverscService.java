package org.leversc.fiji.plugin;

import ij.ImagePlus;
import java.util.List;
import net.imglib2.RandomAccessibleInterval;
import net.imglib2.type.numeric.RealType;
import org.scijava.service.SciJavaService;

/**
 * Owns the viewer's figures: shows images in them, finds and closes them. Scripts get it with
 * {@code #@ LeverscService lsc}; each figure also serves its HTTP API on port 3000 + number.
 */
public interface LeverscService extends SciJavaService {

  /** Shows an image in a new figure (the lowest free number). */
  LeverscFigure show(ImagePlus image);

  /** Shows an image in figure {@code number}, replacing what it showed, or in a new one. */
  LeverscFigure show(ImagePlus image, int number);

  /**
   * Shows an imglib2 image in a new figure.
   *
   * @param axes one letter per dimension from X, Y, Z, C, T (e.g. "XYZ", "XYCZT")
   * @param voxelSize [sx, sy, sz]
   */
  <T extends RealType<T>> LeverscFigure show(
      RandomAccessibleInterval<T> image, String axes, double[] voxelSize, String title);

  /** The open figures, by number. */
  List<LeverscFigure> figures();

  /** Figure {@code number}, or null. */
  LeverscFigure figure(int number);

  /** Closes a figure: its window, its server and its GPU resources. */
  void close(int number);

  void closeAll();

  /** Whether figures open without windows (no display, or {@code -Dleversc.headless=true}). */
  boolean isHeadless();
}
