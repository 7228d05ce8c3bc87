package org.leversc.fiji.figure;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;
import org.leversc.fiji.Awaiting;
import org.leversc.fiji.params.ClipMode;
import org.leversc.fiji.params.UiElement;
import org.leversc.fiji.render.CpuRenderer;
import org.leversc.fiji.render.Frame;
import org.leversc.fiji.render.RenderLimits;
import org.leversc.fiji.render.Renderer;
import org.leversc.fiji.render.Scene;
import org.leversc.fiji.volume.SampleSpheroid;
import org.leversc.fiji.volume.Volume;

class FigureTest {

  /** The CPU renderer with other limits, and a gate that can hold a frame back. */
  static final class LimitedRenderer implements Renderer {
    final CpuRenderer cpu = new CpuRenderer(2);
    final RenderLimits limits;
    volatile CountDownLatch gate = new CountDownLatch(0);
    volatile boolean failing;
    final java.util.concurrent.atomic.AtomicInteger renders =
        new java.util.concurrent.atomic.AtomicInteger();

    LimitedRenderer(RenderLimits limits) {
      this.limits = limits;
    }

    public String description() {
      return "limited cpu";
    }

    public RenderLimits limits() {
      return limits;
    }

    public Frame render(Scene scene) {
      try {
        gate.await(30, TimeUnit.SECONDS);
      } catch (InterruptedException e) {
        Thread.currentThread().interrupt();
      }
      if (failing) {
        throw new IllegalStateException("the GPU went away");
      }
      renders.incrementAndGet();
      return cpu.render(scene);
    }

    public void close() {
      cpu.close();
    }
  }

  private final List<String> log = new ArrayList<>();
  private Figure figure;

  private Figure open(RenderLimits limits) {
    figure = new Figure(3, "t", new LimitedRenderer(limits), 40, 30, log::add);
    return figure;
  }

  private Figure open() {
    return open(new RenderLimits(4096, 1L << 30, 4096, 16));
  }

  @AfterEach
  void close() {
    if (figure != null) {
      figure.close();
    }
  }

  @Test
  void anEmptyFigureShowsItsBackground() {
    Figure f = open();
    assertNull(f.volume());
    assertEquals(0, f.state().channels());
    f.model().updateView(v -> v.withBgColor(new double[] {1, 0, 0}));
    assertEquals(0, f.capture().countDifferentFrom(0xff0000));
    assertNull(f.pick(10, 10));
  }

  @Test
  void drawCompleteWaitsForTheFrameOfTheLatestChange() throws Exception {
    Figure f = open();
    f.show(new SampleSpheroid(24, 24, 12));
    f.capture();
    assertTrue(f.drawComplete());
    LimitedRenderer r = (LimitedRenderer) rendererOf(f);
    r.gate = new CountDownLatch(1);
    f.model().updateView(v -> v.withZoom(0.3));
    assertFalse(f.drawComplete(), "not drawn yet");
    r.gate.countDown();
    Awaiting.until("the frame of the latest change is drawn", f::drawComplete);
  }

  @Test
  void changesAreDrawnOnlyWhenAskedForEvenRightAfterAPoll() throws Exception {
    Figure f = open();
    f.show(new SampleSpheroid(24, 24, 12));
    LimitedRenderer r = (LimitedRenderer) rendererOf(f);
    f.model().updateView(v -> v.withZoom(0.1));
    assertTrue(f.drawComplete(20_000));
    assertEquals(1, r.renders.get(), "the poll drew the frame");
    f.model().updateView(v -> v.withZoom(0.2));
    f.model().updateView(v -> v.withZoom(0.3));
    // A frame queued by the changes would be drawn before the capture's turn.
    f.capture(16, 16);
    assertEquals(2, r.renders.get(), "only the capture was drawn");
    assertTrue(f.drawComplete(20_000));
    assertEquals(3, r.renders.get(), "the view's frame once asked for");
  }

