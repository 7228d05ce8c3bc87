package org.leversc.fiji.figure;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.function.Consumer;
import java.util.function.Function;
import java.util.function.Supplier;
import org.leversc.fiji.params.FigureState;
import org.leversc.fiji.render.BrickPlan;
import org.leversc.fiji.render.BrickSelection;
import org.leversc.fiji.render.Scene;
import org.leversc.fiji.volume.multires.Brick;
import org.leversc.fiji.volume.multires.BrickCache;
import org.leversc.fiji.volume.multires.BrickGrid;
import org.leversc.fiji.volume.multires.BrickKey;
import org.leversc.fiji.volume.multires.BrickView;
import org.leversc.fiji.volume.multires.MultiResolutionImage;

/**
 * The one place a figure plans the bricks of its frames (SPEC §2a): for a state and a frame size,
 * the selection (capped by what both the GPU pool and the RAM cache hold, one bytes-per-brick
 * formula, {@link BrickPlan#brickBytes}), the request to the image's cache nearest first, the
 * bricks loaded now, the sampling level, and the GPU budgets, as one {@link BrickPlan} that both
 * renderers draw. It also hears the bricks of the image shown as they arrive, so that incomplete
 * frames are drawn again, and reports bricks that fail. Nothing here waits for I/O; a frame planned
 * before every brick arrived is a preview.
 */
final class BrickPlanner {

  /** Failed bricks reported to the log per image; /info always has the summary. */
  private static final int FAILURES_LOGGED = 10;

  private final Function<FigureState, MultiResolutionImage> images;
  private final Consumer<String> log;
  private final AtomicInteger failures = new AtomicInteger();
  private final Consumer<BrickKey> listener = this::arrived;
  private volatile Runnable arrivals = () -> {};
  private final Runnable filled = () -> arrivals.run(); // a step of a filling preview
  private volatile MultiResolutionImage shown;

  /**
   * @param images the multiresolution image a state shows (null for an in-core state)
   * @param log hears bricks that could not be read
   */
  BrickPlanner(Function<FigureState, MultiResolutionImage> images, Consumer<String> log) {
    this.images = images;
    this.log = log;
  }

  /** Who hears that bricks of the image shown arrived (the render queue). */
  void onArrival(Runnable r) {
    arrivals = r;
  }

  /**
   * The scene of a state at a frame size, with its brick plan for a multiresolution image; null
   * where the state shows no image.
   */
  Scene scene(FigureState state, int width, int height) {
    Scene scene = Scene.of(state, width, height);
    MultiResolutionImage image = scene == null ? null : images.apply(state);
    return image == null ? scene : scene.withPlan(plan(scene, image));
  }

  /** The plan of a scene of an image: what is loaded of what it needs, and the budgets. */
  static BrickPlan plan(Scene scene, MultiResolutionImage image) {
    BrickCache cache = image.cache();
    long gpu = image.budgets().gpuBytes();
    // No more bricks than both caches hold: a frame needing more could never be complete.
    int cap =
        Math.min(
            BrickSelection.bricksWithin(gpu, scene.channels().size()),
            Math.max(1, cache.fullBricksWithin()));
    BrickSelection wanted = BrickSelection.select(scene, image.grid(), cap);
    int coarsest = image.grid().levels() - 1;
    List<BrickKey> load = wanted.without(coarsest).keys(); // the in-core volume holds it
    cache.request(load);
    List<Brick> loaded = new ArrayList<>(load.size());
    List<BrickKey> failed = new ArrayList<>();
    int waiting = 0;
    for (BrickKey k : load) {
      Brick b = cache.peek(k);
      if (b != null) {
        loaded.add(b);
      } else if (!cache.hasFailed(k)) {
        // Still coming. One that cannot be read is drawn from the volume instead, and counts as
        // settled also while a retry after its back-off reads it again.
        waiting++;
      } else {
        failed.add(k);
      }
    }
    // While a derived preview fills, the coarsest level's bricks the frame samples (and their
    // neighbours) must be in it; asking makes them the next the fill reads. A failed finer brick
    // is drawn from the preview too, so the coarsest bricks under it count as sampled.
    List<BrickKey> coarse = List.of();
    if (!image.previewFilled()) {
      coarse = new ArrayList<>(wanted.keys().stream().filter(k -> k.level() == coarsest).toList());
      for (BrickKey k : failed) {
        coarse.addAll(under(image.grid(), k, coarsest));
      }
    }
    boolean complete = image.previewReady(coarse) && waiting == 0;
    // A preview steps as finely as the finest brick it has (the coarsest level's step while it has
    // none), so that the first frames come at the cost of the coarse volume; the complete frame
    // steps as its finest chosen level says (SPEC §2a).
    int level = coarsest;
    if (complete) {
      level = Math.min(wanted.samplingLevel(), coarsest);
    } else {
      for (Brick b : loaded) {
        level = Math.min(level, b.key().level());
      }
    }
    BrickView view = new BrickView(image.grid(), loaded, level, complete);
    return new BrickPlan(view, gpu, image.budgets().uploadBytes());
  }

