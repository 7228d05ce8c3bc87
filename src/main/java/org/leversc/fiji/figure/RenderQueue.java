package org.leversc.fiji.figure;

import java.util.ArrayDeque;
import java.util.Arrays;
import java.util.List;
import java.util.concurrent.CancellationException;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.function.BooleanSupplier;
import java.util.function.Consumer;
import java.util.function.Supplier;
import org.leversc.fiji.DaemonThreads;
import org.leversc.fiji.params.FigureState;
import org.leversc.fiji.render.DrawingUnavailableException;
import org.leversc.fiji.render.Frame;
import org.leversc.fiji.render.FrameControl;
import org.leversc.fiji.render.Overlays;
import org.leversc.fiji.render.RenderCancelledException;
import org.leversc.fiji.render.Renderer;
import org.leversc.fiji.render.Scene;

/**
 * A figure's render thread and the work it does, one frame at a time: frames of the view (full, or
 * previews while the user drags), then offscreen captures, taking turns while both wait. All of it
 * draws the target current when the frame starts, so it never draws a state older than the one a
 * caller waits for. Everything waiting is bounded: at most {@link Figure#MAX_QUEUED_CAPTURES}
 * captures of distinct sizes (identical ones share one rendering), each waiting at most {@link
 * Figure#CAPTURE_TIMEOUT_MS}; a capture nobody waits for any more is dropped before it starts.
 */
final class RenderQueue {

  /** What to draw: a state at a view size, and the figure version they make together. */
  record Target(FigureState state, int width, int height, long version) {}

  /**
   * The scene of a state at a frame size, with its bricks planned for a multiresolution image; null
   * where the state shows no image (the figure's {@link BrickPlanner}).
   */
  @FunctionalInterface
  interface Planner {
    Scene scene(FigureState state, int width, int height);
  }

  /** How long before its caller's deadline a capture waiting for bricks answers its preview. */
  private static final long GIVE_UP_MARGIN_MS = 1_000;

  /** How often a capture's waiter asks whether its client is still there. */
  static final long CLIENT_POLL_MS = 50;

  /** How long a capture that finds the queue full waits for a place before it is refused. */
  private static final long PLACE_WAIT_MS = 20 * CLIENT_POLL_MS;

  /**
   * Full frames of the view stopped in a row because newer changes superseded them; the next one is
   * drawn to its end, so that changes coming faster than frames still show.
   */
  private static final int MAX_SUPERSEDED_IN_A_ROW = 2;

  /** A frame of the view; {@code complete} is false for a preview of a half-loaded image. */
  private record Drawn(Frame frame, long version, boolean complete) {}

  /**
   * Callers waiting for a frame or for a capture's place (held: {@link #work}); tests wait on it.
   */
  private int callersWaiting;

  /** An offscreen capture: its size, its outcome, and how many callers still wait for it. */
  private static final class Offscreen {
    final int width;
    final int height;
    final double stepFactor; // the fraction of the view's sample rate drawn (previews: < 1)
    double renderMs; // how long its last drawing took
    Frame result;
    RuntimeException failure;
    boolean complete = true;
    boolean started;
    boolean done;
    boolean awaitingBricks; // drawn before its bricks arrived: runs again once more arrive
    final long giveUpAt; // past this, a preview answers rather than nothing
    volatile int waiters = 1; // 0: nobody waits any more, so it stops where it is
    long renderStart; // System.nanoTime() when its rendering began

    Offscreen(int width, int height, double stepFactor, long timeoutMs) {
      this.width = width;
      this.height = height;
      this.stepFactor = stepFactor;
      giveUpAt = System.nanoTime() + (timeoutMs - GIVE_UP_MARGIN_MS) * 1_000_000;
    }

    boolean runnable() {
      return !started && !awaitingBricks;
    }
  }

  private final String name;
  private final Renderer renderer;
  private final Supplier<Target> target;
  private final Planner planner;
  private final Consumer<String> log;
  private final Thread thread;
  final List<FrameListener> frameListeners = new CopyOnWriteArrayList<>();

