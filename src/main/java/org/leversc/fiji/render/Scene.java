package org.leversc.fiji.render;

import java.util.List;
import org.leversc.fiji.params.ChannelParams;
import org.leversc.fiji.params.FigureState;
import org.leversc.fiji.params.UiElement;
import org.leversc.fiji.params.ViewParams;
import org.leversc.fiji.volume.Volume;
import org.leversc.fiji.volume.multires.BrickView;

/**
 * Everything that defines one frame: the volume, its parameters and the frame size.
 *
 * @param volume the volume (its stored grid is sampled, its source grid places the plane)
 * @param view view parameters; {@code time} picks the volume's time point
 * @param channels one entry per volume channel
 * @param planeGrid whether the yellow sampling-plane grid is drawn
 * @param width frame width in pixels
 * @param height frame height in pixels
 * @param plan for a multiresolution image, the finer bricks this frame draws over the volume (which
 *     then holds the coarsest level), their page table and the GPU budgets; null for an in-core
 *     image
 */
public record Scene(
    Volume volume,
    ViewParams view,
    List<ChannelParams> channels,
    boolean planeGrid,
    int width,
    int height,
    BrickPlan plan) {

  public Scene {
    if (channels.size() != volume.channels()) {
      throw new IllegalArgumentException(
          channels.size() + " channel parameter sets for " + volume.channels() + " channels");
    }
    if (width < 1 || height < 1) {
      throw new IllegalArgumentException(
          "frame size must be at least 1×1, got " + width + "×" + height);
    }
    if (view.time() < 0 || view.time() >= volume.frames()) {
      throw new IllegalArgumentException("time " + view.time() + " outside the volume");
    }
    channels = List.copyOf(channels);
  }

  /** The scene of an in-core image. */
  public Scene(
      Volume volume,
      ViewParams view,
      List<ChannelParams> channels,
      boolean planeGrid,
      int width,
      int height) {
    this(volume, view, channels, planeGrid, width, height, null);
  }

  /** The scene of a figure state at a frame size, or null where the state shows no image. */
  public static Scene of(FigureState s, int w, int h) {
    Volume v = s.volume();
    return v == null
        ? null
        : new Scene(v, s.view(), s.render(), s.isShown(UiElement.PLANE_GRID), w, h);
  }

  public Scene withSize(int w, int h) {
    return new Scene(volume, view, channels, planeGrid, w, h, plan);
  }

  public Scene withView(ViewParams v) {
    return new Scene(volume, v, channels, planeGrid, width, height, plan);
  }

  public Scene withChannels(List<ChannelParams> c) {
    return new Scene(volume, view, c, planeGrid, width, height, plan);
  }

  /** The bricks this frame draws over the volume, or null for an in-core image. */
  public BrickView bricks() {
    return plan == null ? null : plan.view();
  }

  /** The same frame drawing these bricks under the default budgets (null: none). */
  public Scene withBricks(BrickView b) {
    return withPlan(b == null ? null : BrickPlan.of(b));
  }

  /** The same frame drawing what a brick plan says (null: an in-core frame). */
  public Scene withPlan(BrickPlan p) {
    return new Scene(volume, view, channels, planeGrid, width, height, p);
  }

  public Scene withPlaneGrid(boolean grid) {
    return new Scene(volume, view, channels, grid, width, height, plan);
  }
}
