package org.leversc.fiji.figure;

import java.util.function.Consumer;
import org.leversc.fiji.volume.multires.BrickKey;
import org.leversc.fiji.volume.multires.MultiResolutionImage;

/**
 * Keeps a figure's render queue hearing the bricks of the multiresolution image it shows, so that
 * previews are drawn again as bricks arrive, and closes an image once no state shows it any more.
 */
final class BrickArrivals implements Consumer<BrickKey> {

  private final RenderQueue queue;

  BrickArrivals(RenderQueue queue) {
    this.queue = queue;
  }

  @Override
  public void accept(BrickKey k) {
    queue.bricksArrived();
  }

  /** After a change from one image shown to another (either may be null, both the same). */
  void follow(MultiResolutionImage before, MultiResolutionImage now) {
    if (before == now) {
      return;
    }
    if (now != null) {
      now.cache().addListener(this);
    }
    if (before != null) {
      before.cache().removeListener(this);
      before.close();
    }
  }
}