  /** Guards the fields below it and is notified whenever a frame or capture finishes. */
  private final Object work = new Object();

  private boolean drawQueued;
  private boolean fullWanted; // pollers and captures need the full frame over a preview
  private boolean redisplay; // a window needs the current frame again, even where drawn
  private boolean captureTurn; // the next turn goes to a waiting capture
  private final ArrayDeque<Offscreen> captures = new ArrayDeque<>();
  private long failures; // draws of the view that failed, counted
  private RuntimeException failure; // the last of them
  private volatile Drawn last; // the last full frame drawn at the view size
  private volatile long previewVersion = -1;
  private volatile boolean previewComplete = true;
  private volatile long timeoutMs = Figure.CAPTURE_TIMEOUT_MS;
  private volatile long renderLimitMs = Figure.MAX_CAPTURE_RENDER_MS;
  private volatile long arrivals; // bricks that arrived, counted (written holding work)
  private volatile double previewScale = 1;
  private volatile boolean previewing; // written holding work
  private long previewAskedAt; // held: work
  private long previewRestMs = Figure.PREVIEW_REST_MS; // held: work
  private final PreviewBudget budget = new PreviewBudget(); // held: work
  private int supersededInARow; // render thread only
  private volatile Cost cost; // of the last frame large enough to measure, or null

  /** What a frame of a state version cost a pixel. */
  private record Cost(long stateVersion, double nanosPerPixel) {}

  /** Frames smaller than this are not measured: their fixed costs would dwarf their pixels'. */
  private static final int MEASURED_PIXELS = 256 * 256;

  private volatile boolean closed;
  private volatile boolean bricksLeft; // the last frame rendered left loaded bricks to upload

  RenderQueue(
      String name,
      Renderer renderer,
      Supplier<Target> target,
      Planner planner,
      Consumer<String> log) {
    this.name = name;
    this.renderer = renderer;
    this.target = target;
    this.planner = planner;
    this.log = log;
    thread = DaemonThreads.of(this::loop, name + "-render");
  }

  void setPreviewScale(double scale) {
    if (scale != previewScale) {
      previewScale = scale;
      if (scale == 1) {
        requestDraw();
      }
    }
  }

  /**
   * The user drags: frames for the listeners are previews within the preview budget until no
   * preview has been asked for {@link Figure#PREVIEW_REST_MS}, or {@link #endPreview}; then the
   * full frame follows.
   */
  void preview() {
    synchronized (work) {
      previewAskedAt = System.nanoTime();
      if (!previewing) {
        previewing = true;
      }
      queueDraw(false);
    }
  }

  /** The drag ended: the full frame is drawn and handed to the listeners, even where drawn. */
  void endPreview() {
    synchronized (work) {
      if (previewing) {
        previewing = false;
        redisplay = true;
        queueDraw(false);
      }
    }
  }

  boolean previewing() {
    return previewing;
  }

  /** Sets how long previewing outlasts the last preview request (tests; else the default). */
  void setPreviewRestMs(long ms) {
    synchronized (work) {
      previewRestMs = ms;
    }
  }

  void setPreviewRate(double perSecond) {
    synchronized (work) {
      budget.setRate(perSecond);
    }
  }

  double previewRate() {
    synchronized (work) {
      return budget.rate();
    }
  }

  /** Whether frames for the listeners are previews now. */
  private boolean previewActive() {
    return previewing || previewScale < 1;
  }

  /**
   * Ends previewing once no preview was asked for the rest time (held: {@link #work}).
   *
   * @return milliseconds until that, while previewing; 0 otherwise
   */
  private long restCheck() {
    if (!previewing) {
      return 0;
    }
    long left = previewRestMs - (System.nanoTime() - previewAskedAt) / 1_000_000;
    if (left > 0) {
      return left;
    }
    previewing = false; // the pointer rests: the refined frame follows, never skipped
    if (!frameListeners.isEmpty()) { // a view shows the frames (else nobody looks at it)
      redisplay = true;
      queueDraw(false);
    }
    return 0;
  }

