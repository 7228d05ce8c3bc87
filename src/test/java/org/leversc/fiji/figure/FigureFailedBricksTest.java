package org.leversc.fiji.figure;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.util.concurrent.atomic.AtomicInteger;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;
import org.leversc.fiji.params.FigureState;
import org.leversc.fiji.render.CpuRenderer;
import org.leversc.fiji.volume.multires.CacheBudgets;
import org.leversc.fiji.volume.multires.ForwardingSource;
import org.leversc.fiji.volume.multires.InMemoryLevels;
import org.leversc.fiji.volume.multires.MultiResolutionImage;
import org.leversc.fiji.volume.multires.MultiResolutionSource;

/**
 * A capture and {@code /drawComplete} agree on what "complete" means where hundreds of bricks
 * cannot be read: every brick the frame needs was drawn or has failed (nothing is still coming).
 */
class FigureFailedBricksTest {

  private static final int[] DIMS = {256, 256, 64};

  private Figure figure;

  @AfterEach
  void close() {
    if (figure != null) {
      figure.close();
    }
  }

  /** Reads of the two finest levels fail (corrupt chunks), counted. */
  private static final class Corrupt extends ForwardingSource {
    final AtomicInteger failed = new AtomicInteger();

    Corrupt(MultiResolutionSource inner) {
      super(inner);
    }

    @Override
    public void read(int level, int time, int channel, int[] min, int[] size, float[] out)
        throws IOException {
      if (level <= 1) {
        failed.incrementAndGet();
        throw new IOException("chunk " + min[0] + "/" + min[1] + "/" + min[2] + " is corrupt");
      }
      inner.read(level, time, channel, min, size, out);
    }
  }

  private static InMemoryLevels pyramid() {
    int n = DIMS[0] * DIMS[1] * DIMS[2];
    float[][] level0 = new float[1][n];
    for (int i = 0; i < n; i++) {
      level0[0][i] = (i * 7919) % 4000;
    }
    return InMemoryLevels.pyramid(
        "noise", DIMS, new double[] {1, 1, 1}, 1, 1, level0, 4, true, null);
  }

  @Test
  void aCaptureWithHundredsOfFailedBricksIsCompleteExactlyWhenDrawCompleteSaysSo()
      throws IOException {
    Corrupt source = new Corrupt(pyramid());
    MultiResolutionImage image =
        MultiResolutionImage.open(source, new CacheBudgets(256L << 20, 256L << 20));
    figure = new Figure(4, "t", new CpuRenderer(2), 96, 72, m -> {});
    figure.show(image, FigureState.ImageLink.NONE);
    figure.model().update(s -> s.withView(s.view().withLevel(0).withZoom(0.2)));
    Capture sized = figure.screenCap(120, 90);
    boolean drawn = figure.drawComplete(30_000);
    assertTrue(source.failed.get() >= 100, "hundreds of bricks failed: " + source.failed);
    assertEquals(sized.complete(), drawn, "the capture and drawComplete agree");
    assertTrue(sized.complete(), "failed bricks are settled: drawn from the coarser level");
    Capture view = figure.screenCap();
    assertEquals(figure.drawComplete(), view.complete(), "and so does the view's capture");
    assertTrue(image.errorSummary() != null, "the failures are reported");
  }
}
