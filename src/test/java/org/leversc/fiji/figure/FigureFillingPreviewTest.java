package org.leversc.fiji.figure;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.util.List;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicInteger;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;
import org.leversc.fiji.Awaiting;
import org.leversc.fiji.math.VolumeGeometry;
import org.leversc.fiji.params.FigureState;
import org.leversc.fiji.render.BrickSelection;
import org.leversc.fiji.render.CpuRenderer;
import org.leversc.fiji.render.Scene;
import org.leversc.fiji.volume.multires.BrickGrid;
import org.leversc.fiji.volume.multires.BrickKey;
import org.leversc.fiji.volume.multires.CacheBudgets;
import org.leversc.fiji.volume.multires.HeldPreviewFill;
import org.leversc.fiji.volume.multires.InMemoryLevels;
import org.leversc.fiji.volume.multires.MultiResolutionImage;
import org.leversc.fiji.volume.multires.MultiResolutionSource;
import org.leversc.fiji.volume.multires.PreviewLimits;

/**
 * A figure showing an image without a pyramid while its preview fills in the background: frames say
 * they are incomplete until what they sample is filled (a failed brick samples the preview), a
 * close-up of level 0 does not wait for the preview, picks read level 0, and replacing the image
 * stops the fill.
 */
class FigureFillingPreviewTest {

  private static final int[] DIMS = {96, 96, 48};
  private static final int W = 48;
  private static final int H = 40;
  private static final CacheBudgets BUDGETS = new CacheBudgets(64L << 20, 64L << 20);

  /** Previews of at most 48 a side: 48×48×24, four units a time point. */
  private static final PreviewLimits LIMITS = new PreviewLimits(48, 1L << 30, 16, 0);

  private static final AtomicInteger TITLES = new AtomicInteger();

  private final List<String> logged = new java.util.concurrent.CopyOnWriteArrayList<>();
  private Figure figure;

  @AfterEach
  void close() {
    if (figure != null) {
      figure.close();
    }
  }

  /** One level of two channels of integer blobs, no pyramid. */
  private static InMemoryLevels singleLevel(String title) {
    int n = DIMS[0] * DIMS[1] * DIMS[2];
    float[][] v = new float[2][n];
    java.util.Random r = new java.util.Random(5);
    for (int c = 0; c < 2; c++) {
      double cx = 30 + 36 * r.nextDouble();
      double cy = 30 + 36 * r.nextDouble();
      for (int i = 0; i < n; i++) {
        int x = i % DIMS[0];
        int y = (i / DIMS[0]) % DIMS[1];
        int z = i / (DIMS[0] * DIMS[1]);
        double q = ((x - cx) * (x - cx) + (y - cy) * (y - cy) + (z - 24) * (z - 24)) / 300.0;
        v[c][i] = (float) Math.floor(3000 * Math.exp(-q) + 40 * r.nextDouble());
      }
    }
    return new InMemoryLevels(
        title,
        new int[][] {DIMS},
        new double[][] {{1, 1, 1}},
        2,
        1,
        new float[][][] {v},
        true,
        null);
  }

  private MultiResolutionImage show(MultiResolutionSource source) throws IOException {
    MultiResolutionImage image = MultiResolutionImage.open(source, BUDGETS, LIMITS);
    if (figure == null) {
      figure = new Figure(1, "figure 1", new CpuRenderer(2), W, H, logged::add);
    }
    figure.show(image, FigureState.ImageLink.NONE);
    return image;
  }

  @Test
  void framesAreIncompleteWhileThePreviewFillsAndTheCompleteOneFollows() throws Exception {
    HeldPreviewFill gate = new HeldPreviewFill(singleLevel("filling" + TITLES.incrementAndGet()));
    MultiResolutionImage image = show(gate);
    // The coarsest level fixed: every brick the frame samples is the preview's.
    figure.model().update(s -> s.withView(s.view().withLevel(1).withZoom(0.5)));
    assertTrue(gate.reading.await(30, TimeUnit.SECONDS), "the fill reads behind the open");
    assertFalse(figure.drawComplete(300), "the frame samples the unfilled preview");
    // A frame of the view exists, so the short timeout bounds only the wait for completeness.
    Awaiting.until("a frame of the view is drawn", () -> figure.drawnVersion() >= figure.version());
    figure.setCaptureTimeout(1_000);
    Capture early = figure.screenCap();
    assertFalse(early.complete(), "a capture meanwhile says it is incomplete");
    figure.setCaptureTimeout(Figure.CAPTURE_TIMEOUT_MS);
    gate.permits.release(1_000_000);
    assertTrue(figure.drawComplete(30_000), "drawn again, complete, once the preview filled");
    assertTrue(image.previewFilled());
    Capture done = figure.screenCap();
    assertTrue(done.complete());
    assertArrayEquals(
        EveryBrickLoaded.frame(figure.state(), image, W, H).rgb(), done.frame().rgb());
    assertTrue(
        done.frame().countDifferentFrom(done.frame().pixel(0, 0)) > W * H / 50,
        "the filled frame shows the image");
  }