  double previewScale() {
    return previewScale;
  }

  void requestRedisplay() {
    synchronized (work) {
      redisplay = true;
    }
    requestDraw();
  }

  void requestDraw() {
    synchronized (work) {
      queueDraw(false);
    }
  }

  /** Queues a frame of the view (held: {@link #work}); the thread starts with the first. */
  private void queueDraw(boolean full) {
    if (closed) {
      return;
    }
    fullWanted |= full;
    if (!drawQueued) {
      drawQueued = true;
      wake();
    }
  }

  /** Starts the thread with its first work, or wakes it (held: {@link #work}). */
  private void wake() {
    if (thread.getState() == Thread.State.NEW) {
      thread.start();
    }
    work.notifyAll();
  }

  boolean drawComplete() {
    long version = target.get().version();
    if (isDrawn(version)) {
      return true;
    }
    Drawn d = last;
    if (d == null || d.version() != version) { // a preview redraws itself as its bricks arrive
      synchronized (work) {
        queueDraw(true);
      }
    }
    return false;
  }

  /** Whether the complete frame of a version is drawn. */
  private boolean isDrawn(long version) {
    Drawn d = last;
    return d != null && d.version() == version && d.complete();
  }

  /** How long captures wait (tests shorten it). */
  void setCaptureTimeout(long ms) {
    timeoutMs = ms;
  }

  /** How long an offscreen capture may take to draw (tests shorten it). */
  void setCaptureRenderLimit(long ms) {
    renderLimitMs = ms;
  }

  /**
   * Bricks of the image shown arrived: a frame drawn without them is drawn again, and captures
   * waiting for bricks try again.
   */
  void bricksArrived() {
    synchronized (work) {
      arrivals++;
      boolean wake = false;
      for (Offscreen c : captures) {
        wake |= c.awaitingBricks;
        c.awaitingBricks = false;
      }
      Drawn d = last;
      if ((d != null && !d.complete()) || !previewComplete) {
        queueDraw(false);
      } else if (wake) {
        wake();
      }
    }
  }

  boolean drawComplete(long maxWaitMillis) {
    if (drawComplete()) {
      return true;
    }
    long deadline = System.nanoTime() + maxWaitMillis * 1_000_000;
    synchronized (work) {
      while (!isDrawn(target.get().version())) {
        long left = (deadline - System.nanoTime()) / 1_000_000;
        if (left <= 0 || closed) {
          return false;
        }
        try {
          work.wait(left);
        } catch (InterruptedException e) {
          Thread.currentThread().interrupt();
          return false;
        }
      }
      return true;
    }
  }

  /**
   * A copy of the view's frame of a version at least {@code wanted}, drawn if need be: the complete
   * frame, or where its bricks do not all arrive in time, the latest preview of that version.
   */
  Capture capture() {
    if (Thread.currentThread() == thread) {
      Drawn d = drawCurrent(false); // a frame listener capturing: draw inline
      return new Capture(d.frame().copy(), d.complete());
    }
    long wanted = target.get().version();
    long deadline = System.nanoTime() + timeoutMs * 1_000_000;
    long giveUp = deadline - GIVE_UP_MARGIN_MS * 1_000_000;
    synchronized (work) {
      long failedBefore = failures;
      while (true) {
        Drawn d = last;
        if (d != null && d.version() >= wanted && (d.complete() || System.nanoTime() > giveUp)) {
          return new Capture(d.frame().copy(), d.complete());
        }
        if (failures > failedBefore) { // a draw made for this call failed
          String why = "drawing failed: " + failure.getMessage();
          throw failure instanceof DrawingUnavailableException
              ? new DrawingUnavailableException(why, failure)
              : new IllegalStateException(why, failure);
        }
        requireOpen();
        if (d == null || d.version() < wanted) {
          queueDraw(true); // else a preview of it redraws itself as bricks arrive
        }
        awaitWork(System.nanoTime() < giveUp ? giveUp + 1_000_000 : deadline, deadline);
      }
    }
  }

