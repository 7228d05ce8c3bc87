package org.leversc.fiji.volume.multires;

/**
 * The bounds of a multiresolution image's in-core preview (its coarsest level, SPEC §2a): how large
 * the preview may be, how many voxels deriving it may read in the background, how many time points
 * it may keep, and how often its progress is shown. Tests lower them; the viewer uses {@link
 * #DEFAULT}.
 *
 * @param maxSide largest side of the preview; coarser levels are derived past it
 * @param maxFillVoxels most voxels (all channels and time points) of the source's own coarsest
 *     level that deriving the preview may read; an image over it is refused at open
 * @param maxFrames most time points an image may have (the preview keeps each)
 * @param publishMillis least time between two steps of a filling preview shown to the renderers
 */
public record PreviewLimits(int maxSide, long maxFillVoxels, int maxFrames, long publishMillis) {

  /**
   * 256 a side, 2³⁶ voxels read (a 4096³ level, tens of minutes in the background; 65535³ would
   * take months), 65536 time points, a step shown every 500 ms at most.
   */
  public static final PreviewLimits DEFAULT = new PreviewLimits(256, 1L << 36, 1 << 16, 500);

  public PreviewLimits {
    if (maxSide < 1 || maxFillVoxels < 1 || maxFrames < 1 || publishMillis < 0) {
      throw new IllegalArgumentException(
          "preview limits must be positive: side "
              + maxSide
              + ", voxels "
              + maxFillVoxels
              + ", time points "
              + maxFrames
              + ", publish every "
              + publishMillis
              + " ms");
    }
  }
}