  @Test
  void windowsGetEveryFrameCoarseOnesWhileDraggingWhichDoNotCountAsDrawn() throws Exception {
    Figure f = open();
    f.show(new SampleSpheroid(24, 24, 12));
    java.util.concurrent.BlockingQueue<Object[]> frames =
        new java.util.concurrent.LinkedBlockingQueue<>();
    f.addFrameListener(
        (frame, version, preview) -> frames.add(new Object[] {frame, version, preview}));
    f.requestDraw();
    Object[] full = frames.poll(20, TimeUnit.SECONDS);
    assertEquals(40, ((Frame) full[0]).width());
    assertEquals(false, full[2]);
    assertEquals(f.version(), full[1]);
    // Dragging: half-size previews, not the finished frame.
    f.setPreviewScale(0.5);
    f.model().updateView(v -> v.withZoom(0.2));
    f.requestDraw();
    Object[] coarse = frames.poll(20, TimeUnit.SECONDS);
    assertEquals(20, ((Frame) coarse[0]).width());
    assertEquals(15, ((Frame) coarse[0]).height());
    assertEquals(true, coarse[2]);
    // A poller still gets the full frame, and the window sees it too.
    assertTrue(f.drawComplete(20_000));
    Object[] polled = frames.poll(20, TimeUnit.SECONDS);
    assertEquals(false, polled[2]);
    assertEquals(40, ((Frame) polled[0]).width());
    // Resting: back to full frames; the one drawn already is handed over again on request.
    f.setPreviewScale(1);
    f.requestRedisplay();
    Object[] again = frames.poll(20, TimeUnit.SECONDS);
    assertSame(polled[0], again[0]);
    assertThrows(IllegalArgumentException.class, () -> f.setPreviewScale(0));
  }

  @Test
  void aFailedDrawIsToldToTheWindowAndTheLastFrameStays() throws Exception {
    Figure f = open();
    f.show(new SampleSpheroid(24, 24, 12));
    Frame good = f.capture();
    java.util.concurrent.BlockingQueue<RuntimeException> failures =
        new java.util.concurrent.LinkedBlockingQueue<>();
    f.addFrameListener(
        new FrameListener() {
          public void frameDrawn(Frame frame, long version, boolean preview) {}

          public void drawFailed(RuntimeException e) {
            failures.add(e);
          }
        });
    LimitedRenderer r = (LimitedRenderer) rendererOf(f);
    r.failing = true;
    f.model().updateView(v -> v.withZoom(0.2));
    f.requestDraw();
    RuntimeException e = failures.poll(20, TimeUnit.SECONDS);
    assertEquals("the GPU went away", e.getMessage());
    assertTrue(
        log.stream().anyMatch(m -> m.contains("drawing failed: the GPU went away")), "" + log);
    assertFalse(f.drawComplete(), "the change is not drawn");
    r.failing = false;
    assertTrue(f.drawComplete(20_000), "drawn once the renderer works again");
    assertTrue(f.capture().difference(good)[0] > 0, "and it shows the change");
  }

  @Test
  void drawCompleteCanWaitBrieflyForTheOutstandingFrame() throws Exception {
    Figure f = open();
    f.show(new SampleSpheroid(24, 24, 12));
    LimitedRenderer r = (LimitedRenderer) rendererOf(f);
    r.gate = new CountDownLatch(1);
    f.model().updateView(v -> v.withZoom(0.2));
    long t0 = System.nanoTime();
    assertFalse(f.drawComplete(80), "held back by the gate");
    assertTrue((System.nanoTime() - t0) / 1e6 >= 70, "waited before answering false");
    // The gate opens only once the poll below is waiting, so it answers a frame drawn mid-wait.
    Thread poller = Thread.currentThread();
    Thread opener =
        new Thread(
            () -> {
              Awaiting.until(
                  "the poll waits for the frame",
                  () -> poller.getState() == Thread.State.TIMED_WAITING);
              r.gate.countDown();
            });
    opener.start();
    assertTrue(f.drawComplete(20_000), "answers true as soon as the frame is drawn");
    opener.join();
  }