  /**
   * The current state rendered offscreen at a size other than the view's: complete, or where its
   * bricks do not all arrive in time, the latest preview.
   *
   * @param stillWanted asked every {@value #CLIENT_POLL_MS} ms while the capture waits or is drawn:
   *     false once its client has gone, which drops the capture (stopping it where it is drawn, if
   *     nobody else shares it) and fails the call with a {@link CancellationException}
   * @throws CaptureTooCostlyException where drawing it would take longer than a capture may
   */
  Capture capture(int width, int height, BooleanSupplier stillWanted) {
    return capture(width, height, 1, stillWanted, null);
  }

  /**
   * A preview for a view of {@code width}×{@code height} drawn elsewhere (the browser view): drawn
   * offscreen at the resolution and sample step the preview budget picks, its drawing time fed back
   * to the budget, and counted as a preview request ({@link #preview()}).
   */
  Capture previewCapture(int width, int height, BooleanSupplier stillWanted) {
    double scale;
    double step;
    synchronized (work) {
      previewAskedAt = System.nanoTime();
      previewing = true;
      scale = budget.scale();
      step = budget.stepFactor();
    }
    int w = Math.max(1, (int) Math.round(width * scale));
    int h = Math.max(1, (int) Math.round(height * scale));
    double[] ms = new double[1];
    Capture c = capture(w, h, step, stillWanted, ms);
    double drawnScale = Math.sqrt((double) w * h / ((double) width * height));
    synchronized (work) {
      budget.drawn(drawnScale, step, ms[0]);
    }
    return c;
  }

  private Capture capture(
      int width, int height, double step, BooleanSupplier stillWanted, double[] renderMs) {
    int max = Math.min(Figure.MAX_CAPTURE_SIZE, renderer.limits().maxFrameSize());
    if (width < 1 || height < 1 || width > max || height > max) {
      throw new IllegalArgumentException(
          "width and height must be 1…" + max + ", got " + width + "×" + height);
    }
    if (Thread.currentThread() == thread) {
      return renderNow(target.get().state(), width, height, FrameControl.NEVER);
    }
    refuseIfTooCostly(width, height);
    long deadline = System.nanoTime() + timeoutMs * 1_000_000;
    synchronized (work) {
      requireOpen();
      Offscreen job = join(width, height, step);
      try {
        while (!job.done) {
          long now = System.nanoTime();
          if (job.awaitingBricks && now > job.giveUpAt) {
            captures.remove(job); // its bricks did not all come in time: answer the preview
            job.complete = false;
            job.done = true;
            work.notifyAll();
            break;
          }
          if (!stillWanted.getAsBoolean()) {
            throw new CancellationException("the client stopped waiting for its capture");
          }
          long wakeAt = now < job.giveUpAt ? job.giveUpAt + 1_000_000 : deadline;
          wakeAt = Math.min(wakeAt, now + CLIENT_POLL_MS * 1_000_000);
          // Once drawn, a capture is waited for to its end: its cost is bounded while it is drawn.
          awaitWork(wakeAt, job.started ? Long.MAX_VALUE : deadline);
        }
      } catch (RuntimeException e) {
        if (--job.waiters == 0 && !job.started) {
          captures.remove(job); // nobody waits for it any more: never draw it
          work.notifyAll();
        }
        throw e;
      }
      if (job.failure != null) {
        if (job.failure instanceof CaptureTooCostlyException c) {
          throw new CaptureTooCostlyException(c.getMessage()); // this caller's own stack
        }
        throw job.failure;
      }
      if (renderMs != null) {
        renderMs[0] = job.renderMs;
      }
      Frame f = --job.waiters == 0 ? job.result : job.result.copy();
      return new Capture(f, job.complete);
    }
  }

