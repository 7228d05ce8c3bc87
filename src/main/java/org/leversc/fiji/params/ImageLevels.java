package org.leversc.fiji.params;

import java.util.List;

/**
 * The resolution levels of the image a state shows (SPEC §2a): the [X, Y, Z] of each level, finest
 * first. A multiresolution image has its grid's levels (the source's and any coarser ones derived
 * for its preview); every other image (in core, downsampled or not) has one level, its original
 * grid. This is the one place {@code /info} and the {@code viewParams.level} check read the levels
 * from.
 */
public final class ImageLevels {

  private ImageLevels() {}

  /** Each level's [X, Y, Z], finest first; empty while the figure shows no image. */
  public static List<int[]> of(FigureState s) {
    if (s.isMultiResolution()) { // its grid: the source's levels and any derived ones
      return s.resolutionLevels();
    }
    if (s.volume() == null) {
      return List.of();
    }
    return List.of(s.volume().sourceGeometry().dims());
  }

  /** The number of levels {@code viewParams.level} may choose from (1 while empty). */
  public static int count(FigureState s) {
    return Math.max(1, of(s).size());
  }

  /**
   * Checks a view's {@code level} against the levels of the image a state shows: "auto", or 0…n −
   * 1.
   *
   * @throws InvalidParameterException naming {@code viewParams.level}
   */
  public static void requireValid(ViewParams v, FigureState s) {
    int n = count(s);
    if (!v.autoLevel() && (v.level() < 0 || v.level() >= n)) {
      throw new InvalidParameterException("viewParams.level", rule(n) + ", got " + v.level());
    }
  }

  /** What {@code level} may be for an image of {@code levels} levels, for error messages. */
  static String rule(int levels) {
    return levels <= 1
        ? "must be \"auto\" or 0 (this image has one resolution level)"
        : "must be \"auto\" or a level from 0 to "
            + (levels - 1)
            + " (this image has "
            + levels
            + " resolution levels)";
  }
}
