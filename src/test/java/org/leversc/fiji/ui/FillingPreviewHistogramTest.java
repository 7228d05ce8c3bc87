package org.leversc.fiji.ui;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.util.concurrent.Semaphore;
import org.junit.jupiter.api.Test;
import org.leversc.fiji.params.FigureState;
import org.leversc.fiji.volume.multires.CacheBudgets;
import org.leversc.fiji.volume.multires.ForwardingSource;
import org.leversc.fiji.volume.multires.InMemoryLevels;
import org.leversc.fiji.volume.multires.MultiResolutionImage;
import org.leversc.fiji.volume.multires.MultiResolutionSource;
import org.leversc.fiji.volume.multires.PreviewLimits;

/** The sidebar's histogram of a preview that fills in the background is drawn again when full. */
class FillingPreviewHistogramTest {

  /** Reads on the preview's workers wait for permits. */
  private static final class Held extends ForwardingSource {
    final Semaphore permits = new Semaphore(0);

    Held(MultiResolutionSource inner) {
      super(inner);
    }

    @Override
    public void read(int level, int time, int channel, int[] min, int[] size, float[] out)
        throws IOException {
      if (Thread.currentThread().getName().startsWith("leversc-preview-")) {
        try {
          permits.acquire();
        } catch (InterruptedException e) {
          throw new IOException("interrupted", e);
        }
      }
      inner.read(level, time, channel, min, size, out);
    }
  }

  private static long sum(long[] a, int from) {
    long n = 0;
    for (int i = from; i < a.length; i++) {
      n += a[i];
    }
    return n;
  }

  @Test
  void theHistogramOfAFillingPreviewIsCountedAgainOnceItIsFull() throws Exception {
    int[] d = {64, 64, 32};
    float[] v = new float[d[0] * d[1] * d[2]];
    for (int i = 0; i < v.length; i++) {
      v[i] = (i * 31) % 1000;
    }
    Held held =
        new Held(
            new InMemoryLevels(
                "histogram",
                new int[][] {d},
                new double[][] {{1, 1, 1}},
                1,
                1,
                new float[][][] {{v}},
                true,
                null));
    try (WindowHarness h = new WindowHarness(96, 72)) {
      MultiResolutionImage image =
          MultiResolutionImage.open(
              held, new CacheBudgets(16L << 20, 16L << 20), new PreviewLimits(32, 1L << 30, 4, 0));
      h.figure.show(image, FigureState.ImageLink.NONE);
      WindowHarness.settle();
      long[] before = h.window.channelPanel(0).histogramCounts();
      assertEquals(0, sum(before, 1), "nothing of the preview is read yet");
      held.permits.release(1_000_000);
      assertTrue(image.awaitPreviewFilled(30_000));
      WindowHarness.settle();
      long[] after = h.window.channelPanel(0).histogramCounts();
      assertEquals(sum(before, 0), sum(after, 0), "the same voxels counted");
      assertTrue(sum(after, 1) > sum(after, 0) / 2, "the filled values spread over the bins");
    }
  }
}
