package org.leversc.fiji.figure;

import java.io.IOException;
import java.util.ArrayList;
import java.util.List;
import org.leversc.fiji.params.FigureState;
import org.leversc.fiji.render.BrickSelection;
import org.leversc.fiji.render.CpuRenderer;
import org.leversc.fiji.render.Frame;
import org.leversc.fiji.render.Overlays;
import org.leversc.fiji.render.Scene;
import org.leversc.fiji.volume.multires.Brick;
import org.leversc.fiji.volume.multires.BrickView;
import org.leversc.fiji.volume.multires.MultiResolutionImage;

/** The oracle of the out-of-core figure tests: a state's frame with every brick it needs loaded. */
final class EveryBrickLoaded {

  private EveryBrickLoaded() {}

  /** The bricks finer than the in-core level that the state's frame selects, each loaded. */
  static List<Brick> bricks(FigureState s, MultiResolutionImage image, int w, int h)
      throws IOException {
    return load(BrickSelection.select(Scene.of(s, w, h), image.grid(), 10_000), image, false);
  }

  /** The frame the state draws with the preview as it is and every brick it selects loaded. */
  static Frame frame(FigureState s, MultiResolutionImage image, int w, int h) throws IOException {
    return draw(s, image, w, h, false);
  }

  /**
   * As {@link #frame}, leaving out bricks that fail to load: the figure draws those parts from the
   * in-core volume.
   */
  static Frame frameWithoutFailed(FigureState s, MultiResolutionImage image, int w, int h)
      throws IOException {
    return draw(s, image, w, h, true);
  }

  private static Frame draw(
      FigureState s, MultiResolutionImage image, int w, int h, boolean withoutFailed)
      throws IOException {
    Scene scene = Scene.of(s, w, h);
    BrickSelection sel = BrickSelection.select(scene, image.grid(), 10_000);
    List<Brick> bricks = load(sel, image, withoutFailed);
    Scene full = scene.withBricks(new BrickView(image.grid(), bricks, sel.samplingLevel(), true));
    try (CpuRenderer cpu = new CpuRenderer(2)) {
      return Overlays.draw(cpu.render(full), s);
    }
  }

  private static List<Brick> load(
      BrickSelection sel, MultiResolutionImage image, boolean withoutFailed) throws IOException {
    List<Brick> bricks = new ArrayList<>();
    for (var k : sel.keys()) {
      if (k.level() < image.grid().levels() - 1) {
        try {
          bricks.add(image.cache().load(k));
        } catch (IOException e) {
          if (!withoutFailed) {
            throw e;
          }
        }
      }
    }
    return bricks;
  }
}
