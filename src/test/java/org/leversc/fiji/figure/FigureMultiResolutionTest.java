package org.leversc.fiji.figure;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.util.List;
import java.util.Random;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;
import org.leversc.fiji.Awaiting;
import org.leversc.fiji.params.FigureState;
import org.leversc.fiji.params.RenderMode;
import org.leversc.fiji.render.CpuRenderer;
import org.leversc.fiji.volume.multires.CacheBudgets;
import org.leversc.fiji.volume.multires.ForwardingSource;
import org.leversc.fiji.volume.multires.InMemoryLevels;
import org.leversc.fiji.volume.multires.MultiResolutionImage;
import org.leversc.fiji.volume.multires.MultiResolutionSource;

/** A figure showing a multiresolution image: previews, complete frames, captures and picks. */
class FigureMultiResolutionTest {

  private static final int[] DIMS = {64, 64, 32};
  private static final int W = 48;
  private static final int H = 40;

  private Figure figure;

  @AfterEach
  void close() {
    if (figure != null) {
      figure.close();
    }
  }

  /** Level-0 arrays of two channels of integer blobs, 3 levels. */
  private static InMemoryLevels pyramid() {
    Random r = new Random(3);
    int n = DIMS[0] * DIMS[1] * DIMS[2];
    float[][] level0 = new float[2][n];
    for (int c = 0; c < 2; c++) {
      double cx = 16 + 32 * r.nextDouble();
      double cy = 16 + 32 * r.nextDouble();
      for (int i = 0; i < n; i++) {
        int x = i % DIMS[0];
        int y = (i / DIMS[0]) % DIMS[1];
        int z = i / (DIMS[0] * DIMS[1]);
        double q = ((x - cx) * (x - cx) + (y - cy) * (y - cy) + 4 * (z - 16) * (z - 16)) / 150.0;
        level0[c][i] = (float) Math.floor(3000 * Math.exp(-q) + 50 * r.nextDouble());
      }
    }
    return InMemoryLevels.pyramid(
        "blobs", DIMS, new double[] {1, 1, 2}, 2, 1, level0, 3, true, null);
  }

  /**
   * A source whose brick reads of levels finer than its coarsest wait until released, and whose
   * level-0 reads of boxes starting at x = 0 fail where asked (a corrupt chunk). The level-0 sample
   * the image takes for its first look is let through: held, it would only make every open wait out
   * the sample's deadline.
   */
  private static final class Gated extends ForwardingSource {
    final CountDownLatch open = new CountDownLatch(1);
    volatile boolean corrupt;

    Gated(MultiResolutionSource inner) {
      super(inner);
    }

    @Override
    public void read(int level, int time, int channel, int[] min, int[] size, float[] out)
        throws IOException {
      if (level < inner.levels() - 1
          && !Thread.currentThread().getName().startsWith("leversc-sample-")) {
        try {
          open.await(30, TimeUnit.SECONDS);
        } catch (InterruptedException e) {
          throw new IOException("interrupted", e);
        }
      }
      if (corrupt && level == 0 && min[0] == 0) {
        throw new IOException("chunk 0/0/0 of level 0 cannot be decoded (test)");
      }
      inner.read(level, time, channel, min, size, out);
    }
  }

  private final List<String> logged = new java.util.concurrent.CopyOnWriteArrayList<>();

  private MultiResolutionImage show(MultiResolutionSource source) throws IOException {
    MultiResolutionImage image =
        MultiResolutionImage.open(source, new CacheBudgets(64L << 20, 64L << 20));
    figure = new Figure(1, "figure 1", new CpuRenderer(2), W, H, logged::add);
    figure.show(image, FigureState.ImageLink.NONE);
    figure.model().update(s -> s.withView(s.view().withLevel(0).withZoom(0.3)));
    return image;
  }

