package org.leversc.fiji.figure;

import java.io.IOException;
import java.util.Objects;
import org.leversc.fiji.params.FigureState;
import org.leversc.fiji.volume.Volume;
import org.leversc.fiji.volume.multires.CacheBudgets;
import org.leversc.fiji.volume.multires.MultiResolutionImage;
import org.leversc.fiji.volume.multires.MultiResolutionSource;

/**
 * Shows a multiresolution source in a figure (SPEC §2a): the one way every entry point ({@code POST
 * /open}, the Fiji command, {@code lsc.open}, {@code lsc.show(levels, …)}) hands a source to a
 * figure. The entry points open the source and choose the figure; what showing it takes (the coarse
 * in-core volume, the brick cache under the budgets, progressive frames) is the figure's.
 */
@FunctionalInterface
public interface MultiResolutionShower {

  /**
   * Shows {@code source} in {@code figure} in place of the image it shows. On success the figure
   * owns the source and closes it when it shows another image or closes; where this throws, the
   * image shown before stays and the caller still owns (and closes) the source.
   *
   * @param link the image's link, kept by the state: its {@link FigureState.ImageLink#source()} is
   *     {@code source}, or for an ImageJ virtual stack the ImagePlus (which the window follows)
   * @return the in-core volume the figure shows now: the coarsest level, with {@link
   *     Volume#sourceGeometry()} level 0's grid
   * @throws IllegalArgumentException where the source cannot be shown, saying why
   * @throws UnsupportedOperationException where figures cannot show multiresolution images
   */
  Volume show(Figure figure, MultiResolutionSource source, FigureState.ImageLink link);

  /** The answer of {@link #standard} until figures show multiresolution images. */
  MultiResolutionShower NOT_WIRED =
      (f, s, l) -> {
        throw new UnsupportedOperationException(
            "this viewer cannot show multiresolution images yet (" + s.title() + ")");
      };

  /**
   * How figures show multiresolution sources, with the caches of each figure held to {@code
   * budgets} (from {@code --gpu-cache}/{@code --ram-cache}, Fiji's Cache Settings, or the
   * defaults). The entry points all come through here.
   */
  static MultiResolutionShower standard(CacheBudgets budgets) {
    Objects.requireNonNull(budgets, "budgets");
    return (figure, source, link) -> {
      // Before anything is read: what the renderer cannot draw is refused now, not at each frame.
      int most = figure.renderLimits().maxChannels();
      if (source.channels() > most) {
        throw new IllegalArgumentException(
            "the image has " + source.channels() + " channels; this viewer draws at most " + most);
      }
      MultiResolutionImage image;
      try {
        image = MultiResolutionImage.open(source, budgets); // closes the source where it fails
      } catch (IOException e) {
        throw new IllegalArgumentException(e.getMessage(), e);
      }
      try {
        // A bound that refuses the whole image (a URL open's byte budget) may have been met by
        // a read the first look tolerated: refuse it before it replaces what is shown. Past
        // here the reads are the image being viewed.
        source.finishOpen();
      } catch (IOException e) {
        image.close();
        throw new IllegalArgumentException(e.getMessage(), e);
      }
      figure.show(image, link);
      return image.volume();
    };
  }
}
