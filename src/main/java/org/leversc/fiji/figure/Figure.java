package org.leversc.fiji.figure;

import java.util.ArrayDeque;
import java.util.Arrays;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.atomic.AtomicReference;
import java.util.function.Consumer;
import org.leversc.fiji.math.Pick;
import org.leversc.fiji.params.FigureModel;
import org.leversc.fiji.params.FigureState;
import org.leversc.fiji.params.ViewCamera;
import org.leversc.fiji.render.Frame;
import org.leversc.fiji.render.RenderLimits;
import org.leversc.fiji.render.Renderer;
import org.leversc.fiji.render.Scene;
import org.leversc.fiji.volume.LoadOptions;
import org.leversc.fiji.volume.Volume;
import org.leversc.fiji.volume.VolumeLoader;
import org.leversc.fiji.volume.VoxelSource;

/**
 * One figure's render scheduler: it draws its {@link FigureModel}'s state with its one renderer, on
 * its own render thread, on demand. State → scheduler → renderer: every change is an update of the
 * model; the scheduler hears it and draws the state current when the frame starts; the renderer
 * turns that state's {@link Scene} into a {@link Frame}.
 *
 * <p>A frame is keyed on {@link #version()}, the state's version plus the number of resizes, so
 * {@link #drawComplete()} is exact. Frames are drawn at {@link #viewWidth()}×{@link #viewHeight()},
 * and a window shows those very frames ({@link FrameListener}): what is on screen, what {@code
 * /screenCap} returns and what {@code /drawComplete} speaks of are one frame. While the user drags,
 * {@link #setPreviewScale} makes the window's frames coarser; captures and {@code drawComplete}
 * always mean the full-resolution frame.
 *
 * <p>Work is bounded: drawing the view goes before offscreen captures (alternating with them while
 * both are pending), at most {@value #MAX_QUEUED_CAPTURES} offscreen captures wait (identical ones
 * share one rendering), and a capture whose caller stopped waiting is dropped before it starts.
 * Every frame handed out is the caller's own copy.
 */
public final class Figure implements AutoCloseable {

  /** Largest side of an offscreen capture (SPEC §6), further limited by the renderer. */
  public static final int MAX_CAPTURE_SIZE = 8192;

  /** Offscreen captures of distinct sizes that may wait at once; more are refused. */
  public static final int MAX_QUEUED_CAPTURES = 4;

  /** How long a capture waits for its frame before giving up (and dropping it). */
  public static final long CAPTURE_TIMEOUT_MS = 120_000;

  /**
   * Within this time of a client's drawComplete or capture, changes are drawn at once, so the frame
   * is under way while the client's next request travels; otherwise only a window (or the next
   * poll) asks for frames, and a figure nobody looks at draws nothing.
   */
  private static final long WATCH_NANOS = 1_000_000_000L;

  private final int number;
  private final String title;
  private final Renderer renderer;
  private final FigureModel model = new FigureModel();
  private final Consumer<String> log;
  private final Thread renderThread;
  private final List<ChangeListener> listeners = new CopyOnWriteArrayList<>();
  private final List<FrameListener> frameListeners = new CopyOnWriteArrayList<>();

  /** The render area's size; {@code generation} counts resizes. */
  private record ViewSize(int width, int height, long generation) {}

  private final AtomicReference<ViewSize> size;

  /** A frame and the version it shows. */
  private record Drawn(Frame frame, long version) {}

  /** An offscreen capture: its size, its result, and how many callers still wait for it. */
  private static final class Offscreen {
    final int width;
    final int height;
    Frame result;
    RuntimeException failure;
    boolean started;
    boolean done;
    int waiters = 1;

    Offscreen(int width, int height) {
      this.width = width;
      this.height = height;
    }
  }

  /** Guards the work below and is notified whenever a frame or capture finishes. */
  private final Object work = new Object();

