package org.leversc.fiji.figure;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.concurrent.BlockingQueue;
import java.util.concurrent.LinkedBlockingQueue;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;
import org.leversc.fiji.render.CpuRenderer;
import org.leversc.fiji.render.Frame;
import org.leversc.fiji.render.RenderLimits;
import org.leversc.fiji.render.Renderer;
import org.leversc.fiji.render.Scene;
import org.leversc.fiji.render.TestScenes;
import org.leversc.fiji.volume.SampleSpheroid;

/** After drawing a frame, an idle render thread hints the renderer at the next time point. */
class RenderQueuePrefetchTest {

  /** The CPU renderer, recording the scenes it is told to prefetch. */
  private static final class Recording implements Renderer {
    final CpuRenderer cpu = new CpuRenderer(2);
    final BlockingQueue<Scene> prefetched = new LinkedBlockingQueue<>();

    public String description() {
      return "recording cpu";
    }

    public RenderLimits limits() {
      return cpu.limits();
    }

    public Frame render(Scene scene) {
      return cpu.render(scene);
    }

    @Override
    public void prefetch(Scene scene) {
      prefetched.add(scene);
    }

    public void close() {
      cpu.close();
    }
  }

  @Test
  void theNextTimePointWrappingIsPrefetchedAfterEachFrame() throws Exception {
    Recording r = new Recording();
    try (Figure f = new Figure(7, "prefetch", r, 40, 30, m -> {})) {
      f.show(
          TestScenes.function(
              12, 10, 6, 1, 4, new double[] {1, 1, 1}, (t, c, x, y, z) -> x + 3 * t));
      for (int t : new int[] {0, 2, 3}) {
        int at = t;
        f.model().update(s -> s.withView(s.view().withTime(at)));
        assertTrue(f.drawComplete(20_000), "time " + t + " drawn");
        Scene next = r.prefetched.poll(20, TimeUnit.SECONDS);
        assertNotNull(next, "a prefetch after time " + t);
        assertEquals((t + 1) % 4, next.view().time(), "after time " + t);
        assertEquals(40, next.width());
        assertEquals(f.volume(), next.volume());
        while (r.prefetched.poll(200, TimeUnit.MILLISECONDS) != null) {
          // frames drawn before this time was set may have hinted too
        }
      }
    }
  }

  @Test
  void aSingleTimePointPrefetchesNothing() throws Exception {
    Recording r = new Recording();
    try (Figure f = new Figure(7, "still", r, 40, 30, m -> {})) {
      f.show(new SampleSpheroid(12, 10, 6));
      assertTrue(f.drawComplete(20_000));
      f.model().update(s -> s.withView(s.view().withZoom(0.5)));
      assertTrue(f.drawComplete(20_000));
      assertNull(r.prefetched.poll(300, TimeUnit.MILLISECONDS));
    }
  }
}