  /**
   * Refuses a capture up front where the last frame of the same figure version predicts that it
   * would take more than twice what a capture may (a frame's cost grows with its pixels at one
   * view); the rest is bounded while it is drawn ({@link #captureControl}).
   */
  private void refuseIfTooCostly(int width, int height) {
    Cost c = cost;
    if (c == null || c.stateVersion() != target.get().state().version()) {
      return; // no frame of this view measured yet
    }
    double ms = c.nanosPerPixel() * width * height / 1e6;
    if (ms > 2.0 * renderLimitMs) {
      throw CaptureTooCostlyException.of(
          width, height, ms, renderLimitMs, "predicted from the view's frame");
    }
  }

  /**
   * A waiting capture of this size to share, or a new one (held: {@link #work}). Where the queue is
   * full it waits for a place up to {@link #PLACE_WAIT_MS}: captures whose clients have gone leave
   * it within one of their waiters' polls, which a busy machine may hold back well past the poll's
   * interval.
   */
  private Offscreen join(int width, int height, double step) {
    long until = System.nanoTime() + PLACE_WAIT_MS * 1_000_000;
    while (true) {
      for (Offscreen c : captures) {
        if (!c.started && c.width == width && c.height == height && c.stepFactor == step) {
          c.waiters++; // not started, so it will draw a state at least as new as the caller's
          return c;
        }
      }
      if (captures.size() < Figure.MAX_QUEUED_CAPTURES) {
        break;
      }
      long left = (until - System.nanoTime()) / 1_000_000;
      if (left <= 0) {
        throw new FigureBusyException(
            name + " has " + captures.size() + " captures waiting; try again when they are done");
      }
      callersWaiting++;
      try {
        work.wait(left);
      } catch (InterruptedException e) {
        Thread.currentThread().interrupt();
        throw new IllegalStateException("interrupted while waiting for a capture's turn", e);
      } finally {
        callersWaiting--;
      }
      requireOpen();
    }
    Offscreen job = new Offscreen(width, height, step, timeoutMs);
    captures.add(job);
    wake();
    return job;
  }

  /**
   * Waits on {@link #work} (held by the caller) until notified, or until {@code wakeAt} at the
   * latest (at least a millisecond); fails once the deadline has passed.
   */
  private void awaitWork(long wakeAt, long deadline) {
    long now = System.nanoTime();
    if (now >= deadline) {
      throw new IllegalStateException(name + ": no frame within " + timeoutMs / 1000 + " s");
    }
    long left = Math.max(1, (Math.min(wakeAt, deadline) - now) / 1_000_000);
    callersWaiting++;
    try {
      work.wait(left);
    } catch (InterruptedException e) {
      Thread.currentThread().interrupt();
      throw new IllegalStateException("interrupted while waiting for a frame", e);
    } finally {
      callersWaiting--;
    }
    requireOpen();
  }

  private void requireOpen() {
    if (closed) {
      throw new IllegalStateException(name + " is closed");
    }
  }

  private void loop() {
    while (true) {
      Offscreen job = null;
      synchronized (work) {
        while (!closed && !drawQueued && nextCapture() == null) {
          long rest = restCheck();
          if (drawQueued) {
            break;
          }
          try {
            work.wait(rest);
          } catch (InterruptedException e) {
            return;
          }
        }
        if (closed) {
          return;
        }
        Offscreen next = nextCapture();
        if (drawQueued && !(captureTurn && next != null)) {
          drawQueued = false;
          captureTurn = true;
        } else {
          job = next;
          job.started = true;
          captureTurn = false;
        }
      }
      if (job == null) {
        drawForView();
      } else {
        runCapture(job);
      }
    }
  }

  /** The first capture that can be drawn now (held: {@link #work}), or null. */
  private Offscreen nextCapture() {
    for (Offscreen c : captures) {
      if (c.runnable()) {
        return c;
      }
    }
    return null;
  }

