package org.leversc.fiji.figure;

import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicReference;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;
import org.leversc.fiji.params.FigureState;
import org.leversc.fiji.render.CpuRenderer;
import org.leversc.fiji.volume.multires.CacheBudgets;
import org.leversc.fiji.volume.multires.InMemoryLevels;
import org.leversc.fiji.volume.multires.MultiResolutionImage;

/**
 * Image replacements committed on two threads may be heard by the figure in the reverse order of
 * their commits; the brick planner still follows the image the figure shows last, never an older
 * one that is being closed.
 */
class FigureImageReplacementRaceTest {

  private static final int[] DIMS = {32, 32, 16};

  private Figure figure;
  private final CountDownLatch secondShown = new CountDownLatch(1);

  @AfterEach
  void close() {
    secondShown.countDown();
    if (figure != null) {
      figure.close();
    }
  }

  private static MultiResolutionImage image(String name) throws IOException {
    int n = DIMS[0] * DIMS[1] * DIMS[2];
    float[][] level0 = new float[1][n];
    for (int i = 0; i < n; i++) {
      level0[0][i] = (i * 31) % 200;
    }
    InMemoryLevels levels =
        InMemoryLevels.pyramid(name, DIMS, new double[] {1, 1, 1}, 1, 1, level0, 2, true, null);
    return MultiResolutionImage.open(levels, new CacheBudgets(16L << 20, 16L << 20));
  }

  @Test
  void theImageCommittedLastIsFollowedWhenTheEarlierCommitIsHeardAfterIt() throws Exception {
    figure = new Figure(1, "figure 1", new CpuRenderer(1), 32, 24, msg -> {});
    MultiResolutionImage first = image("first");
    MultiResolutionImage second = image("second");
    CountDownLatch firstHeard = new CountDownLatch(1);
    // The first commit's thread is held where it heard its change, until the second commit (on
    // this thread) has been heard in full: the listeners run in the reverse order of the commits.
    figure.imageChangeHeard =
        s -> {
          if (s.volume() == first.volume()) {
            firstHeard.countDown();
            try {
              secondShown.await(30, TimeUnit.SECONDS);
            } catch (InterruptedException e) {
              Thread.currentThread().interrupt();
            }
          }
        };
    AtomicReference<Throwable> failed = new AtomicReference<>();
    Thread committer =
        new Thread(
            () -> {
              try {
                figure.show(first, FigureState.ImageLink.NONE);
              } catch (Throwable t) {
                failed.set(t);
              }
            },
            "first-commit");
    committer.setDaemon(true);
    committer.start();
    assertTrue(firstHeard.await(30, TimeUnit.SECONDS), "the first commit is heard");
    figure.show(second, FigureState.ImageLink.NONE);
    secondShown.countDown();
    committer.join(30_000);
    assertFalse(committer.isAlive(), "the first commit's listeners returned");
    assertSame(null, failed.get());

    assertSame(second, figure.multiResolution(), "the state shows the second image");
    assertSame(second, figure.followedImage(), "the planner hears the second image's bricks");
  }
}
