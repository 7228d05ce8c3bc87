package org.leversc.fiji.figure;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTimeoutPreemptively;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CancellationException;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.concurrent.atomic.AtomicInteger;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;
import org.leversc.fiji.Awaiting;
import org.leversc.fiji.render.CpuRenderer;
import org.leversc.fiji.render.Frame;
import org.leversc.fiji.render.RenderLimits;
import org.leversc.fiji.render.Renderer;
import org.leversc.fiji.render.Scene;
import org.leversc.fiji.volume.SampleSpheroid;

/** Listeners, captures and the render thread under concurrent use. */
class FigureConcurrencyTest {

  /** The CPU renderer, held at a gate, counting what it draws by frame width. */
  static final class GatedRenderer implements Renderer {
    final CpuRenderer cpu = new CpuRenderer(1);
    volatile CountDownLatch gate = new CountDownLatch(0);
    final List<Integer> widths = java.util.Collections.synchronizedList(new ArrayList<>());
    final AtomicInteger started = new AtomicInteger();
    volatile int drawing; // the width of the frame being drawn (or last drawn)

    public String description() {
      return "gated cpu";
    }

    public RenderLimits limits() {
      return new RenderLimits(4096, 1L << 30, 4096, 16);
    }

    public Frame render(Scene scene) {
      drawing = scene.width();
      started.incrementAndGet();
      try {
        gate.await(30, TimeUnit.SECONDS);
      } catch (InterruptedException e) {
        Thread.currentThread().interrupt();
      }
      widths.add(scene.width());
      return cpu.render(scene);
    }

    public void close() {
      cpu.close();
    }
  }

  private final GatedRenderer renderer = new GatedRenderer();
  private final Figure figure = new Figure(4, "t", renderer, 24, 18, m -> {});
  private final ExecutorService pool = Executors.newCachedThreadPool();

  @AfterEach
  void close() {
    renderer.gate.countDown();
    pool.shutdownNow();
    figure.close();
  }

  private void awaitStarted(int n) {
    Awaiting.until(n + " renders started", () -> renderer.started.get() >= n);
  }

  /** Until {@code n} callers wait in the figure's captures. */
  private void awaitWaiting(int n) {
    Awaiting.until(n + " callers wait for captures", () -> figure.callersWaiting() >= n);
  }

  @Test
  void aListenerThatCapturesSynchronouslyDoesNotDeadlock() {
    List<Frame> heard = new ArrayList<>();
    figure.model().addListener((before, now, changes) -> heard.add(figure.capture()));
    figure.addFrameListener(
        (frame, version, preview) -> {
          if (frame.width() == 24) {
            figure.capture(8, 6); // on the render thread itself
          }
        });
    assertTimeoutPreemptively(
        Duration.ofSeconds(60),
        () -> {
          figure.show(new SampleSpheroid(20, 20, 10));
          figure.model().updateView(v -> v.withZoom(0.2));
        });
    assertEquals(2, heard.size());
    assertEquals(24, heard.get(1).width());
  }

  @Test
  void waitingCapturesAreBoundedAndTheNextIsRefusedAtOnce() throws Exception {
    figure.show(new SampleSpheroid(12, 12, 6));
    renderer.gate = new CountDownLatch(1);
    List<Future<Frame>> waiting = new ArrayList<>();
    for (int i = 0; i < Figure.MAX_QUEUED_CAPTURES; i++) {
      int w = 30 + i;
      waiting.add(pool.submit(() -> figure.capture(w, 30)));
    }
    Awaiting.until(
        "the captures are queued", () -> figure.capturesQueued() == Figure.MAX_QUEUED_CAPTURES);
    long t0 = System.nanoTime();
    FigureBusyException busy =
        assertThrows(FigureBusyException.class, () -> figure.capture(60, 30));
    // At once: a full queue waits a second for a place; queued, it would wait its turn (up to
    // 120 s, and the gate holds the renderer).
    assertTrue(System.nanoTime() - t0 < 10_000_000_000L, "refused at once");
    assertTrue(busy.getMessage().contains("captures waiting"), busy.getMessage());
    awaitStarted(1);
    int drawing = renderer.drawing; // a capture being drawn takes no one else
    int same = drawing == 31 ? 32 : 31;
    Future<Frame> joined = pool.submit(() -> figure.capture(same, 30)); // identical: joins
    awaitWaiting(Figure.MAX_QUEUED_CAPTURES + 1); // joined before the renderer moves on
    renderer.gate.countDown();
    assertEquals(same, joined.get(30, TimeUnit.SECONDS).width());
    for (Future<Frame> f : waiting) {
      assertEquals(30, f.get(30, TimeUnit.SECONDS).height());
    }
  }