  private void runCapture(Offscreen job) {
    long arrivedBefore = arrivals;
    Capture r = null;
    RuntimeException err = null;
    job.renderStart = System.nanoTime();
    try {
      FigureState s = target.get().state();
      if (job.stepFactor < 1 && s.volume() != null) {
        s = s.withView(s.view().withSampleRate(s.view().sampleRate() * job.stepFactor));
      }
      r = renderNow(s, job.width, job.height, captureControl(job));
    } catch (RenderCancelledException e) {
      err =
          job.waiters == 0 || closed
              ? e // nobody is told
              : CaptureTooCostlyException.of(
                  job.width,
                  job.height,
                  projectedMs(job, e.done()),
                  renderLimitMs,
                  elapsedMs(job) < renderLimitMs
                      ? String.format(
                          java.util.Locale.ROOT, "projected after %.0f %% of it", 100 * e.done())
                      : "stopped at the limit");
    } catch (RuntimeException e) {
      err = e;
    } catch (Error e) {
      err = drawingError(e); // the state's read failed: this capture fails, the thread goes on
    }
    job.renderMs = elapsedMs(job);
    synchronized (work) {
      if (r != null && !r.complete() && System.nanoTime() < job.giveUpAt && !closed) {
        job.result = r.frame(); // the preview so far; drawn again as bricks arrive
        job.started = false;
        // Drawn again at once where bricks came while it was drawn, or where the renderer left
        // loaded bricks for the next frame (its upload budget was spent); else when more arrive.
        job.awaitingBricks = arrivals == arrivedBefore && !bricksLeft;
        return;
      }
      captures.remove(job);
      job.result = r == null ? null : r.frame();
      job.complete = r == null || r.complete();
      job.failure = err;
      job.done = true;
      work.notifyAll();
      Drawn d = last;
      if (d != null && !d.complete()) {
        queueDraw(false); // its bricks were asked for after the view's: ask for the view's again
      }
    }
  }

  /**
   * Stops a capture once nobody waits for it, once it has been drawn for {@link
   * Figure#MAX_CAPTURE_RENDER_MS}, or once, after a sixtieth of that time and at least a hundredth
   * of the frame, it is on course to take more than twice that.
   */
  private FrameControl captureControl(Offscreen job) {
    long limit = renderLimitMs;
    return done -> {
      if (job.waiters == 0 || closed) {
        return true;
      }
      double ms = elapsedMs(job);
      return ms > limit || (ms > limit / 60.0 && done >= 0.01 && ms / done > 2.0 * limit);
    };
  }

  private static double elapsedMs(Offscreen job) {
    return (System.nanoTime() - job.renderStart) / 1e6;
  }

  private static double projectedMs(Offscreen job, double done) {
    return elapsedMs(job) / Math.max(done, 1e-3);
  }

  /** One turn of drawing for the view: the full frame, or a preview while the user drags. */
  private void drawForView() {
    boolean full;
    boolean again;
    boolean wanted; // a poller or capture needs the full frame
    synchronized (work) {
      wanted = fullWanted;
      full = fullWanted || !previewActive();
      fullWanted = false;
      again = redisplay;
      redisplay = false;
    }
    try {
      if (full) {
        Drawn before = last;
        Drawn d = drawCurrent(true);
        if (d == before && again) {
          deliver(d.frame(), d.version(), false);
        }
        prefetchNext(); // also after a turn that found the frame drawn: it may have been skipped
      } else {
        drawPreview(again);
      }
    } catch (RenderCancelledException e) {
      synchronized (work) {
        redisplay |= again;
        queueDraw(wanted); // superseded: the next turn draws the newer state, preview or full
      }
    } catch (RuntimeException | Error thrown) {
      // An error outside the render itself (a frame listener's) fails the frame too.
      RuntimeException e =
          thrown instanceof Error error ? drawingError(error) : (RuntimeException) thrown;
      synchronized (work) {
        failure = e;
        failures++;
        work.notifyAll();
      }
      log.accept(name + ": drawing failed: " + e.getMessage());
      for (FrameListener l : frameListeners) {
        l.drawFailed(e);
      }
    }
  }

