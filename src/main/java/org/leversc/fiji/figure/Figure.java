package org.leversc.fiji.figure;

import java.util.IdentityHashMap;
import java.util.List;
import java.util.Map;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.LinkedBlockingQueue;
import java.util.concurrent.ThreadPoolExecutor;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicReference;
import java.util.function.Consumer;
import org.leversc.fiji.DaemonThreads;
import org.leversc.fiji.params.FigureModel;
import org.leversc.fiji.params.FigureState;
import org.leversc.fiji.render.Frame;
import org.leversc.fiji.render.RenderLimits;
import org.leversc.fiji.render.Renderer;
import org.leversc.fiji.volume.Volume;
import org.leversc.fiji.volume.VoxelSource;
import org.leversc.fiji.volume.multires.MultiResolutionImage;

/**
 * One figure: state → scheduler → renderer. Every change is an update of the figure's {@link
 * FigureModel}; the figure hears it and draws, on its own render thread and on demand, the state
 * current when each frame starts; its one {@link Renderer} turns that state's {@link Scene} into a
 * {@link Frame}.
 *
 * <p>Frames are keyed on {@link #version()}, the state's version plus the number of resizes, so
 * {@link #drawComplete()} is exact. They are drawn at {@link #viewWidth()}×{@link #viewHeight()},
 * and a window shows those very frames ({@link FrameListener}): what is on screen, what {@code
 * /screenCap} returns and what {@code /drawComplete} speaks of are one frame. While the user drags,
 * {@link #setPreviewScale} makes the window's frames coarser; captures and {@code drawComplete}
 * always mean the full-resolution frame. Every frame handed out is the caller's own copy.
 */
public final class Figure implements AutoCloseable {

  /** Largest side of an offscreen capture (SPEC §6), further limited by the renderer. */
  public static final int MAX_CAPTURE_SIZE = 8192;

  /** Offscreen captures of distinct sizes that may wait at once; more are refused. */
  public static final int MAX_QUEUED_CAPTURES = 4;

  /**
   * How long a capture waits for its frame before giving up (and being dropped); an offscreen
   * capture that has started drawing is waited for to its end, which {@link #MAX_CAPTURE_RENDER_MS}
   * bounds.
   */
  public static final long CAPTURE_TIMEOUT_MS = 120_000;

  /**
   * The longest an offscreen capture may take to draw: one predicted to take more than twice this
   * is refused before it starts, and one drawing longer (or on course, early on, to take more than
   * twice this) is stopped, each with a {@link CaptureTooCostlyException} naming a size that fits.
   */
  public static final long MAX_CAPTURE_RENDER_MS = 60_000;

  /** How long after the last {@link #preview()} the drag counts as resting (refined frame). */
  public static final long PREVIEW_REST_MS = 200;

  private final int number;
  private final String title;
  private final Renderer renderer;
  private final FigureModel model = new FigureModel();
  private final Consumer<String> log;
  private final List<ChangeListener> listeners = new CopyOnWriteArrayList<>();
  private final RenderQueue queue;
  private final BrickPlanner planner;

  /**
   * The multiresolution images this figure owns, by the coarsest-level volume a state shows them
   * through (identity): the one shown, and one being shown while its state is committed. Guarded by
   * itself. States hold only values; the images, which own loaders and caches, are held here.
   */
  private final Map<Volume, MultiResolutionImage> images = new IdentityHashMap<>();

  /**
   * Closes replaced images. Closing joins the brick loaders, which may wait on disk or network I/O,
   * so it never runs on the thread that committed the change (an HTTP or Swing event thread).
   */
  private final ExecutorService closer;

  /** The render area's size; {@code generation} counts resizes. */
  private record ViewSize(int width, int height, long generation) {}

  private final AtomicReference<ViewSize> size;

  private volatile boolean windowShown;

  /** Tests: runs as the figure hears an image change, before the planner follows it. */
  volatile Consumer<FigureState> imageChangeHeard = s -> {};

