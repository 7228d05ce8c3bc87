package org.leversc.fiji.render.gl;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.concurrent.atomic.AtomicInteger;
import org.junit.jupiter.api.Test;
import org.leversc.fiji.figure.AbandonedCaptures;
import org.leversc.fiji.figure.Figure;
import org.leversc.fiji.render.Frame;
import org.leversc.fiji.render.RenderCancelledException;
import org.leversc.fiji.render.Scene;
import org.leversc.fiji.render.TestScenes;
import org.leversc.fiji.volume.SampleSpheroid;

/** Large GL frames are drawn in tiles, can stop between them, and are the same pixels. */
class GlTiledFramesTest extends GlTestBase {

  @Test
  void aTiledFrameIsTheSameAsOneDrawAndStopsBetweenTiles() {
    Scene s = TestScenes.scene(TestScenes.spheroid(8), 90, 70);
    s = s.withView(TestScenes.rotated(s.view(), 0, 1, 0, 25));
    Frame whole = gl.render(s);
    gl.setTileSide(16);
    try {
      AtomicInteger asked = new AtomicInteger();
      Frame tiled = gl.render(s, done -> asked.incrementAndGet() < 0);
      assertArrayEquals(whole.rgb(), tiled.rgb(), "tiles draw the same pixels as one draw");
      assertEquals(6 * 5 - 1, asked.get(), "asked between each two of the 6×5 tiles");
      Scene one = s;
      RenderCancelledException e =
          assertThrows(RenderCancelledException.class, () -> gl.render(one, done -> done > 0.2));
      assertTrue(e.done() > 0.2 && e.done() < 0.4, "stopped after the tile that passed 20 %");
      assertArrayEquals(whole.rgb(), gl.render(s).rgb(), "the next frame is whole again");
    } finally {
      gl.setTileSide(GlRenderer.TILE_SIDE);
    }
  }

  @Test
  void afterAbandonedLargeCapturesTheNextCaptureTakesAboutItsUsualTime() throws Exception {
    GlRenderer own = GlTestSupport.open();
    own.setTileSide(16);
    try (Figure f = new Figure(9, "gl", own, 40, 30, m -> {})) {
      f.show(new SampleSpheroid(64, 64, 32));
      f.model().updateView(v -> v.withSampleRate(40).withZoom(0.4)); // costly small frames
      double[] t = AbandonedCaptures.measureTrials(f, 4, 4, 96, 24, 24, "GL, 96² after 24²");
      assertTrue(
          AbandonedCaptures.aboutUsual(t),
          "usual " + t[0] + " ms, after abandoned captures " + t[1]);
      assertEquals(0, AbandonedCaptures.capturesQueued(f));
    }
  }

  @Test
  void aGlFigureDrawsBudgetedPreviewsAndThenTheFullFrame() throws Exception {
    GlRenderer own = GlTestSupport.open();
    try (Figure f = new Figure(10, "gl", own, 96, 72, m -> System.err.println(m))) {
      f.show(new SampleSpheroid(48, 48, 24));
      java.util.concurrent.BlockingQueue<Object[]> frames =
          new java.util.concurrent.LinkedBlockingQueue<>();
      f.addFrameListener((fr, version, preview) -> frames.add(new Object[] {fr, version, preview}));
      for (int i = 0; i < 3; i++) {
        double z = 0.1 * i;
        f.model().updateView(v -> v.withZoom(z));
        long v = f.version();
        f.preview();
        f.requestDraw();
        Object[] got;
        do {
          got = frames.poll(20, java.util.concurrent.TimeUnit.SECONDS);
          assertTrue(got != null, "preview " + i + " came");
        } while (!((Boolean) got[2] && (Long) got[1] >= v));
      }
      f.endPreview();
      Object[] got;
      do {
        got = frames.poll(20, java.util.concurrent.TimeUnit.SECONDS);
        assertTrue(got != null, "the full frame came");
      } while ((Boolean) got[2]);
      assertEquals(96, ((Frame) got[0]).width());
    }
  }
}