  /** Draws a reduced frame for the listeners, unless the current state is on screen already. */
  private void drawPreview(boolean again) {
    Target t = target.get();
    Drawn d = last;
    if (d != null && d.version() == t.version()) {
      if (again) {
        deliver(d.frame(), d.version(), false);
      }
      return;
    }
    if (previewVersion == t.version() && previewComplete) {
      return;
    }
    boolean adaptive = previewing;
    double scale;
    double step;
    synchronized (work) {
      scale = adaptive ? budget.scale() : previewScale;
      step = adaptive ? budget.stepFactor() : 1;
    }
    int w = Math.max(1, (int) Math.round(t.width() * scale));
    int h = Math.max(1, (int) Math.round(t.height() * scale));
    FigureState s = t.state();
    if (step < 1 && s.volume() != null) {
      s = s.withView(s.view().withSampleRate(s.view().sampleRate() * step));
    }
    long arrivedBefore = arrivals;
    long t0 = System.nanoTime();
    // Only closing stops a preview, so that a closing figure never closes its renderer under it.
    Capture r = renderNow(s, w, h, done -> closed);
    previewVersion = t.version();
    previewComplete = r.complete();
    redrawIfBricksCame(r, arrivedBefore);
    deliver(r.frame(), t.version(), true);
    if (adaptive) { // what a preview costs the drag: drawing, overlays and handing it over
      double ms = (System.nanoTime() - t0) / 1e6;
      double drawnScale = Math.sqrt((double) w * h / ((double) t.width() * t.height()));
      synchronized (work) {
        budget.drawn(drawnScale, step, ms);
      }
    }
  }

  /**
   * Draws the current target at the view size, unless drawn already (on the render thread).
   *
   * @param cancellable whether a newer change stops it ({@link RenderCancelledException})
   */
  private Drawn drawCurrent(boolean cancellable) {
    Target t = target.get();
    Drawn d = last;
    if (d != null && d.version() == t.version() && d.complete()) {
      return d;
    }
    long arrivedBefore = arrivals;
    Capture r;
    if (cancellable && supersededInARow < MAX_SUPERSEDED_IN_A_ROW) {
      try {
        r = renderNow(t.state(), t.width(), t.height(), done -> superseded(t));
      } catch (RenderCancelledException e) {
        supersededInARow++;
        throw e;
      }
    } else {
      r = renderNow(t.state(), t.width(), t.height(), done -> closed);
    }
    supersededInARow = 0;
    d = new Drawn(r.frame(), t.version(), r.complete());
    synchronized (work) {
      last = d;
      work.notifyAll();
    }
    // After publishing: a brick that arrives from here on sees this frame as incomplete and
    // queues the next one; one that came before shows in the count.
    redrawIfBricksCame(r, arrivedBefore);
    deliver(d.frame(), d.version(), false);
    return d;
  }

  /** Whether a newer change or resize has come since {@code t} was read. */
  private boolean superseded(Target t) {
    return closed || target.get().version() != t.version();
  }

  /**
   * Queues the next frame where this one lacked bricks and some arrived while it was drawn, or
   * where the renderer left loaded bricks for the next frame (its per-frame upload budget was
   * spent).
   */
  private void redrawIfBricksCame(Capture drawn, long arrivedBefore) {
    if (!drawn.complete() && (arrivals != arrivedBefore || bricksLeft)) {
      requestDraw();
    }
  }

  /**
   * While nothing else waits, hints the renderer at the next time point (wrapping, as Play steps),
   * so that a series larger than the GPU's budget finds it resident when Play gets there.
   */
  private void prefetchNext() {
    synchronized (work) {
      if (closed || drawQueued || !captures.isEmpty()) {
        return; // busy: the next frame comes first
      }
    }
    Target t = target.get();
    FigureState s = t.state();
    if (s.volume() == null || s.frames() < 2 || s.isMultiResolution()) {
      return;
    }
    int next = (s.view().time() + 1) % s.frames();
    Scene scene = Scene.of(s, t.width(), t.height()).withView(s.view().withTime(next));
    try {
      renderer.prefetch(scene);
    } catch (RuntimeException | Error e) { // only a hint: the frame itself was drawn
      log.accept(name + ": uploading time point " + next + " ahead failed: " + e.getMessage());
    }
  }