  @Test
  void aCloseUpOfLevelZeroDoesNotWaitForThePreview() throws Exception {
    HeldPreviewFill gate = new HeldPreviewFill(singleLevel("closeup" + TITLES.incrementAndGet()));
    MultiResolutionImage image = show(gate);
    assertTrue(gate.reading.await(30, TimeUnit.SECONDS));
    figure.model().update(s -> s.withView(s.view().withLevel(0).withZoom(0.9)));
    assertTrue(figure.drawComplete(30_000), "level-0 bricks load while the fill is held");
    assertFalse(image.previewFilled());
    // A pick reads level 0 meanwhile, as the frame draws it.
    PickResult p = figure.pick(W / 2.0, H / 2.0);
    assertTrue(p.inside());
    assertNull(p.failed());
    int[] v = p.voxel();
    float[] want = new float[1];
    gate.read(0, 0, 1, v, new int[] {1, 1, 1}, want);
    assertEquals(want[0], p.raw()[1]);
    gate.permits.release(1_000_000);
  }

  @Test
  void replacingTheImageStopsItsFill() throws Exception {
    String title = "replaced" + TITLES.incrementAndGet();
    HeldPreviewFill gate = new HeldPreviewFill(singleLevel(title));
    show(gate);
    assertTrue(gate.reading.await(30, TimeUnit.SECONDS), "every worker waits in a read");
    HeldPreviewFill next = new HeldPreviewFill(singleLevel("next" + TITLES.incrementAndGet()));
    show(next);
    for (Thread t : Thread.getAllStackTraces().keySet()) {
      if (t.getName().startsWith("leversc-preview-" + title + "-")) {
        t.join(30_000);
        assertFalse(t.isAlive(), t.getName() + " stopped");
      }
    }
    int reads = gate.fillReads.get();
    assertEquals(MultiResolutionImage.FILL_THREADS, reads, "one read each, then the close");
    gate.permits.release(1_000);
    assertEquals(reads, gate.fillReads.get(), "the replaced image's source is not read again");
    next.permits.release(1_000_000);
    assertTrue(figure.drawComplete(30_000), "the image that replaced it fills and completes");
  }

  @Test
  void aFailedBrickWaitsForThePreviewItIsDrawnFrom() throws Exception {
    // Level-0 reads of the bricks fail; the fill's are held; the level-0 sample passes.
    HeldPreviewFill gate =
        new HeldPreviewFill(singleLevel("failed" + TITLES.incrementAndGet())) {
          @Override
          public void read(int level, int time, int channel, int[] min, int[] size, float[] out)
              throws IOException {
            String t = Thread.currentThread().getName();
            if (level == 0
                && !t.startsWith("leversc-preview-")
                && !t.startsWith("leversc-sample-")) {
              throw new IOException("chunk of level 0 cannot be decoded (test)");
            }
            super.read(level, time, channel, min, size, out);
          }
        };
    MultiResolutionImage image = show(gate);
    assertTrue(gate.reading.await(30, TimeUnit.SECONDS));
    figure.model().update(s -> s.withView(s.view().withLevel(0).withZoom(0.9)));
    Scene scene = Scene.of(figure.state(), W, H);
    int coarsest = image.grid().levels() - 1;
    List<BrickKey> fine =
        BrickSelection.select(scene, image.grid(), 10_000).without(coarsest).keys();
    assertFalse(fine.isEmpty(), "the close-up samples level-0 bricks");
    for (BrickKey k : fine) {
      try {
        image.cache().load(k);
      } catch (IOException expected) {
        // every one fails: the frame draws all of them from the preview
      }
      assertTrue(image.cache().hasFailed(k), k + " failed");
    }
    assertFalse(
        BrickPlanner.plan(scene, image).complete(),
        "bricks drawn from a preview not filled there are not a complete frame");
    gate.permits.release(1_000_000);
    assertTrue(image.awaitPreviewFilled(30_000));
    assertTrue(BrickPlanner.plan(scene, image).complete(), "complete once the preview is filled");
  }

  @Test
  void theCoarsestBricksUnderAFinerOneHoldItsRegion() {
    // Level 0 of 100×64×40, level 1 of 50×32×20, level 2 of 25×16×10 (factors 2 and 4).
    BrickGrid grid =
        new BrickGrid(
            new VolumeGeometry(new int[] {100, 64, 40}, new double[] {1, 1, 1}),
            new VolumeGeometry(new int[] {50, 32, 20}, new double[] {2, 2, 2}),
            new VolumeGeometry(new int[] {25, 16, 10}, new double[] {4, 4, 4}));
    assertEquals(
        List.of(new BrickKey(2, 3, 0, 0, 0)),
        BrickPlanner.under(grid, new BrickKey(0, 3, 3, 1, 1), 2));
    // A level-1 brick across a level-2 brick face: x 32…50 of level 1 is 16…25 of level 2.
    assertEquals(
        List.of(new BrickKey(2, 0, 0, 0, 0)),
        BrickPlanner.under(grid, new BrickKey(1, 0, 1, 0, 0), 2));
    BrickGrid odd =
        new BrickGrid(
            new VolumeGeometry(new int[] {96, 40, 40}, new double[] {1, 1, 1}),
            new VolumeGeometry(new int[] {64, 40, 40}, new double[] {1.5, 1, 1}));
    // Level-0 x 32…64 is level-1 x 21.3…42.7: bricks 0 and 1.
    assertEquals(
        List.of(new BrickKey(1, 0, 0, 0, 0), new BrickKey(1, 0, 1, 0, 0)),
        BrickPlanner.under(odd, new BrickKey(0, 0, 1, 0, 0), 1));
  }
}
