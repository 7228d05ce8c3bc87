package org.leversc.fiji.ui;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import org.leversc.fiji.params.FigureState;
import org.leversc.fiji.volume.multires.CacheBudgets;
import org.leversc.fiji.volume.multires.HeldPreviewFill;
import org.leversc.fiji.volume.multires.InMemoryLevels;
import org.leversc.fiji.volume.multires.MultiResolutionImage;
import org.leversc.fiji.volume.multires.PreviewLimits;

/** The sidebar's histogram of a preview that fills in the background is drawn again when full. */
class FillingPreviewHistogramTest {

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
    HeldPreviewFill held =
        new HeldPreviewFill(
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
