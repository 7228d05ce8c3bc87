package org.leversc.fiji.figure;

import java.util.ArrayList;
import java.util.List;
import org.leversc.fiji.params.FigureState;
import org.leversc.fiji.render.BrickSelection;
import org.leversc.fiji.render.Scene;
import org.leversc.fiji.volume.multires.Brick;
import org.leversc.fiji.volume.multires.BrickCache;
import org.leversc.fiji.volume.multires.BrickKey;
import org.leversc.fiji.volume.multires.BrickView;
import org.leversc.fiji.volume.multires.MultiResolutionImage;

/**
 * The bricks a frame of a multiresolution image draws (SPEC §2a): the selection for the frame's
 * view and size, requested from the image's cache nearest first, and whatever of it is loaded now.
 * Nothing here waits for I/O; a frame drawn before every brick arrived is a preview.
 */
final class BrickFrames {

  private BrickFrames() {}

  /**
   * The scene with the bricks loaded so far, or the scene itself for an in-core image.
   *
   * @param gpuBudget bytes the renderer's brick pool holds, which bounds the selection
   */
  static Scene of(FigureState state, Scene scene, long gpuBudget) {
    MultiResolutionImage image = state.multiResolution();
    if (image == null || scene == null) {
      return scene;
    }
    BrickCache cache = image.cache();
    // No more bricks than both caches hold: a frame needing more could never be complete.
    int cap =
        Math.min(
            BrickSelection.bricksWithin(gpuBudget, scene.channels().size()),
            Math.max(1, cache.fullBricksWithin()));
    BrickSelection wanted = BrickSelection.select(scene, image.grid(), cap);
    int coarsest = image.grid().levels() - 1;
    List<BrickKey> load = new ArrayList<>();
    for (BrickKey k : wanted.keys()) {
      if (k.level() < coarsest) { // the coarsest level is the in-core volume
        load.add(k);
      }
    }
    cache.request(load);
    List<Brick> loaded = new ArrayList<>(load.size());
    boolean complete = true;
    for (BrickKey k : load) {
      Brick b = cache.peek(k);
      if (b != null) {
        loaded.add(b);
      } else if (cache.state(k) != BrickCache.State.FAILED) {
        complete = false; // a brick that cannot be read is drawn from the volume instead
      }
    }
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
    return scene.withBricks(new BrickView(image.grid(), loaded, level, complete));
  }

  /** Whether a scene drew everything it needs: always for an in-core image. */
  static boolean complete(Scene scene) {
    return scene == null || scene.bricks() == null || scene.bricks().complete();
  }
}