  @Test
  void screenCapWaitsForEveryBrickAndMatchesTheFrameDrawnWithAllOfThem() throws IOException {
    MultiResolutionImage image = show(pyramid());
    Capture cap = figure.screenCap();
    assertTrue(cap.complete());
    assertTrue(figure.drawComplete());
    assertArrayEquals(EveryBrickLoaded.frame(figure.state(), image, W, H).rgb(), cap.frame().rgb());
    // The same at another size, offscreen, and in MIP.
    figure.model().update(s -> s.withView(s.view().withRenderMode(RenderMode.MIP)));
    Capture mip = figure.screenCap(W, H);
    assertTrue(mip.complete());
    assertArrayEquals(EveryBrickLoaded.frame(figure.state(), image, W, H).rgb(), mip.frame().rgb());
  }

  @Test
  void framesBeforeTheBricksArriveArePreviewsAndTheFigureRedrawsWhenTheyCome() throws Exception {
    Gated gated = new Gated(pyramid());
    MultiResolutionImage image = show(gated);
    assertFalse(figure.drawComplete(500), "no brick finer than the coarsest has arrived");
    // A frame of the view exists, so the short timeout bounds only the wait for completeness.
    Awaiting.until("a frame of the view is drawn", () -> figure.drawnVersion() >= figure.version());
    figure.setCaptureTimeout(1_500);
    Capture preview = figure.screenCap();
    assertFalse(preview.complete());
    assertNotNull(preview.frame());
    figure.setCaptureTimeout(Figure.CAPTURE_TIMEOUT_MS);
    gated.open.countDown();
    assertTrue(figure.drawComplete(20_000), "drawn again, complete, once the bricks came");
    assertArrayEquals(
        EveryBrickLoaded.frame(figure.state(), image, W, H).rgb(), figure.capture().rgb());
  }

  @Test
  void aCaptureWhoseBricksDoNotComeAnswersThePreviewMarkedIncomplete() throws Exception {
    Gated gated = new Gated(pyramid());
    show(gated);
    figure.drawComplete(); // starts the view's frame, a preview while the bricks do not come
    Awaiting.until("a frame of the view is drawn", () -> figure.drawnVersion() >= figure.version());
    figure.setCaptureTimeout(2_500);
    long t0 = System.nanoTime();
    Capture cap = figure.screenCap();
    double seconds = (System.nanoTime() - t0) / 1e9;
    assertFalse(cap.complete());
    assertTrue(seconds >= 1.0 && seconds < 10, "answered after waiting, in " + seconds + " s");
    Capture offscreen = figure.screenCap(W + 8, H);
    assertFalse(offscreen.complete());
    assertEquals(W + 8, offscreen.frame().width());
    gated.open.countDown();
  }

  @Test
  void aBrickThatCannotBeReadIsReportedAndTheRestStillRenders() throws IOException {
    Gated gated = new Gated(pyramid());
    gated.corrupt = true;
    gated.open.countDown();
    MultiResolutionImage image = show(gated);
    Capture cap = figure.screenCap();
    assertTrue(cap.complete(), "a failed brick is drawn from the coarser volume, not waited for");
    assertNotNull(image.errorSummary());
    assertTrue(image.errorSummary().contains("chunk 0/0/0"), image.errorSummary());
    assertTrue(
        logged.stream().anyMatch(m -> m.contains("could not be read") && m.contains("chunk 0/0/0")),
        logged.toString());
    // Every brick that could be read is drawn: away from x = 0 the frame equals the oracle's.
    assertArrayEquals(
        EveryBrickLoaded.frameWithoutFailed(figure.state(), image, W, H).rgb(), cap.frame().rgb());
  }

  @Test
  void picksReadRawValuesFromLevelZero() throws IOException {
    InMemoryLevels source = pyramid();
    show(source);
    figure.model().update(s -> s.withViewReset().withView(s.view().withZoom(0)));
    PickResult p = figure.pick(W / 2.0, H / 2.0);
    assertTrue(p.inside());
    int[] v = p.voxel();
    int i = v[0] + DIMS[0] * (v[1] + DIMS[1] * v[2]);
    for (int c = 0; c < 2; c++) {
      assertEquals(source.array(0, 0, c)[i], p.raw()[c], 0.0, "channel " + c);
    }
  }
}