  private void deliver(Frame f, long version, boolean preview) {
    for (FrameListener l : frameListeners) {
      l.frameDrawn(f, version, preview);
    }
  }

  /** Renders a state at a size; for a multiresolution image with the bricks loaded so far. */
  private Capture renderNow(FigureState s, int w, int h, FrameControl control) {
    try {
      return renderOrFill(s, w, h, control);
    } catch (Error e) {
      // An error (AWT's, a linkage error, running out of memory or stack) would end the render
      // thread, and every capture after it would wait out its timeout: it fails this frame
      // instead, at once, naming the cause.
      throw drawingError(e);
    }
  }

  /**
   * What an error from drawing becomes: a failure of the one frame. AWT's where the display it was
   * started with cannot be reached, and the uninitialised AWT classes it leaves behind, are named
   * as that; any other (running out of memory or stack, a linkage error) as it is.
   */
  static IllegalStateException drawingError(Error e) {
    String what = String.valueOf(e.getMessage());
    boolean awt =
        e instanceof java.awt.AWTError
            || what.contains("awt")
            || what.contains("X11")
            || e.getCause() instanceof java.awt.AWTError;
    if (!awt) {
      return new IllegalStateException("cannot draw: " + e, e);
    }
    String problem = Renderers.displayProblem();
    return new DrawingUnavailableException(
        "cannot draw: the display cannot be reached ("
            + (problem != null ? problem + "; " : "")
            + what
            + "); start the viewer without DISPLAY to serve headless, or start the X server",
        e);
  }

  private Capture renderOrFill(FigureState s, int w, int h, FrameControl control) {
    Scene scene = planner.scene(s, w, h);
    if (scene != null) {
      long t0 = System.nanoTime();
      Frame drawn = renderer.render(scene, control);
      if ((long) w * h >= MEASURED_PIXELS) {
        cost = new Cost(s.version(), (System.nanoTime() - t0) / ((double) w * h));
      }
      bricksLeft = scene.plan() != null && scene.plan().deferred() > 0;
      boolean complete = BrickPlanner.complete(scene) && drawn.allBricksDrawn();
      return new Capture(Overlays.draw(drawn, s), complete); // overlays on GL and CPU alike
    }
    int packed = 0;
    for (double c : s.view().bgColor()) {
      packed = (packed << 8) | (int) Math.round(c * 255);
    }
    int[] px = new int[w * h];
    Arrays.fill(px, packed);
    return new Capture(new Frame(w, h, px), true);
  }

  /**
   * Stops the thread after the frame it draws; captures not started fail.
   *
   * @return whether this call closed it (false where it was closed already)
   */
  boolean close() {
    synchronized (work) {
      if (closed) {
        return false;
      }
      closed = true;
      for (Offscreen c : captures) {
        if (!c.started) {
          c.failure = new IllegalStateException(name + " is closed");
          c.done = true;
        }
      }
      work.notifyAll();
    }
    if (Thread.currentThread() != thread && thread.isAlive()) {
      try {
        thread.join(10_000);
      } catch (InterruptedException e) {
        Thread.currentThread().interrupt();
      }
    }
    return true;
  }

  int capturesQueued() {
    synchronized (work) {
      return captures.size();
    }
  }

  int capturesDrawing() {
    synchronized (work) {
      return (int) captures.stream().filter(c -> c.started).count();
    }
  }

  /** The version the last frame drawn at the view size shows (complete or not), or −1. */
  long drawnVersion() {
    Drawn d = last;
    return d == null ? -1 : d.version();
  }

  /** Callers waiting for a frame in {@link #capture()} or an offscreen capture. */
  int callersWaiting() {
    synchronized (work) {
      return callersWaiting;
    }
  }

  boolean isClosed() {
    return closed;
  }
}
