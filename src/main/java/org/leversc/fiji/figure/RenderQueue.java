package org.leversc.fiji.figure;

import java.util.ArrayDeque;
import java.util.Arrays;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.function.Consumer;
import java.util.function.Supplier;
import org.leversc.fiji.params.FigureState;
import org.leversc.fiji.render.Frame;
import org.leversc.fiji.render.Overlays;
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

  /** Within this time of a client's poll or capture, changes are drawn at once. */
  private static final long WATCH_NANOS = 1_000_000_000L;

  /** A frame of the view; {@code complete} is false for a preview of a half-loaded image. */
  private record Drawn(Frame frame, long version, boolean complete) {}

  /** An offscreen capture: its size, its outcome, and how many callers still wait for it. */
  /** Callers inside {@link #awaitWork} (held: {@link #work}); tests wait on it. */
  private int callersWaiting;

  private static final class Offscreen {
    final int width;
    final int height;
    Frame result;
    RuntimeException failure;
    boolean complete = true;
    boolean started;
    boolean done;
    boolean awaitingBricks; // drawn before its bricks arrived: runs again once more arrive
    final long giveUpAt; // past this, a preview answers rather than nothing
    int waiters = 1;

    Offscreen(int width, int height, long timeoutMs) {
      this.width = width;
      this.height = height;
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
  private volatile long arrivals; // bricks that arrived, counted (written holding work)
  private volatile double previewScale = 1;
  private volatile long watchedAt = System.nanoTime() - 2 * WATCH_NANOS;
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
    thread = new Thread(this::loop, name + "-render");
    thread.setDaemon(true);
  }

  /** Whether a client polled or captured within the last second. */
  boolean watched() {
    return System.nanoTime() - watchedAt < WATCH_NANOS;
  }

  void setPreviewScale(double scale) {
    if (scale != previewScale) {
      previewScale = scale;
      if (scale == 1) {
        requestDraw();
      }
    }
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
    watchedAt = System.nanoTime();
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
    watchedAt = System.nanoTime();
    if (Thread.currentThread() == thread) {
      Drawn d = drawCurrent(); // a frame listener capturing: draw inline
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
          throw new IllegalStateException("drawing failed: " + failure.getMessage(), failure);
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
   */
  Capture capture(int width, int height) {
    int max = Math.min(Figure.MAX_CAPTURE_SIZE, renderer.limits().maxFrameSize());
    if (width < 1 || height < 1 || width > max || height > max) {
      throw new IllegalArgumentException(
          "width and height must be 1…" + max + ", got " + width + "×" + height);
    }
    // Not "watched": this client waits for its own size, never the view's frame, so drawing the
    // view on each change would be work nobody sees (a browser view's previews during a drag).
    if (Thread.currentThread() == thread) {
      return renderNow(target.get().state(), width, height);
    }
    long deadline = System.nanoTime() + timeoutMs * 1_000_000;
    synchronized (work) {
      requireOpen();
      Offscreen job = join(width, height);
      try {
        while (!job.done) {
          if (job.awaitingBricks && System.nanoTime() > job.giveUpAt) {
            captures.remove(job); // its bricks did not all come in time: answer the preview
            job.complete = false;
            job.done = true;
            work.notifyAll();
            break;
          }
          awaitWork(
              System.nanoTime() < job.giveUpAt ? job.giveUpAt + 1_000_000 : deadline, deadline);
        }
      } catch (RuntimeException e) {
        if (--job.waiters == 0 && !job.started) {
          captures.remove(job); // nobody waits for it any more: never draw it
        }
        throw e;
      }
      if (job.failure != null) {
        throw job.failure;
      }
      Frame f = --job.waiters == 0 ? job.result : job.result.copy();
      return new Capture(f, job.complete);
    }
  }

  /** A waiting capture of this size to share, or a new one (held: {@link #work}). */
  private Offscreen join(int width, int height) {
    for (Offscreen c : captures) {
      if (!c.started && c.width == width && c.height == height) {
        c.waiters++; // not started, so it will draw a state at least as new as the caller's
        return c;
      }
    }
    if (captures.size() >= Figure.MAX_QUEUED_CAPTURES) {
      throw new FigureBusyException(
          name + " has " + captures.size() + " captures waiting; try again when they are done");
    }
    Offscreen job = new Offscreen(width, height, timeoutMs);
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
          try {
            work.wait();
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
    try {
      r = renderNow(target.get().state(), job.width, job.height);
    } catch (RuntimeException e) {
      err = e;
    }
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

  /** One turn of drawing for the view: the full frame, or a preview while the user drags. */
  private void drawForView() {
    boolean full;
    boolean again;
    synchronized (work) {
      full = fullWanted || previewScale >= 1;
      fullWanted = false;
      again = redisplay;
      redisplay = false;
    }
    try {
      if (full) {
        Drawn before = last;
        Drawn d = drawCurrent();
        if (d == before && again) {
          deliver(d.frame(), d.version(), false);
        }
        prefetchNext(); // also after a turn that found the frame drawn: it may have been skipped
      } else {
        drawPreview(again);
      }
    } catch (RuntimeException e) {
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
    double scale = previewScale;
    int w = Math.max(1, (int) Math.round(t.width() * scale));
    int h = Math.max(1, (int) Math.round(t.height() * scale));
    long arrivedBefore = arrivals;
    Capture r = renderNow(t.state(), w, h);
    previewVersion = t.version();
    previewComplete = r.complete();
    redrawIfBricksCame(r, arrivedBefore);
    deliver(r.frame(), t.version(), true);
  }

  /** Draws the current target at the view size, unless drawn already (on the render thread). */
  private Drawn drawCurrent() {
    Target t = target.get();
    Drawn d = last;
    if (d != null && d.version() == t.version() && d.complete()) {
      return d;
    }
    long arrivedBefore = arrivals;
    Capture r = renderNow(t.state(), t.width(), t.height());
    d = new Drawn(r.frame(), t.version(), r.complete());
    redrawIfBricksCame(r, arrivedBefore);
    synchronized (work) {
      last = d;
      work.notifyAll();
    }
    deliver(d.frame(), d.version(), false);
    return d;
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
    } catch (RuntimeException e) {
      log.accept(name + ": uploading time point " + next + " ahead failed: " + e.getMessage());
    }
  }

  private void deliver(Frame f, long version, boolean preview) {
    for (FrameListener l : frameListeners) {
      l.frameDrawn(f, version, preview);
    }
  }

  /** Renders a state at a size; for a multiresolution image with the bricks loaded so far. */
  private Capture renderNow(FigureState s, int w, int h) {
    Scene scene = planner.scene(s, w, h);
    if (scene != null) {
      Frame drawn = renderer.render(scene);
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

  /** Callers waiting for a frame in {@link #capture()} or {@link #capture(int, int)}. */
  int callersWaiting() {
    synchronized (work) {
      return callersWaiting;
    }
  }

  boolean isClosed() {
    return closed;
  }
}
