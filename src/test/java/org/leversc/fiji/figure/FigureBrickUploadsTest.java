package org.leversc.fiji.figure;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;

import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;
import org.leversc.fiji.params.FigureState;
import org.leversc.fiji.render.Frame;
import org.leversc.fiji.render.FrameControl;
import org.leversc.fiji.render.RenderLimits;
import org.leversc.fiji.render.Renderer;
import org.leversc.fiji.render.Scene;
import org.leversc.fiji.render.gl.GlRenderer;
import org.leversc.fiji.render.gl.GlUnavailableException;
import org.leversc.fiji.volume.multires.Brick;
import org.leversc.fiji.volume.multires.BrickGrid;
import org.leversc.fiji.volume.multires.CacheBudgets;
import org.leversc.fiji.volume.multires.InMemoryLevels;
import org.leversc.fiji.volume.multires.MultiResolutionImage;

/**
 * A GL figure whose view needs more bricks than one frame may upload: it draws frame after frame,
 * none over the upload budget, until the view is complete, with every brick uploaded once.
 */
class FigureBrickUploadsTest {

  private static final int[] DIMS = {128, 128, 64};
  private static final int W = 48;
  private static final int H = 40;
  private static final int PER_FRAME = 3;

  private Figure figure;

  @AfterEach
  void close() {
    if (figure != null) {
      figure.close();
    }
  }

  private static GlRenderer gl() {
    try {
      return new GlRenderer();
    } catch (GlUnavailableException e) {
      if (Boolean.getBoolean("leversc.requireGL")) {
        fail("GL required but unavailable: " + e.getMessage(), e);
      }
      Assumptions.abort("no GL here: " + e.getMessage());
      return null;
    }
  }

  private static InMemoryLevels pyramid() {
    int n = DIMS[0] * DIMS[1] * DIMS[2];
    float[][] level0 = new float[1][n];
    for (int i = 0; i < n; i++) {
      int x = i % DIMS[0];
      int y = (i / DIMS[0]) % DIMS[1];
      int z = i / (DIMS[0] * DIMS[1]);
      double q = ((x - 60) * (x - 60) + (y - 68) * (y - 68) + 4 * (z - 32) * (z - 32)) / 1200.0;
      level0[0][i] = (float) Math.floor(2000 * Math.exp(-q) + 10 * ((x * 7 + y * 3 + z) % 5));
    }
    return InMemoryLevels.pyramid(
        "blob", DIMS, new double[] {1, 1, 2}, 1, 1, level0, 3, true, null);
  }

  /**
   * The GL renderer, noting its brick counts as each frame it draws ends, on the render thread:
   * frame listeners hear only the frames handed out, and may read the counts of a later frame.
   */
  private static final class Counting implements Renderer {
    final GlRenderer gl;
    final List<int[]> perFrame = new CopyOnWriteArrayList<>();

    Counting(GlRenderer gl) {
      this.gl = gl;
    }

    @Override
    public String description() {
      return gl.description();
    }

    @Override
    public RenderLimits limits() {
      return gl.limits();
    }

    @Override
    public Frame render(Scene scene) {
      try {
        return gl.render(scene);
      } finally {
        perFrame.add(gl.brickCounts());
      }
    }

    @Override
    public Frame render(Scene scene, FrameControl control) {
      try {
        return gl.render(scene, control);
      } finally {
        perFrame.add(gl.brickCounts());
      }
    }

    @Override
    public void prefetch(Scene scene) {
      gl.prefetch(scene);
    }

    @Override
    public void close() {
      gl.close();
    }
  }

  @Test
  void aViewNeedingMoreUploadsThanOneFrameAllowsCompletesOverSeveralFrames() throws Exception {
    GlRenderer gl = gl();
    MultiResolutionImage image =
        MultiResolutionImage.open(
            pyramid(), new CacheBudgets(64L << 20, 64L << 20, PER_FRAME * BrickGrid.brickBytes(1)));
    Counting counting = new Counting(gl);
    List<int[]> perFrame = counting.perFrame;
    figure = new Figure(1, "figure 1", counting, W, H, msg -> {});
    figure.show(image, FigureState.ImageLink.NONE);
    figure.model().update(s -> s.withView(s.view().withLevel(0).withZoom(0.3)));
    Capture cap = figure.screenCap();
    assertTrue(cap.complete(), "complete once every brick is up");

    // What the complete frame needs: every selected brick finer than the in-core level.
    List<Brick> bricks = EveryBrickLoaded.bricks(figure.state(), image, W, H);
    long withData = bricks.stream().filter(b -> !b.empty()).count();
    assertTrue(withData > 2 * PER_FRAME, withData + " bricks with data");
    int[] last = gl.brickCounts();
    assertEquals(withData, last[1], "each brick uploaded once, none lost");
    int uploading = 0;
    for (int[] c : perFrame) {
      assertTrue(c[2] <= PER_FRAME, c[2] + " bricks uploaded in one frame");
      uploading += c[2] > 0 ? 1 : 0;
    }
    assertTrue(uploading >= (withData + PER_FRAME - 1) / PER_FRAME, uploading + " frames");

    Frame ref = EveryBrickLoaded.frame(figure.state(), image, W, H);
    double[] d = cap.frame().difference(ref);
    assertTrue(d[0] <= 0.35 && d[1] <= 1, String.format("mean %.3f, p99 %.0f", d[0], d[1]));
  }
}
