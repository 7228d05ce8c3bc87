package org.leversc.fiji.plugin;

import ij.ImagePlus;
import java.io.IOException;
import java.util.List;
import net.imglib2.RandomAccessibleInterval;
import net.imglib2.type.numeric.RealType;
import org.leversc.fiji.http.OpenPolicy;
import org.leversc.fiji.volume.multires.CacheBudgets;
import org.leversc.fiji.volume.multires.MultiResolutionSource;
import org.scijava.service.SciJavaService;

/**
 * Owns the viewer's figures: shows images in them, finds and closes them. Scripts get it with
 * {@code #@ LeverscService lsc}; each figure also serves its HTTP API on port 3000 + number.
 */
public interface LeverscService extends SciJavaService {

  /**
   * Shows an image in a new figure (the lowest free number): read whole, or where it is a virtual
   * stack too large for that, out of core with its planes read as the view needs them (SPEC §2a).
   */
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

  /**
   * Opens a multiresolution image (an OME-Zarr directory or http(s) URL, SPEC §2a) in a new figure.
   * Scripts, like Fiji's own dialog, may open anything the user can read.
   *
   * @throws IOException where nothing there can be read as a multiresolution image, saying why
   */
  LeverscFigure open(String pathOrUrl) throws IOException;

  /** As {@link #open(String)}, in figure {@code number} (replacing its image), or a new one (0). */
  LeverscFigure open(String pathOrUrl, int number) throws IOException;

  /**
   * Shows a multiresolution source in figure {@code number} (0: a new figure), which then owns it
   * (it is closed where showing fails).
   */
  LeverscFigure show(MultiResolutionSource source, int number);

  /**
   * Shows imglib2 images as the resolution levels of one image (finest first; each read lazily, as
   * Fiji's N5 and OME-Zarr readers return them) in a new figure.
   *
   * @param axes one letter per dimension from X, Y, Z, C, T, the same for every level
   * @param voxelSize [sx, sy, sz] of level 0
   */
  <T extends RealType<T>> LeverscFigure show(
      List<? extends RandomAccessibleInterval<T>> levels,
      String axes,
      double[] voxelSize,
      String title);

  /** The budgets of the brick caches of multiresolution images shown from now on. */
  CacheBudgets cacheBudgets();

  /** Sets the budgets for multiresolution images shown from now on (Cache Settings…). */
  void setCacheBudgets(CacheBudgets budgets);

  /** What the figures' {@code POST /open} may open ({@link OpenPolicy#NONE} unless set). */
  OpenPolicy openPolicy();

  /** Sets what the {@code POST /open} of figures opened from now on may open. */
  void setOpenPolicy(OpenPolicy policy);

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
