package org.leversc.fiji.figure;

import java.io.IOException;
import java.util.Objects;
import java.util.function.Supplier;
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

  /**
   * Whether a show is still wanted, decided at the moment the figure would take the image: an open
   * whose request may give up waiting (and tell its client that nothing is shown) passes one.
   */
  @FunctionalInterface
  interface Gate {
    /** Always wanted. */
    Gate ALWAYS =
        show -> {
          show.run();
          return true;
        };

    /**
     * Runs {@code show} where the image is still wanted, atomically with whatever makes it
     * unwanted; answers whether it ran.
     */
    boolean showIf(Runnable show);
  }

  /**
   * As {@link #show(Figure, MultiResolutionSource, FigureState.ImageLink)}, showing the image only
   * where {@code gate} still wants it once it is read ({@link #standard} asks just before the
   * figure takes it; this default asks before anything is read).
   *
   * @throws java.util.concurrent.CancellationException where the gate no longer wants it (the image
   *     shown before stays; the caller still owns the source)
   */
  default Volume show(
      Figure figure, MultiResolutionSource source, FigureState.ImageLink link, Gate gate) {
    if (!gate.showIf(() -> {})) {
      throw new java.util.concurrent.CancellationException(source.title() + " is not wanted");
    }
    return show(figure, source, link);
  }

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
    return standard(() -> budgets);
  }

  /** As {@link #standard(CacheBudgets)}, under the budgets {@code budgets} gives at each show. */
  static MultiResolutionShower standard(Supplier<CacheBudgets> budgets) {
    Objects.requireNonNull(budgets, "budgets");
    return new MultiResolutionShower() {
      @Override
      public Volume show(Figure figure, MultiResolutionSource source, FigureState.ImageLink link) {
        return show(figure, source, link, Gate.ALWAYS);
      }

      @Override
      public Volume show(
          Figure figure, MultiResolutionSource source, FigureState.ImageLink link, Gate gate) {
        return showStandard(budgets.get(), figure, source, link, gate);
      }
    };
  }

  private static Volume showStandard(
      CacheBudgets budgets,
      Figure figure,
      MultiResolutionSource source,
      FigureState.ImageLink link,
      Gate gate) {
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
    // Reading may have taken long: the request that wanted it may have given up meanwhile.
    if (!gate.showIf(() -> figure.show(image, link))) {
      image.close();
      throw new java.util.concurrent.CancellationException(
          source.title() + " is no longer wanted; it is not shown");
    }
    return image.volume();
  }
}