  /**
   * @param number figure number (its port is 3000 + number)
   * @param title the figure's title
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
    this.log = log;
    this.size = new AtomicReference<>(new ViewSize(viewWidth, viewHeight, 0));
    this.planner = new BrickPlanner(this::multiResolution, log);
    this.queue = new RenderQueue("figure " + number, renderer, this::target, planner::scene, log);
    planner.onArrival(queue::bricksArrived);
    ThreadPoolExecutor c =
        new ThreadPoolExecutor(
            1,
            1,
            10,
            TimeUnit.SECONDS,
            new LinkedBlockingQueue<>(),
            DaemonThreads.named("figure " + number + "-image-closer"));
    c.allowCoreThreadTimeOut(true); // no thread while there is nothing to close
    this.closer = c;
    model.addListener(
        (before, now, what) -> {
          if (before.volume() != now.volume()) {
            MultiResolutionImage old = release(before.volume());
            imageChangeHeard.accept(now);
            // Changes committed on several threads may be heard out of order: the planner follows
            // what the state says now, not this change's image, so the last commit always wins.
            planner.follow(this::multiResolution);
            if (old != null) {
              closeLater(old);
            }
          }
          changed();
        });
  }

  /**
   * The multiresolution image the current state shows, or null for an in-core image. The figure
   * owns it: do not close it.
   */
  public MultiResolutionImage multiResolution() {
    return multiResolution(model.state());
  }

  /** The multiresolution image a state of this figure shows, or null. */
  MultiResolutionImage multiResolution(FigureState s) {
    if (!s.isMultiResolution()) {
      return null;
    }
    synchronized (images) {
      return images.get(s.volume());
    }
  }

  /**
   * For {@code /info} and the window: how many bricks of the multiresolution image a state shows
   * failed to load and the first failure's message, or null where none did (or it is in core).
   */
  public String brickErrors(FigureState s) {
    MultiResolutionImage image = multiResolution(s);
    return image == null ? null : image.errorSummary();
  }

  /**
   * For {@code /info}: the share of the in-core preview of the multiresolution image a state shows
   * that is filled, 0…1 (1 once full, where it was read at open, or for an in-core image).
   */
  public double previewFilled(FigureState s) {
    MultiResolutionImage image = multiResolution(s);
    return image == null ? 1 : image.previewFraction();
  }

  /** Forgets the image shown through a volume; returns it, or null where none was. */
  private MultiResolutionImage release(Volume v) {
    if (v == null) {
      return null;
    }
    synchronized (images) {
      return images.remove(v);
    }
  }

  /** Closes an image on the figure's closer thread, off every request and event thread. */
  private void closeLater(MultiResolutionImage image) {
    try {
      closer.execute(image::close);
    } catch (java.util.concurrent.RejectedExecutionException e) {
      // The figure closed meanwhile and closes what it holds itself.
      DaemonThreads.of(image::close, "figure " + number + "-image-closer").start();
    }
  }

  /** The state and view size to draw now, read together. */
  private RenderQueue.Target target() {
    FigureState s = model.state();
    ViewSize z = size.get();
    return new RenderQueue.Target(s, z.width(), z.height(), s.version() + z.generation());
  }

  public int number() {
    return number;
  }

  public String title() {
    return title;
  }

  /** Whether a window shows this figure on a screen (set by the window; {@code /info} says it). */
  public boolean windowShown() {
    return windowShown;
  }

  /** Said by a window as it opens on this figure (true) and closes (false). */
  public void setWindowShown(boolean shown) {
    windowShown = shown;
  }