  private boolean drawQueued;
  private boolean fullWanted; // pollers and captures need the full frame over a preview
  private boolean redisplay; // a window needs the current frame again, even where drawn
  private boolean captureTurn; // the next turn goes to a waiting capture
  private final ArrayDeque<Offscreen> captures = new ArrayDeque<>();
  private volatile Drawn last; // the last full frame drawn at the view size
  private volatile long failures; // draws of the view that failed, counted
  private volatile RuntimeException failure; // the last of them
  private volatile long previewVersion = -1;
  private volatile double previewScale = 1;
  private volatile long watchedAt = System.nanoTime() - 2 * WATCH_NANOS;
  private volatile boolean closed;

  /**
   * @param number figure number (its port is 3000 + number)
   * @param title the figure's title (shown where the image has none)
   * @param renderer the renderer this figure owns and closes
   * @param viewWidth width of the render area in pixels
   * @param viewHeight height of the render area in pixels
   * @param log hears notes for the user (e.g. that an image was downsampled)
   */
  public Figure(
      int number,
      String title,
      Renderer renderer,
      int viewWidth,
      int viewHeight,
      Consumer<String> log) {
    requireSize(viewWidth, viewHeight);
    this.number = number;
    this.title = title;
    this.renderer = renderer;
    this.size = new AtomicReference<>(new ViewSize(viewWidth, viewHeight, 0));
    this.log = log;
    model.addListener((before, now, what) -> changed());
    renderThread = new Thread(this::renderLoop, "figure-" + number + "-render");
    renderThread.setDaemon(true);
  }

  /** Starts the render thread with the first work (held: {@link #work}). */
  private void startThread() {
    if (!closed && renderThread.getState() == Thread.State.NEW) {
      renderThread.start();
    }
  }

  public int number() {
    return number;
  }

  public String title() {
    return title;
  }

  /** The renderer's description, e.g. "cpu" or "gl: …". */
  public String rendererDescription() {
    return renderer.description();
  }

  /** The state this figure draws; every change goes through its {@code update}. */
  public FigureModel model() {
    return model;
  }

  /** The current state (a shorthand for {@code model().state()}). */
  public FigureState state() {
    return model.state();
  }

  /** The image shown, or null while the figure is empty. */
  public Volume volume() {
    return model.state().volume();
  }

  public int viewWidth() {
    return size.get().width();
  }

  public int viewHeight() {
    return size.get().height();
  }

  /** Resizes the render area (the window does this as it is resized). */
  public void setViewSize(int width, int height) {
    requireSize(width, height);
    ViewSize s = size.get();
    if (s.width() == width && s.height() == height) {
      return;
    }
    size.updateAndGet(o -> new ViewSize(width, height, o.generation() + 1));
    changed();
  }

  private static void requireSize(int width, int height) {
    if (width < 1 || height < 1) {
      throw new IllegalArgumentException("view size must be at least 1×1");
    }
  }

  /** Loads and shows an image that comes with no link to follow (an upload, a sample). */
  public Volume show(VoxelSource source) {
    return show(source, FigureState.ImageLink.NONE);
  }

  /**
   * Loads an image, fitted to the renderer's limits, and shows it with {@code link}; the image
   * shown before stays where the source is refused. Loading runs on the caller's thread, outside
   * every lock.
   *
   * @throws IllegalArgumentException where the image has more channels than the renderer shows
   */
  public Volume show(VoxelSource source, FigureState.ImageLink link) {
    RenderLimits lim = renderer.limits();
    if (source.channels() > lim.maxChannels()) {
      throw new IllegalArgumentException(
          "the image has "
              + source.channels()
              + " channels; the renderer shows at most "
              + lim.maxChannels());
    }
    Volume v =
        VolumeLoader.load(
            source, LoadOptions.DEFAULT.withLimits(lim.maxTextureSize(), lim.maxVolumeBytes()));
    if (v.note() != null) {
      log.accept("figure " + number + ": " + v.note());
    }
    model.update(s -> s.withImage(v, link));
    return v;
  }

  private void changed() {
    if (System.nanoTime() - watchedAt < WATCH_NANOS) {
      requestDraw(); // a client polls: start the frame while its next request is on the way
    }
    for (ChangeListener l : listeners) {
      l.figureChanged();
    }
  }

  /** Hears of every accepted change (state or view size); called on the changing thread. */
  @FunctionalInterface
  public interface ChangeListener {
    void figureChanged();
  }

  public void addChangeListener(ChangeListener l) {
    listeners.add(l);
  }

