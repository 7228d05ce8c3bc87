package org.leversc.fiji.figure;

import java.util.concurrent.CompletableFuture;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.concurrent.atomic.AtomicLong;
import java.util.function.Consumer;
import org.leversc.fiji.math.Camera;
import org.leversc.fiji.math.Pick;
import org.leversc.fiji.math.SamplingPlane;
import org.leversc.fiji.math.Vec3;
import org.leversc.fiji.params.ParameterModel;
import org.leversc.fiji.params.UiParams;
import org.leversc.fiji.params.ViewParams;
import org.leversc.fiji.render.Frame;
import org.leversc.fiji.render.RenderLimits;
import org.leversc.fiji.render.Renderer;
import org.leversc.fiji.render.Scene;
import org.leversc.fiji.volume.LoadOptions;
import org.leversc.fiji.volume.Volume;
import org.leversc.fiji.volume.VolumeLoader;
import org.leversc.fiji.volume.VoxelSource;

/**
 * One figure: the image it shows, its parameters and its renderer. All rendering runs on the
 * figure's own render thread, one frame at a time, so captures, interactive redraws and parameter
 * writes from many threads never meet inside the renderer.
 *
 * <p>Every accepted change (a parameter update, a new image) counts as one version; {@link
 * #drawComplete()} is true once the frame for the latest version has been drawn. Frames are drawn
 * at {@link #viewWidth()}×{@link #viewHeight()} by the figure's one renderer, and a window shows
 * those very frames ({@link FrameListener}): what is on screen, what {@code /screenCap} returns and
 * what {@code /drawComplete} speaks of are one frame, and the image is on the GPU once. While the
 * user drags, {@link #setPreviewScale} makes the window's frames coarser; captures and {@code
 * drawComplete} always mean the full-resolution frame.
 */
public final class Figure implements AutoCloseable {

  /** Largest side of an offscreen capture (SPEC §6), further limited by the renderer. */
  public static final int MAX_CAPTURE_SIZE = 8192;

  private final int number;
  private final String title;
  private final Renderer renderer;
  private final ParameterModel params = ParameterModel.empty();
  private final ExecutorService renderThread;
  private final AtomicLong version = new AtomicLong();
  private final AtomicBoolean drawQueued = new AtomicBoolean();
  private final Consumer<String> log;
  private final java.util.List<ChangeListener> listeners =
      new java.util.concurrent.CopyOnWriteArrayList<>();
  private volatile Volume volume;
  private volatile long drawnVersion = 0;
  private final Object drawn = new Object();

  /** A frame and the version it shows. */
  private record Drawn(Frame frame, long version) {}

  /** The last full frame drawn at the view size, or null. */
  private volatile Drawn last;

  /**
   * When drawComplete or a capture was last asked for (System.nanoTime). Changes within {@link
   * #WATCH_NANOS} of it are drawn at once, so the frame is under way while the client's next
   * request travels; otherwise only a window (or the next poll) asks for frames, and a figure
   * nobody looks at draws nothing.
   */
  private static final long WATCH_NANOS = 1_000_000_000L;

  private volatile long watchedAt = System.nanoTime() - 2 * WATCH_NANOS; // not watched yet

  private final java.util.List<FrameListener> frameListeners =
      new java.util.concurrent.CopyOnWriteArrayList<>();
  private volatile double previewScale = 1;
  private volatile long previewVersion = -1;

  /** Set by those who need the full frame (pollers, captures) over a preview. */
  private final AtomicBoolean fullWanted = new AtomicBoolean();

  /** Set by a window that needs the current frame again, even where it is already drawn. */
  private final AtomicBoolean redisplay = new AtomicBoolean();

  private volatile int viewWidth;
  private volatile int viewHeight;
  private volatile boolean closed;

  /**
   * @param number figure number (its port is 3000 + number)
   * @param title window title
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
    this.number = number;
    this.title = title;
    this.renderer = renderer;
    this.viewWidth = viewWidth;
    this.viewHeight = viewHeight;
    this.log = log;
    this.renderThread = daemonThread("figure-" + number + "-render");
    params.addListener(c -> changed());
  }

  private static ExecutorService daemonThread(String name) {
    return Executors.newSingleThreadExecutor(
        r -> {
          Thread t = new Thread(r, name);
          t.setDaemon(true);
          return t;
        });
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

  /** The parameters; writes to it are picked up and drawn. */
  public ParameterModel params() {
    return params;
  }

  /** The image shown, or null while the figure is empty. */
  public Volume volume() {
    return volume;
  }

  public int viewWidth() {
    return viewWidth;
  }

  public int viewHeight() {
    return viewHeight;
  }

  /** Resizes the render area (the window does this as it is resized). */
  public void setViewSize(int width, int height) {
    if (width < 1 || height < 1) {
      throw new IllegalArgumentException("view size must be at least 1×1");
    }
    viewWidth = width;
    viewHeight = height;
    changed();
  }

  /**
   * Loads and shows an image, fitted to the renderer's limits. The image shown before stays where
   * the source is refused.
   *
   * @throws IllegalArgumentException where the image has more channels than the renderer shows
   */
  public Volume show(VoxelSource source) {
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
    synchronized (this) {
      volume = v;
      params.replaceImage(v);
    }
    return v;
  }