  /**
   * The bricks of a coarser level that hold a brick's region: the voxel edges of {@code k}'s level
   * scaled by the levels' voxel sizes, whole voxels outward.
   */
  static List<BrickKey> under(BrickGrid grid, BrickKey k, int coarser) {
    int[] lo = new int[3];
    int[] hi = new int[3];
    for (int a = 0; a < 3; a++) {
      double scale = grid.factor(k.level(), a) / grid.factor(coarser, a);
      int o = BrickGrid.origin(k, a);
      int end = Math.min(o + BrickGrid.SIZE, grid.level(k.level()).dim(a));
      int last = grid.bricks(coarser, a) - 1;
      lo[a] = Math.min(last, (int) Math.floor(o * scale) / BrickGrid.SIZE);
      hi[a] = Math.min(last, ((int) Math.ceil(end * scale) - 1) / BrickGrid.SIZE);
      hi[a] = Math.max(lo[a], hi[a]);
    }
    List<BrickKey> out = new ArrayList<>();
    for (int z = lo[2]; z <= hi[2]; z++) {
      for (int y = lo[1]; y <= hi[1]; y++) {
        for (int x = lo[0]; x <= hi[0]; x++) {
          out.add(new BrickKey(coarser, k.time(), x, y, z));
        }
      }
    }
    return out;
  }

  /** Whether a scene's plan has everything it needs: always for an in-core image. */
  static boolean complete(Scene scene) {
    return scene == null || scene.plan() == null || scene.plan().complete();
  }

  /**
   * After a change of the image shown: hears the bricks of the image the figure shows now (null for
   * none or an in-core one) and no longer those of the one it followed. {@code current} is read
   * under this planner's lock, so that changes heard out of order, on several threads, end with the
   * image of the last committed state.
   */
  synchronized void follow(Supplier<MultiResolutionImage> current) {
    MultiResolutionImage before = shown;
    MultiResolutionImage now = current.get();
    if (before == now) {
      return;
    }
    shown = now;
    failures.set(0);
    if (now != null) {
      now.cache().addListener(listener);
      now.addPreviewListener(filled);
    }
    if (before != null) {
      before.cache().removeListener(listener);
      before.removePreviewListener(filled);
    }
  }

  /** The image whose bricks this planner hears now, or null. */
  MultiResolutionImage followed() {
    return shown;
  }

  private void arrived(BrickKey k) {
    MultiResolutionImage image = shown;
    if (image != null && image.cache().state(k) == BrickCache.State.FAILED) {
      int n = failures.incrementAndGet();
      if (n <= FAILURES_LOGGED) {
        String why =
            image.cache().errors().stream()
                .filter(f -> f.key().equals(k))
                .map(f -> f.message())
                .findFirst()
                .orElse("brick " + k);
        log.accept("a brick could not be read (drawn from a coarser level there): " + why);
      } else if (n == FAILURES_LOGGED + 1) {
        log.accept("more bricks failed to load; /info says how many");
      }
    }
    arrivals.run();
  }
}