  public void removeChangeListener(ChangeListener l) {
    listeners.remove(l);
  }

  /** Hears each frame drawn for the view, on the render thread. */
  public interface FrameListener {
    /**
     * @param frame the frame (shared with other listeners: read it, do not change it), at the view
     *     size or, for a preview, smaller
     * @param version the {@link #version()} it shows
     * @param preview whether it is a reduced-resolution frame drawn while the user interacts
     */
    void frameDrawn(Frame frame, long version, boolean preview);

    /** Drawing the current state failed; the last frame stays valid. */
    default void drawFailed(RuntimeException e) {}
  }

  public void addFrameListener(FrameListener l) {
    frameListeners.add(l);
  }

  public void removeFrameListener(FrameListener l) {
    frameListeners.remove(l);
  }

  /**
   * Draws the frames for listeners at this fraction of the view's resolution (e.g. 0.5 while the
   * user drags, so that large volumes stay responsive); 1 (the default) draws every pixel, and
   * returning to it draws the full frame.
   */
  public void setPreviewScale(double scale) {
    if (!(scale > 0 && scale <= 1)) {
      throw new IllegalArgumentException("preview scale must be in (0, 1], got " + scale);
    }
    if (scale != previewScale) {
      previewScale = scale;
      if (scale == 1) {
        requestDraw();
      }
    }
  }

  public double previewScale() {
    return previewScale;
  }

  /** As {@link #requestDraw()}, and the frame goes to the listeners even where already drawn. */
  public void requestRedisplay() {
    synchronized (work) {
      redisplay = true;
    }
    requestDraw();
  }

  /** Schedules a redraw of the current state unless one is already waiting. */
  public void requestDraw() {
    synchronized (work) {
      if (!closed && !drawQueued) {
        drawQueued = true;
        startThread();
        work.notifyAll();
      }
    }
  }

  /** The number of changes accepted so far (state versions and resizes). */
  public long version() {
    return model.state().version() + size.get().generation();
  }

  private long version(FigureState s, ViewSize z) {
    return s.version() + z.generation();
  }

  /**
   * True once the frame of every change accepted so far has been drawn. Frames are drawn on demand:
   * asking while one is outstanding schedules it (so pollers, as the LEVERSC clients are, see true
   * shortly), and nothing is drawn for changes nobody looks at.
   */
  public boolean drawComplete() {
    watchedAt = System.nanoTime();
    Drawn d = last;
    if (d != null && d.version() == version()) {
      return true;
    }
    wantFull();
    return false;
  }

  private void wantFull() {
    synchronized (work) {
      fullWanted = true;
    }
    requestDraw();
  }