  private static Renderer rendererOf(Figure f) throws Exception {
    var field = Figure.class.getDeclaredField("renderer");
    field.setAccessible(true);
    return (Renderer) field.get(f);
  }

  @Test
  void captureReflectsEveryAcceptedChangeAndCapturesAtOtherSizes() {
    Figure f = open();
    f.show(new SampleSpheroid(24, 24, 12));
    Frame a = f.capture();
    f.model().updateView(v -> v.withBgColor(new double[] {0, 1, 0}));
    Frame b = f.capture();
    assertEquals(0x000000, a.pixel(0, 0));
    assertEquals(0x00ff00, b.pixel(0, 0));
    Frame big = f.capture(64, 20);
    assertEquals(64, big.width());
    assertEquals(20, big.height());
    assertThrows(IllegalArgumentException.class, () -> f.capture(0, 5));
    assertThrows(IllegalArgumentException.class, () -> f.capture(5, 9000));
  }

  @Test
  void aNewImageKeepsTheViewAndUiAndResetsChannels() {
    Figure f = open();
    f.show(new SampleSpheroid(24, 24, 12));
    f.model().updateView(v -> v.withZoom(0.4).withClipMode(ClipMode.SLICE));
    f.model().update(s -> s.withChannel(0, s.render().get(0).withAlpha(0.1)));
    f.model().update(s -> s.withUi(s.ui().withShown(UiElement.SIDEBAR, false)));
    f.show(new SampleSpheroid(30, 30, 10));
    assertEquals(0.4, f.state().view().zoom());
    assertEquals(ClipMode.SLICE, f.state().view().clipMode());
    assertArrayEquals(new double[] {14.5, 14.5, 4.5}, f.state().view().planeCenter());
    assertEquals(1, f.state().render().get(0).alpha());
    assertFalse(f.state().ui().isShown(UiElement.SIDEBAR));
  }

  @Test
  void refusedImagesLeaveTheShownOneInPlace() {
    Figure f = open(new RenderLimits(4096, 1L << 30, 4096, 1));
    byte[] one = new byte[8];
    Volume shown =
        f.show(
            org.leversc.fiji.volume.RawUint8Source.ofChannels(
                new int[] {2, 2, 2}, new double[] {1, 1, 1}, List.of("a"), List.of(one)));
    var e = assertThrows(IllegalArgumentException.class, () -> f.show(new SampleSpheroid(8, 8, 8)));
    assertTrue(e.getMessage().contains("at most 1"), e.getMessage());
    assertSame(shown, f.volume());
  }

  @Test
  void oversizedImagesAreDownsampledSaidSoAndPickedInTheOriginalGrid() {
    Figure f = open(new RenderLimits(16, 1L << 30, 4096, 16));
    Volume v = f.show(new SampleSpheroid(48, 40, 20));
    assertTrue(v.isDownsampled());
    assertEquals(16, v.sizeX());
    assertTrue(log.stream().anyMatch(m -> m.contains("Downsampled from 48×40×20")), log.toString());
    f.model().updateView(w -> w.withZoom(0.5).withPlaneCenter(new double[] {30, 10, 5}));
    // The centre of the 40×30 view looks through the volume centre (23.5, 19.5) and meets the
    // plane at its depth, z = 5: coordinates of the 48×40×20 grid, not of the stored 16×13×6.
    PickResult p = f.pick(19.5, 14.5);
    assertNotNull(p);
    assertArrayEquals(new double[] {23.5, 19.5, 5}, p.position(), 1e-9);
    assertArrayEquals(new int[] {24, 20, 5}, p.voxel());
    assertEquals(2, p.values().length);
  }

  @Test
  void aClosedFigureRefusesCaptures() {
    Figure f = open();
    f.close();
    assertThrows(IllegalStateException.class, f::capture);
    figure = null;
  }
}
