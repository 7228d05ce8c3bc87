package org.leversc.fiji.volume.multires;

import java.util.List;

/**
 * What one frame of a multiresolution image samples besides the figure's in-core volume (which
 * holds the coarsest level): bricks of finer levels, each covering its part of the volume box. The
 * bricks do not overlap; wherever no brick lies, the renderers sample the in-core volume. Both
 * renderers sample a view alike, so a frame's GL rendering is held to its CPU rendering.
 *
 * @param grid the image's levels and bricks
 * @param bricks the bricks drawn, at the levels chosen for them; none empty-checked away (an empty
 *     brick samples as 0)
 * @param samplingLevel the finest level drawn: the step Δ follows its voxel size (SPEC §2a)
 * @param complete whether every brick the frame needs, at its chosen level, is among {@code
 *     bricks}: false for a preview
 */
public record BrickView(BrickGrid grid, List<Brick> bricks, int samplingLevel, boolean complete) {

  public BrickView {
    bricks = List.copyOf(bricks);
    if (samplingLevel < 0 || samplingLevel >= grid.levels()) {
      throw new IllegalArgumentException("sampling level " + samplingLevel + " outside the grid");
    }
  }
}