  private final Object timePoints = new Object();

  /**
   * Shows one time point of an image of {@code frames} time points ({@code /loadfig?time=t}): where
   * the image shown has the same dimensions, channels, format and number of time points, point t is
   * replaced (ranges widen where it needs it, render levels keep their raw values); otherwise time
   * 0 starts a new image, its other points blank until they are sent. The image shown before stays
   * where the point is refused.
   *
   * @throws IllegalArgumentException naming what disagrees
   */
  public Volume showTimePoint(VoxelSource one, int t, int frames) {
    if (t >= frames) {
      throw new IllegalArgumentException(
          "time "
              + t
              + " is outside the header's NumberOfFrames "
              + frames
              + " (0…"
              + (frames - 1)
              + ")");
    }
    synchronized (timePoints) { // one replacement at a time, so none is lost
      Volume cur;
      synchronized (this) {
        cur = volume;
      }
      String differs = cur == null ? "no image is shown" : TimePoints.mismatch(cur, one, frames);
      if (differs != null) {
        if (t != 0) {
          throw new IllegalArgumentException(
              "time="
                  + t
                  + " replaces a time point of the image shown, but "
                  + differs
                  + "; time=0 starts a new image");
        }
        RenderLimits lim = renderer.limits();
        if (one.channels() > lim.maxChannels()) {
          throw new IllegalArgumentException(
              "the image has "
                  + one.channels()
                  + " channels; the renderer shows at most "
                  + lim.maxChannels());
        }
        Volume v =
            VolumeLoader.loadFirstOf(
                one,
                frames,
                LoadOptions.DEFAULT.withLimits(lim.maxTextureSize(), lim.maxVolumeBytes()));
        synchronized (this) {
          volume = v;
          params.replaceImage(v);
        }
        return v;
      }
      Volume v = VolumeLoader.replaceFrame(cur, one, t);
      java.util.List<org.leversc.fiji.params.ChannelParams> levels =
          TimePoints.relevel(params.render(), cur, v);
      synchronized (this) {
        volume = v;
        if (levels != null) {
          params.setRender(levels);
        }
      }
      changed();
      return v;
    }
  }

  private void changed() {
    version.incrementAndGet();
    if (System.nanoTime() - watchedAt < WATCH_NANOS) {
      // A client polls this figure: start the frame now, while its next request is on the way.
      requestDraw();
    }
    ChangeListener[] ls = listeners.toArray(new ChangeListener[0]);
    for (ChangeListener l : ls) {
      l.figureChanged();
    }
  }