  /** Passes a note for the user to the figure's log (e.g. fields a request ignored). */
  public void note(String message) {
    log.accept("figure " + number + ": " + message);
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
    ViewSize before = size.get();
    if (before.width() != width || before.height() != height) {
      size.updateAndGet(o -> new ViewSize(width, height, o.generation() + 1));
      changed();
    }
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
    Volume v = renderer.limits().load(source);
    if (v.note() != null) {
      log.accept("figure " + number + ": " + v.note());
    }
    model.update(s -> s.withImage(v, link));
    return v;
  }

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
    return TimePoints.show(model, renderer.limits(), one, t, frames);
  }

  /** What this figure's renderer can hold and draw. */
  public RenderLimits renderLimits() {
    return renderer.limits();
  }

  /**
   * Shows a multiresolution image (SPEC §2a): its coarsest level at once, finer bricks as they
   * load. The figure owns the image from here and closes it, on a thread of its own, once another
   * image replaces it or the figure closes: this call never waits for a loader.
   */
  public void show(MultiResolutionImage image, FigureState.ImageLink link) {
    synchronized (images) {
      images.put(image.volume(), image); // before the commit: every frame of the state finds it
    }
    List<int[]> levels = image.resolutionLevels();
    try {
      model.update(s -> s.withImage(image.volume(), link, levels));
    } catch (RuntimeException | Error e) {
      release(image.volume());
      closeLater(image);
      throw e;
    }
    if (isClosed() && release(image.volume()) != null) {
      closeLater(image); // the figure closed meanwhile: nobody will show it
      return;
    }
    log.accept("figure " + number + ": " + image.summary());
  }

  /** Tells the listeners (a window draws for them); nothing is drawn unless someone asks. */
  private void changed() {
    for (ChangeListener l : listeners) {
      l.figureChanged();
    }
  }

  public void addChangeListener(ChangeListener l) {
    listeners.add(l);
  }

  public void removeChangeListener(ChangeListener l) {
    listeners.remove(l);
  }

  public void addFrameListener(FrameListener l) {
    queue.frameListeners.add(l);
  }

  public void removeFrameListener(FrameListener l) {
    queue.frameListeners.remove(l);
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
    queue.setPreviewScale(scale);
  }

  public double previewScale() {
    return queue.previewScale();
  }

  /**
   * The user drags (in the window, or in the browser view through its route): frames for the
   * listeners become previews whose resolution and sample step adapt, frame by frame, so that they
   * keep coming at the preview rate ({@link #setPreviewRate}, 15 a second by default) whatever the
   * volume and the machine. Call it with each change of the drag; once none has come for {@value
   * #PREVIEW_REST_MS} ms, or at {@link #endPreview()}, the full frame is drawn and handed to the
   * listeners (never skipped). Previews do not count as drawn: {@link #drawComplete()} and captures
   * always mean the full frame.
   */
  public void preview() {
    queue.preview();
  }

  /**
   * A preview for a view of {@code width}×{@code height} shown elsewhere, e.g. the browser view
   * while the user drags there: as {@link #preview()} (it counts as a preview request), drawn
   * offscreen at the resolution and sample step the preview budget picks for the preview rate, so
   * the frame is smaller than asked for and is to be scaled up. Its drawing time steers the next.
   *
   * @param stillWanted as for {@link #screenCap(int, int, java.util.function.BooleanSupplier)}
   */
  public Capture previewCapture(
      int width, int height, java.util.function.BooleanSupplier stillWanted) {
    if (width < 1 || height < 1 || width > MAX_CAPTURE_SIZE || height > MAX_CAPTURE_SIZE) {
      throw new IllegalArgumentException(
          "width and height must be 1…" + MAX_CAPTURE_SIZE + ", got " + width + "×" + height);
    }
    return queue.previewCapture(width, height, stillWanted);
  }

  /** The drag ended (the button was released): the full frame follows at once. */
  public void endPreview() {
    queue.endPreview();
  }

  /** Whether frames for the listeners are budgeted previews now ({@link #preview()}). */
  public boolean previewing() {
    return queue.previewing();
  }

  /** Sets the previews a second that {@link #preview()} keeps to (15 by default). */
  public void setPreviewRate(double perSecond) {
    queue.setPreviewRate(perSecond);
  }

  public double previewRate() {
    return queue.previewRate();
  }

  /** As {@link #requestDraw()}, and the frame goes to the listeners even where already drawn. */
  public void requestRedisplay() {
    queue.requestRedisplay();
  }

  /** Schedules a redraw of the current state unless one is already waiting. */
  public void requestDraw() {
    queue.requestDraw();
  }

  /** The number of changes accepted so far (state versions and resizes). */
  public long version() {
    return target().version();
  }

  /**
   * True once the frame of every change accepted so far has been drawn. Frames are drawn on demand:
   * asking while one is outstanding schedules it (so pollers, as the LEVERSC clients are, see true
   * shortly), and nothing is drawn for changes nobody looks at.
   */
  public boolean drawComplete() {
    return queue.drawComplete();
  }

  /**
   * As {@link #drawComplete()}, but waits up to {@code maxWaitMillis} for the outstanding frame
   * before answering false, so that pollers make few round trips.
   */
  public boolean drawComplete(long maxWaitMillis) {
    return queue.drawComplete(maxWaitMillis);
  }

  /**
   * The current view as shown, reflecting every change accepted before the call: a copy of the
   * frame already drawn, or of the one drawn now.
   *
   * @throws IllegalStateException where drawing fails, the figure closes, or no frame comes within
   *     {@value #CAPTURE_TIMEOUT_MS} ms
   */
  public Frame capture() {
    return queue.capture().frame();
  }

  /**
   * As {@link #capture()}, for a multiresolution image waiting for the bricks of the complete frame
   * (SPEC §2a): up to the capture timeout, after which the latest preview answers, marked so.
   */
  public Capture screenCap() {
    return queue.capture();
  }

  /** As {@link #capture(int, int)}, waiting for the complete frame as {@link #screenCap()} does. */
  public Capture screenCap(int width, int height) {
    return screenCap(width, height, () -> true);
  }

  /**
   * As {@link #screenCap(int, int)}, for a caller that may go away: {@code stillWanted} is asked
   * every 50 ms while the capture waits or is drawn, and once it says false the capture is dropped
   * (stopped where it is drawn, unless another caller shares it) and the call fails.
   *
   * @throws java.util.concurrent.CancellationException once {@code stillWanted} said false
   * @throws CaptureTooCostlyException where the capture would take longer to draw than {@link
   *     #MAX_CAPTURE_RENDER_MS}
   */
  public Capture screenCap(int width, int height, java.util.function.BooleanSupplier stillWanted) {
    return width == viewWidth() && height == viewHeight()
        ? queue.capture()
        : queue.capture(width, height, stillWanted);
  }

  /**
   * As {@link #screenCap(int, int)}, but always offscreen, even at the view's size, so that it
   * never draws the view's frame: a browser view's frames, which have the page's size whatever the
   * view's.
   */
  public Capture offscreenCap(int width, int height) {
    return queue.capture(width, height, () -> true);
  }

  /**
   * The current state rendered offscreen at a given size, as the caller's own frame. It waits its
   * turn behind the view's frames and at most {@value #MAX_QUEUED_CAPTURES} other sizes; identical
   * requests share one rendering.
   *
   * @throws IllegalArgumentException where the size exceeds the renderer's limit
   * @throws FigureBusyException where too many other captures wait already
   */
  public Frame capture(int width, int height) {
    return screenCap(width, height).frame();
  }

  /**
   * What lies under a pixel of the render area (pixel centre at (x + 0.5, y + 0.5)), where its ray
   * meets the sampling plane, in the image's own voxel grid; null while no image is shown.
   */
  public PickResult pick(double x, double y) {
    RenderQueue.Target t = target();
    return PickResult.of(
        t.state(), multiResolution(t.state()), t.width(), t.height(), x + 0.5, y + 0.5);
  }

  /**
   * What lies under a pixel of a frame of the current state drawn at {@code width}×{@code height}
   * (for pages and scripts whose frames have their own size); null while no image is shown.
   */
  public PickResult pick(int width, int height, double x, double y) {
    FigureState s = state();
    return PickResult.of(s, multiResolution(s), width, height, x + 0.5, y + 0.5);
  }

  /** The multiresolution image whose bricks the planner hears (for tests). */
  MultiResolutionImage followedImage() {
    return planner.followed();
  }

  /** Shortens how long captures wait, for tests. */
  void setCaptureTimeout(long ms) {
    queue.setCaptureTimeout(ms);
  }

  /** Shortens how long an offscreen capture may take to draw, for tests. */
  void setCaptureRenderLimit(long ms) {
    queue.setCaptureRenderLimit(ms);
  }

  /**
   * How long previewing outlasts the last preview request, instead of {@value #PREVIEW_REST_MS} ms
   * (for tests that ask whether a figure previews, which must not depend on how fast it drew).
   */
  void setPreviewRestMs(long ms) {
    queue.setPreviewRestMs(ms);
  }

  /** Offscreen captures waiting or being drawn (for tests). */
  int capturesQueued() {
    return queue.capturesQueued();
  }

  /** Offscreen captures being drawn now (for tests). */
  int capturesDrawing() {
    return queue.capturesDrawing();
  }

  /**
   * The version of the last frame drawn for the view, complete or a preview of half-loaded bricks,
   * or −1 (for tests that must know a frame exists before a capture with a short timeout).
   */
  long drawnVersion() {
    return queue.drawnVersion();
  }

  /** Callers waiting for a capture's frame (for tests, which wait on it rather than sleep). */
  int callersWaiting() {
    return queue.callersWaiting();
  }

  public boolean isClosed() {
    return queue.isClosed();
  }

  /**
   * Stops the render thread (after the frame it draws) and releases the renderer; the images the
   * figure owns are closed on its closer thread, so this never waits for a loader either.
   */
  @Override
  public void close() {
    if (queue.close()) {
      renderer.close();
      List<MultiResolutionImage> held;
      synchronized (images) {
        held = List.copyOf(images.values());
        images.clear();
      }
      for (MultiResolutionImage image : held) {
        closeLater(image);
      }
      closer.shutdown(); // runs what was handed to it, then its thread ends
    }
  }
}
