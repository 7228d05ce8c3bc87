package org.leversc.fiji.render.gl;

import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import org.leversc.fiji.params.FigureState;
import org.leversc.fiji.render.Frame;
import org.leversc.fiji.render.Scene;
import org.leversc.fiji.render.TestScenes;
import org.leversc.fiji.volume.multires.CacheBudgets;
import org.leversc.fiji.volume.multires.HeldPreviewFill;
import org.leversc.fiji.volume.multires.InMemoryLevels;
import org.leversc.fiji.volume.multires.MultiResolutionImage;
import org.leversc.fiji.volume.multires.PreviewLimits;

/**
 * A preview filled in the background after GL drew it: the next GL frame draws the filled arrays
 * (they are uploaded again), within the CPU reference's tolerance.
 */
class GlFillingPreviewTest extends GlTestBase {

  private static final int[] DIMS = {96, 80, 64};

  private static InMemoryLevels singleLevel() {
    int n = DIMS[0] * DIMS[1] * DIMS[2];
    float[][] v = new float[2][n];
    for (int c = 0; c < 2; c++) {
      for (int i = 0; i < n; i++) {
        int x = i % DIMS[0];
        int y = (i / DIMS[0]) % DIMS[1];
        int z = i / (DIMS[0] * DIMS[1]);
        double cx = c == 0 ? 35 : 60;
        double q = ((x - cx) * (x - cx) + (y - 40) * (y - 40) + (z - 30) * (z - 30)) / 250.0;
        v[c][i] = (float) Math.floor(2000 * Math.exp(-q) + 10 * ((x * 7 + y * 3 + z) % 5));
      }
    }
    return new InMemoryLevels(
        "gl-fill",
        new int[][] {DIMS},
        new double[][] {{1, 1, 1}},
        2,
        1,
        new float[][][] {v},
        true,
        null);
  }

  @Test
  void aPreviewFilledAfterItWasDrawnIsDrawnFilled() throws Exception {
    HeldPreviewFill held = new HeldPreviewFill(singleLevel());
    try (MultiResolutionImage image =
        MultiResolutionImage.open(
            held, new CacheBudgets(64L << 20, 64L << 20), new PreviewLimits(48, 1L << 30, 16, 0))) {
      FigureState s = FigureState.of(image.volume());
      Scene scene = Scene.of(s, 80, 64);
      scene = scene.withView(TestScenes.rotated(scene.view(), 1, 0.5, 0.2, 30).withZoom(0.3));
      Frame unfilled = gl.render(scene); // uploads the preview before any of it is read
      held.permits.release(1_000_000);
      assertTrue(image.awaitPreviewFilled(30_000));
      Frame ref = cpu.render(scene);
      Frame out = gl.render(scene);
      double[] d = out.difference(ref);
      assertTrue(
          ref.countDifferentFrom(ref.pixel(0, 0)) > ref.rgb().length / 20, "the image shows");
      assertFalse(within(unfilled, ref), "the first GL frame had nothing to draw");
      assertTrue(
          within(out, ref), String.format("mean %.3f, p99 %.0f, max %.0f", d[0], d[1], d[2]));
    }
  }
}