  /** Hears of every accepted change (parameters, image, view size); called on any thread. */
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
     * @param frame the frame, at the view size or, for a preview, smaller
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
    redisplay.set(true);
    requestDraw();
  }

  /** Schedules a redraw of the current state unless one is already waiting. */
  public void requestDraw() {
    if (closed || !drawQueued.compareAndSet(false, true)) {
      return;
    }
    renderThread.execute(
        () -> {
          drawQueued.set(false);
          try {
            boolean full = fullWanted.getAndSet(false) || previewScale >= 1;
            if (!full) {
              drawPreview();
            } else {
              Drawn before = last;
              Drawn d = drawCurrent();
              if (d == before && redisplay.getAndSet(false)) {
                deliver(d.frame(), d.version(), false);
              }
            }
          } catch (RuntimeException e) {
            log.accept("figure " + number + ": drawing failed: " + e.getMessage());
            for (FrameListener l : frameListeners) {
              l.drawFailed(e);
            }
          }
        });
  }

  /** Draws a reduced frame for the listeners, unless the current state is on screen already. */
  private void drawPreview() {
    long v = version.get();
    Drawn d = last;
    boolean full = d != null && d.version() == v;
    if (full || previewVersion == v) {
      if (full && redisplay.getAndSet(false)) {
        deliver(d.frame(), v, false);
      }
      return;
    }
    double s = previewScale;
    int w = Math.max(1, (int) Math.round(viewWidth * s));
    int h = Math.max(1, (int) Math.round(viewHeight * s));
    Frame f = renderNow(w, h);
    previewVersion = v;
    deliver(f, v, true);
  }

  private void deliver(Frame f, long v, boolean preview) {
    for (FrameListener l : frameListeners) {
      l.frameDrawn(f, v, preview);
    }
  }

  /** The number of changes accepted so far (parameters, image, view size). */
  public long version() {
    return version.get();
  }

  /**
   * True once the frame of every change accepted so far has been drawn. Frames are drawn on demand:
   * asking while one is outstanding schedules it (so pollers, as the LEVERSC clients are, see true
   * shortly), and nothing is drawn for changes nobody looks at.
   */
  public boolean drawComplete() {
    watchedAt = System.nanoTime();
    if (drawnVersion == version.get()) {
      return true;
    }
    fullWanted.set(true);
    requestDraw();
    return false;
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
    synchronized (drawn) {
      while (drawnVersion != version.get()) {
        long left = (deadline - System.nanoTime()) / 1_000_000;
        if (left <= 0) {
          return false;
        }
        try {
          drawn.wait(left);
        } catch (InterruptedException e) {
          Thread.currentThread().interrupt();
          return false;
        }
      }
    }
    return true;
  }

  /** Renders the current state at the view size (on the render thread). */
  private Drawn drawCurrent() {
    long v = version.get();
    Drawn d = last;
    if (d != null && d.version() == v) {
      return d;
    }
    Frame f = renderNow(viewWidth, viewHeight);
    d = new Drawn(f, v);
    last = d;
    synchronized (drawn) {
      drawnVersion = v;
      drawn.notifyAll();
    }
    redisplay.set(false);
    deliver(f, v, false);
    return d;
  }

  /** The full frame of the current state: the one drawn already, or drawn now. */
  private Drawn current() {
    Drawn d = last;
    if (d != null && d.version() == version.get() && !closed) {
      return d; // no need to queue behind the render thread
    }
    return onRenderThread(this::drawCurrent);
  }

  private Frame renderNow(int w, int h) {
    Scene s = scene(w, h);
    if (s == null) {
      ViewParams view = params.view();
      double[] bg = view.bgColor();
      int packed = 0;
      for (double c : bg) {
        packed = (packed << 8) | (int) Math.round(c * 255);
      }
      int[] px = new int[w * h];
      java.util.Arrays.fill(px, packed);
      return new Frame(w, h, px);
    }
    return renderer.render(s);
  }

  /** The scene for the current state at a frame size, or null while no image is shown. */
  public synchronized Scene scene(int w, int h) {
    Volume v = volume;
    if (v == null) {
      return null;
    }
    ParameterModel.Snapshot p = params.snapshot();
    return new Scene(v, p.view(), p.render(), p.ui().isShown("planeGrid"), w, h);
  }

  /** The current view as shown, reflecting every change accepted before the call. */
  public Frame capture() {
    watchedAt = System.nanoTime();
    return current().frame();
  }

  /**
   * The current state rendered offscreen at a given size.
   *
   * @throws IllegalArgumentException where the size exceeds the renderer's limit
   */
  public Frame capture(int width, int height) {
    int max = Math.min(MAX_CAPTURE_SIZE, renderer.limits().maxFrameSize());
    if (width < 1 || height < 1 || width > max || height > max) {
      throw new IllegalArgumentException(
          "width and height must be 1…" + max + ", got " + width + "×" + height);
    }
    if (width == viewWidth && height == viewHeight) {
      return capture();
    }
    return onRenderThread(() -> renderNow(width, height));
  }

  private <T> T onRenderThread(java.util.function.Supplier<T> work) {
    if (closed) {
      throw new IllegalStateException("figure " + number + " is closed");
    }
    CompletableFuture<T> f = CompletableFuture.supplyAsync(work, renderThread);
    try {
      return f.get();
    } catch (InterruptedException e) {
      Thread.currentThread().interrupt();
      throw new IllegalStateException("interrupted while rendering", e);
    } catch (ExecutionException e) {
      if (e.getCause() instanceof RuntimeException re) {
        throw re;
      }
      throw new IllegalStateException(e.getCause());
    }
  }

  /**
   * What lies under a pixel of the render area (pixel centre at (x + 0.5, y + 0.5)), where its ray
   * meets the sampling plane, in the image's own voxel grid.
   *
   * @return the pick, or null while no image is shown
   */
  public PickResult pick(double x, double y) {
    Volume v;
    ParameterModel.Snapshot p;
    synchronized (this) {
      v = volume;
      p = params.snapshot();
    }
    if (v == null) {
      return null;
    }
    ViewParams view = p.view();
    double[] pan = view.pan();
    Camera cam =
        new Camera(
            v.sourceGeometry(),
            view.rotation(),
            view.zoom(),
            pan[0],
            pan[1],
            viewWidth,
            viewHeight);
    SamplingPlane plane = new SamplingPlane(cam, v.sourceGeometry(), Vec3.of(view.planeCenter()));
    Pick pick = Pick.at(cam, plane, v.sourceGeometry(), x + 0.5, y + 0.5);
    if (pick == null) {
      return new PickResult(null, null, false, null, null, view.time());
    }
    double[] values = pick.inside() ? v.valuesAtSource(view.time(), pick.position()) : null;
    double[] raw = pick.inside() ? v.rawAtSource(view.time(), pick.position()) : null;
    return new PickResult(
        pick.voxel(), pick.position().toArray(), pick.inside(), values, raw, view.time());
  }

  /** Whether the UI element is shown (see {@link UiParams}). */
  public boolean isShown(String uiField) {
    return params.ui().isShown(uiField);
  }

  public boolean isClosed() {
    return closed;
  }

  /** Stops the render thread and releases the renderer. */
  @Override
  public void close() {
    if (closed) {
      return;
    }
    closed = true;
    renderThread.shutdown();
    try {
      renderThread.awaitTermination(10, java.util.concurrent.TimeUnit.SECONDS);
    } catch (InterruptedException e) {
      Thread.currentThread().interrupt();
    }
    renderer.close();
  }
}