  /**
   * As {@link #drawComplete()}, but waits up to {@code maxWaitMillis} for the outstanding frame
   * before answering false, so that pollers make few round trips and spend no CPU the renderer
   * could use.
   */
  public boolean drawComplete(long maxWaitMillis) {
    if (drawComplete()) {
      return true;
    }
    long deadline = System.nanoTime() + maxWaitMillis * 1_000_000;
    synchronized (work) {
      while (true) {
        Drawn d = last;
        if (d != null && d.version() == version()) {
          return true;
        }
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
    }
  }

  /**
   * The current view as shown, reflecting every change accepted before the call: a copy of the
   * frame already drawn, or of the one drawn now.
   *
   * @throws IllegalStateException where drawing fails, the figure closes or the frame takes longer
   *     than {@value #CAPTURE_TIMEOUT_MS} ms
   */
  public Frame capture() {
    watchedAt = System.nanoTime();
    if (Thread.currentThread() == renderThread) {
      return drawCurrent().frame().copy(); // a frame listener capturing: draw inline
    }
    long wanted = version();
    long deadline = System.nanoTime() + CAPTURE_TIMEOUT_MS * 1_000_000;
    synchronized (work) {
      long failedBefore = failures;
      while (true) {
        Drawn d = last;
        if (d != null && d.version() >= wanted) {
          return d.frame().copy();
        }
        if (failures > failedBefore) { // a draw started for this call failed
          throw new IllegalStateException("drawing failed: " + failure.getMessage(), failure);
        }
        requireOpen();
        fullWanted = true;
        drawQueued = true;
        startThread();
        work.notifyAll();
        awaitWork(deadline);
      }
    }
  }

  /**
   * The current state rendered offscreen at a given size (the caller's own frame).
   *
   * @throws IllegalArgumentException where the size exceeds the renderer's limit
   * @throws FigureBusyException where {@value #MAX_QUEUED_CAPTURES} other captures wait already
   */
  public Frame capture(int width, int height) {
    int max = Math.min(MAX_CAPTURE_SIZE, renderer.limits().maxFrameSize());
    if (width < 1 || height < 1 || width > max || height > max) {
      throw new IllegalArgumentException(
          "width and height must be 1…" + max + ", got " + width + "×" + height);
    }
    if (width == viewWidth() && height == viewHeight()) {
      return capture();
    }
    watchedAt = System.nanoTime();
    if (Thread.currentThread() == renderThread) {
      return renderNow(model.state(), width, height);
    }
    long deadline = System.nanoTime() + CAPTURE_TIMEOUT_MS * 1_000_000;
    synchronized (work) {
      requireOpen();
      Offscreen job = null;
      for (Offscreen c : captures) {
        if (!c.started && c.width == width && c.height == height) {
          job = c; // not started yet, so it will draw a state at least as new as this call's
          job.waiters++;
          break;
        }
      }
      if (job == null) {
        if (captures.size() >= MAX_QUEUED_CAPTURES) {
          throw new FigureBusyException(
              "figure "
                  + number
                  + " has "
                  + captures.size()
                  + " captures waiting already; try again when they are done");
        }
        job = new Offscreen(width, height);
        captures.add(job);
        startThread();
        work.notifyAll();
      }
      try {
        while (!job.done) {
          awaitWork(deadline);
        }
      } catch (RuntimeException e) {
        job.waiters--;
        if (job.waiters == 0 && !job.started) {
          captures.remove(job); // nobody waits for it any more: never draw it
        }
        throw e;
      }
      job.waiters--;
      if (job.failure != null) {
        throw job.failure;
      }
      return job.waiters == 0 ? job.result : job.result.copy();
    }
  }

  /** Waits on {@link #work} (held by the caller) until notified or the deadline. */
  private void awaitWork(long deadline) {
    long left = (deadline - System.nanoTime()) / 1_000_000;
    if (left <= 0) {
      throw new IllegalStateException(
          "figure " + number + ": no frame within " + CAPTURE_TIMEOUT_MS / 1000 + " s");
    }
    try {
      work.wait(left);
    } catch (InterruptedException e) {
      Thread.currentThread().interrupt();
      throw new IllegalStateException("interrupted while waiting for a frame", e);
    }
    requireOpen();
  }

  private void requireOpen() {
    if (closed) {
      throw new IllegalStateException("figure " + number + " is closed");
    }
  }

  private void renderLoop() {
    while (true) {
      Offscreen job = null;
      boolean draw;
      synchronized (work) {
        while (!closed && !drawQueued && captures.isEmpty()) {
          try {
            work.wait();
          } catch (InterruptedException e) {
            return;
          }
        }
        if (closed) {
          return;
        }
        draw = drawQueued && !(captureTurn && !captures.isEmpty());
        if (draw) {
          drawQueued = false;
          captureTurn = true;
        } else {
          job = captures.peek();
          job.started = true;
          captureTurn = false;
        }
      }
      if (draw) {
        drawForView();
      } else {
        runCapture(job);
      }
    }
  }

  private void runCapture(Offscreen job) {
    Frame f = null;
    RuntimeException err = null;
    try {
      f = renderNow(model.state(), job.width, job.height);
    } catch (RuntimeException e) {
      err = e;
    }
    synchronized (work) {
      captures.remove(job);
      job.result = f;
      job.failure = err;
      job.done = true;
      work.notifyAll();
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
    }
    try {
      if (!full) {
        drawPreview(again);
        return;
      }
      Drawn before = last;
      Drawn d = drawCurrent();
      if (d == before && again) {
        synchronized (work) {
          redisplay = false;
        }
        deliver(d.frame(), d.version(), false);
      }
    } catch (RuntimeException e) {
      synchronized (work) {
        failure = e;
        failures++;
        work.notifyAll();
      }
      log.accept("figure " + number + ": drawing failed: " + e.getMessage());
      for (FrameListener l : frameListeners) {
        l.drawFailed(e);
      }
    }
  }

  /** Draws a reduced frame for the listeners, unless the current state is on screen already. */
  private void drawPreview(boolean again) {
    FigureState s = model.state();
    ViewSize z = size.get();
    long v = version(s, z);
    Drawn d = last;
    boolean full = d != null && d.version() == v;
    if (full || previewVersion == v) {
      if (full && again) {
        synchronized (work) {
          redisplay = false;
        }
        deliver(d.frame(), v, false);
      }
      return;
    }
    double scale = previewScale;
    int w = Math.max(1, (int) Math.round(z.width() * scale));
    int h = Math.max(1, (int) Math.round(z.height() * scale));
    Frame f = renderNow(s, w, h);
    previewVersion = v;
    deliver(f, v, true);
  }

  /** Draws the current state at the view size, unless drawn already (on the render thread). */
  private Drawn drawCurrent() {
    FigureState s = model.state();
    ViewSize z = size.get();
    long v = version(s, z);
    Drawn d = last;
    if (d != null && d.version() == v) {
      return d;
    }
    d = new Drawn(renderNow(s, z.width(), z.height()), v);
    synchronized (work) {
      last = d;
      redisplay = false;
      work.notifyAll();
    }
    deliver(d.frame(), v, false);
    return d;
  }

  private void deliver(Frame f, long v, boolean preview) {
    for (FrameListener l : frameListeners) {
      l.frameDrawn(f, v, preview);
    }
  }

  private Frame renderNow(FigureState s, int w, int h) {
    Scene scene = scene(s, w, h);
    if (scene == null) {
      double[] bg = s.view().bgColor();
      int packed = 0;
      for (double c : bg) {
        packed = (packed << 8) | (int) Math.round(c * 255);
      }
      int[] px = new int[w * h];
      Arrays.fill(px, packed);
      return new Frame(w, h, px);
    }
    return renderer.render(scene);
  }

  /** The scene of a state at a frame size, or null while it shows no image. */
  public static Scene scene(FigureState s, int w, int h) {
    Volume v = s.volume();
    if (v == null) {
      return null;
    }
    return new Scene(v, s.view(), s.render(), s.isShown("planeGrid"), w, h);
  }

  /**
   * What lies under a pixel of the render area (pixel centre at (x + 0.5, y + 0.5)), where its ray
   * meets the sampling plane, in the image's own voxel grid.
   *
   * @return the pick, or null while no image is shown
   */
  public PickResult pick(double x, double y) {
    FigureState s = model.state();
    ViewSize z = size.get();
    Volume v = s.volume();
    if (v == null) {
      return null;
    }
    Pick pick =
        ViewCamera.pick(v.sourceGeometry(), s.view(), z.width(), z.height(), x + 0.5, y + 0.5);
    if (pick == null || !pick.position().isFinite()) {
      return new PickResult(null, null, false, null);
    }
    double[] values = pick.inside() ? v.valuesAtSource(s.view().time(), pick.position()) : null;
    return new PickResult(pick.voxel(), pick.position().toArray(), pick.inside(), values);
  }

  /** Whether the UI element is shown (see {@link org.leversc.fiji.params.UiParams}). */
  public boolean isShown(String uiField) {
    return model.state().isShown(uiField);
  }

  public boolean isClosed() {
    return closed;
  }

  /** Stops the render thread (after the frame it draws) and releases the renderer. */
  @Override
  public void close() {
    synchronized (work) {
      if (closed) {
        return;
      }
      closed = true;
      for (Offscreen c : captures) {
        if (!c.started) {
          c.failure = new IllegalStateException("figure " + number + " is closed");
          c.done = true;
        }
      }
      work.notifyAll();
    }
    if (Thread.currentThread() != renderThread && renderThread.isAlive()) {
      try {
        renderThread.join(10_000);
      } catch (InterruptedException e) {
        Thread.currentThread().interrupt();
      }
    }
    renderer.close();
  }
}
