package org.leversc.fiji.figure;

import java.util.function.Consumer;
import org.leversc.fiji.volume.multires.BrickCache;
import org.leversc.fiji.volume.multires.BrickKey;
import org.leversc.fiji.volume.multires.MultiResolutionImage;

/**
 * Keeps a figure's render queue hearing the bricks of the multiresolution image it shows, so that
 * previews are drawn again as bricks arrive, and closes an image once no state shows it any more.
 */
final class BrickArrivals implements Consumer<BrickKey> {

  /** Failed bricks reported to the log per image; /info always has the summary. */
  private static final int FAILURES_LOGGED = 10;

  private final RenderQueue queue;
  private final Consumer<String> log;
  private volatile MultiResolutionImage shown;
  private final java.util.concurrent.atomic.AtomicInteger failures =
      new java.util.concurrent.atomic.AtomicInteger();

  BrickArrivals(RenderQueue queue, Consumer<String> log) {
    this.queue = queue;
    this.log = log;
  }

  @Override
  public void accept(BrickKey k) {
    MultiResolutionImage image = shown;
    if (image != null && image.cache().state(k) == BrickCache.State.FAILED) {
      int n = failures.incrementAndGet();
      if (n <= FAILURES_LOGGED) {
        String why =
            image.cache().errors().stream()
                .filter(f -> f.key().equals(k))
                .map(BrickCache.Failure::message)
                .findFirst()
                .orElse("brick " + k);
        log.accept("a brick could not be read (drawn from a coarser level there): " + why);
      } else if (n == FAILURES_LOGGED + 1) {
        log.accept("more bricks failed to load; /info says how many");
      }
    }
    queue.bricksArrived();
  }

  /** After a change from one image shown to another (either may be null, both the same). */
  void follow(MultiResolutionImage before, MultiResolutionImage now) {
    if (before == now) {
      return;
    }
    shown = now;
    failures.set(0);
    if (now != null) {
      now.cache().addListener(this);
    }
    if (before != null) {
      before.cache().removeListener(this);
      before.close();
    }
  }
}