  @Test
  void aCaptureFindingTheQueueFullOfClientsAboutToLeaveGetsTheirPlace() throws Exception {
    figure.show(new SampleSpheroid(12, 12, 6));
    renderer.gate = new CountDownLatch(1);
    AtomicBoolean gone = new AtomicBoolean();
    List<Future<Capture>> leaving = new ArrayList<>();
    for (int i = 0; i < Figure.MAX_QUEUED_CAPTURES; i++) {
      int w = 30 + i;
      leaving.add(pool.submit(() -> figure.screenCap(w, 30, () -> !gone.get())));
    }
    Awaiting.until(
        "the captures are queued", () -> figure.capturesQueued() == Figure.MAX_QUEUED_CAPTURES);
    awaitStarted(1);
    Future<Capture> next = pool.submit(() -> figure.screenCap(60, 30));
    awaitWaiting(Figure.MAX_QUEUED_CAPTURES + 1); // the next one waits for a place
    // The clients leave a while later, as a busy machine may hold their waiters' polls back: the
    // waiting capture is not refused meanwhile.
    Thread.sleep(400);
    gone.set(true);
    renderer.gate.countDown();
    assertEquals(60, next.get(30, TimeUnit.SECONDS).frame().width());
    int cancelled = 0; // the one being drawn may finish before its client is asked again
    for (Future<Capture> f : leaving) {
      try {
        f.get(30, TimeUnit.SECONDS);
      } catch (ExecutionException e) {
        assertTrue(e.getCause() instanceof CancellationException, "" + e);
        cancelled++;
      }
    }
    assertTrue(cancelled >= Figure.MAX_QUEUED_CAPTURES - 1, cancelled + " cancelled");
  }

  @Test
  void identicalCapturesShareOneRenderingAndEachGetsItsOwnFrame() throws Exception {
    figure.show(new SampleSpheroid(12, 12, 6));
    renderer.gate = new CountDownLatch(1);
    Future<Frame> first = pool.submit(() -> figure.capture(30, 20));
    awaitStarted(1);
    List<Future<Frame>> same = new ArrayList<>();
    for (int i = 0; i < 5; i++) {
      same.add(pool.submit(() -> figure.capture(40, 20)));
    }
    awaitWaiting(1 + same.size()); // all joined the waiting capture
    renderer.gate.countDown();
    first.get(30, TimeUnit.SECONDS);
    List<int[]> arrays = new ArrayList<>();
    for (Future<Frame> f : same) {
      arrays.add(f.get(30, TimeUnit.SECONDS).rgb());
    }
    assertEquals(1, renderer.widths.stream().filter(w -> w == 40).count(), "drawn once");
    for (int i = 1; i < arrays.size(); i++) {
      assertTrue(arrays.get(i) != arrays.get(0), "each caller owns its pixels");
      assertTrue(java.util.Arrays.equals(arrays.get(i), arrays.get(0)));
    }
  }

  @Test
  void aCaptureWhoseCallerStoppedWaitingIsNeverDrawn() throws Exception {
    figure.show(new SampleSpheroid(12, 12, 6));
    renderer.gate = new CountDownLatch(1);
    Future<Frame> first = pool.submit(() -> figure.capture(30, 20));
    awaitStarted(1);
    CompletableFuture<Thread> waiter = new CompletableFuture<>();
    Future<?> abandoned =
        pool.submit(
            () -> {
              waiter.complete(Thread.currentThread());
              return figure.capture(50, 20);
            });
    waiter.get();
    awaitWaiting(2); // it waits now
    abandoned.cancel(true); // the caller gives up (as a server thread does for a gone client)
    Awaiting.until(
        "the abandoned capture is withdrawn",
        () -> figure.capturesQueued() == 1 && figure.callersWaiting() == 1);
    renderer.gate.countDown();
    first.get(30, TimeUnit.SECONDS);
    assertEquals(24, figure.capture().width()); // the queue has run past where it was
    assertEquals(0, renderer.widths.stream().filter(w -> w == 50).count(), "dropped");
  }

  @Test
  void theViewsFrameDoesNotWaitBehindQueuedOffscreenCaptures() throws Exception {
    figure.show(new SampleSpheroid(12, 12, 6));
    renderer.gate = new CountDownLatch(1);
    List<Future<Frame>> big = new ArrayList<>();
    for (int i = 0; i < Figure.MAX_QUEUED_CAPTURES; i++) {
      int w = 40 + i;
      big.add(pool.submit(() -> figure.capture(w, 20)));
    }
    awaitStarted(1);
    Future<Frame> view = pool.submit(() -> figure.capture());
    Awaiting.until( // the view's capture waits too, unless its frame was drawn already
        "the view's capture waits",
        () -> view.isDone() || figure.callersWaiting() >= Figure.MAX_QUEUED_CAPTURES + 1);
    renderer.gate.countDown();
    assertEquals(24, view.get(30, TimeUnit.SECONDS).width());
    List<Integer> order = new ArrayList<>(renderer.widths);
    assertTrue(order.indexOf(24) <= 1, "the view's frame went next: " + order);
    for (Future<Frame> f : big) {
      f.get(30, TimeUnit.SECONDS);
    }
  }
}
