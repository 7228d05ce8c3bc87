package org.leversc.fiji.figure;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicInteger;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;
import org.leversc.fiji.render.CpuRenderer;
import org.leversc.fiji.render.Frame;
import org.leversc.fiji.render.FrameControl;
import org.leversc.fiji.render.RenderCancelledException;
import org.leversc.fiji.render.RenderLimits;
import org.leversc.fiji.render.Renderer;
import org.leversc.fiji.render.Scene;
import org.leversc.fiji.volume.SampleSpheroid;

/** SPEC §8: work nobody will look at is not done, and work nobody waits for any more stops. */
class FigureCancellationTest {

  /** The CPU renderer, counting the frames it draws (by size) and those that were stopped. */
  static final class CountingRenderer implements Renderer {
    final CpuRenderer cpu = new CpuRenderer(2);
    final List<String> drawn = new CopyOnWriteArrayList<>();
    final AtomicInteger stopped = new AtomicInteger();
    volatile CountDownLatch started = new CountDownLatch(1);

    public String description() {
      return "counting cpu";
    }

    public RenderLimits limits() {
      return cpu.limits();
    }

    public Frame render(Scene scene) {
      return render(scene, FrameControl.NEVER);
    }

    public Frame render(Scene scene, FrameControl control) {
      started.countDown();
      try {
        Frame f = cpu.render(scene, control);
        drawn.add(scene.width() + "x" + scene.height());
        return f;
      } catch (RenderCancelledException e) {
        stopped.incrementAndGet();
        throw e;
      }
    }

    public void close() {
      cpu.close();
    }
  }

  private Figure figure;

  @AfterEach
  void close() {
    if (figure != null) {
      figure.close();
    }
  }

  private CountingRenderer open(int w, int h, SampleSpheroid image) {
    CountingRenderer r = new CountingRenderer();
    figure = new Figure(5, "t", r, w, h, m -> {});
    figure.show(image);
    return r;
  }

  @Test
  void aParameterChangeDrawsNothingAndASizedCaptureDrawsOnlyItself() {
    CountingRenderer r = open(40, 30, new SampleSpheroid(24, 24, 12));
    assertTrue(figure.drawComplete(20_000));
    assertEquals(List.of("40x30"), r.drawn, "the poll drew the view's frame");
    figure.model().updateView(v -> v.withZoom(0.2));
    figure.model().update(s -> s.withChannel(0, s.render().get(0).withAlpha(0.4)));
    assertEquals(64, figure.screenCap(64, 48).frame().width());
    // A view frame queued by the changes would be drawn before the next capture's turn.
    assertEquals(50, figure.screenCap(50, 20).frame().width());
    assertEquals(List.of("40x30", "64x48", "50x20"), r.drawn, "each capture drew itself only");
    assertTrue(figure.drawComplete(20_000), "the view is drawn once asked for");
    assertEquals(List.of("40x30", "64x48", "50x20", "40x30"), r.drawn);
  }

  @Test
  void aViewFrameThatANewerChangeSupersedesStopsAndTheNewerOneIsDrawn() throws Exception {
    CountingRenderer r = open(640, 480, new SampleSpheroid(96, 96, 48));
    r.started = new CountDownLatch(1);
    figure.drawComplete(); // starts the frame of the current view
    assertTrue(r.started.await(20, TimeUnit.SECONDS));
    figure.model().updateView(v -> v.withZoom(0.5));
    assertTrue(figure.drawComplete(60_000), "the newer change is drawn");
    assertEquals(1, r.stopped.get(), "the superseded frame stopped: " + r.drawn);
    assertEquals(List.of("640x480"), r.drawn, "one frame drawn to its end, the newer one");
  }

  @Test
  void afterAbandonedLargeCapturesTheNextCaptureTakesAboutItsUsualTime() throws Exception {
    CountingRenderer r = open(40, 30, new SampleSpheroid(96, 96, 48));
    double[] t =
        AbandonedCaptures.measureTrials(figure, 4, 4, 1024, 240, 180, "CPU, 1024² after 240×180");
    assertTrue(
        AbandonedCaptures.aboutUsual(t), "usual " + t[0] + " ms, after abandoned captures " + t[1]);
    assertTrue(r.stopped.get() >= 1, "the capture being drawn stopped");
    assertEquals(0, figure.capturesQueued());
  }

  @Test
  void aCaptureThatWouldTakeTooLongIsRefusedNamingTheLimitAndASizeThatFits() throws Exception {
    CountingRenderer r = open(320, 240, new SampleSpheroid(96, 96, 48));
    // A limit far above what the small capture below takes on a slow machine, far below what the
    // large ones would.
    figure.setCaptureRenderLimit(1_000);
    figure.model().updateView(v -> v.withSampleRate(4));
    // Refused early on while it is drawn: on course to take far longer than the limit.
    long t0 = System.nanoTime();
    CaptureTooCostlyException e =
        org.junit.jupiter.api.Assertions.assertThrows(
            CaptureTooCostlyException.class, () -> figure.screenCap(2048, 2048));
    double ms = (System.nanoTime() - t0) / 1e6;
    assertTrue(e.getMessage().contains("more than the 1.0 s a capture may take"), e.getMessage());
    assertTrue(e.getMessage().contains("ask for at most about"), e.getMessage());
    assertTrue(ms < 5_000, "refused within a few times the limit, in " + ms + " ms");
    assertEquals(1, r.stopped.get(), "the capture stopped part way");
    // Once a frame of the view is measured, refused before anything is drawn.
    assertTrue(figure.drawComplete(60_000));
    int drawn = r.drawn.size();
    t0 = System.nanoTime();
    e =
        org.junit.jupiter.api.Assertions.assertThrows(
            CaptureTooCostlyException.class, () -> figure.screenCap(8192, 8192));
    assertTrue(e.getMessage().contains("predicted from the view's frame"), e.getMessage());
    // Drawn, it would stop at its 1 s limit: the frame counts below hold "nothing drawn", the
    // time only that nothing waited.
    assertTrue((System.nanoTime() - t0) / 1e6 < 2_000, "refused at once");
    assertEquals(drawn, r.drawn.size(), "nothing drawn for it");
    assertEquals(1, r.stopped.get());
    // A capture within the limit is drawn as usual. Its projection, made after a sixtieth of the
    // limit (17 ms here), is thrown far off by a stall of a busy machine at its start, which the
    // next try does not meet again; a limit that refused such captures would refuse every try.
    Frame small = null;
    for (int i = 0; i < 3 && small == null; i++) {
      try {
        small = figure.screenCap(64, 64).frame();
      } catch (CaptureTooCostlyException stalled) {
        assertTrue(stalled.getMessage().contains("projected after"), stalled.getMessage());
      }
    }
    assertNotNull(small, "a 64×64 capture within the limit is drawn");
    assertEquals(64, small.width());
  }
}
