package org.leversc.fiji.render;

/**
 * Renders a {@link Scene} into a {@link Frame} as SPEC §3–4 defines. Implementations may keep
 * resources (GL textures) between calls; {@link #close()} releases them.
 */
public interface Renderer extends AutoCloseable {

  /** What renders, e.g. "cpu" or the GL renderer string, for {@code /info} and logs. */
  String description();

  /** What this renderer can hold; volumes beyond it must be fitted first (VolumeLoader). */
  RenderLimits limits();

  /**
   * Renders one frame of the scene.
   *
   * @throws IllegalArgumentException where the frame or the volume exceeds {@link #limits()}
   */
  Frame render(Scene scene);

  /**
   * Renders one frame of the scene, asking {@code control} between parts of it (rows, tiles)
   * whether to stop; the same pixels as {@link #render(Scene)} where it does not stop. By default
   * the frame is drawn whole and asked nothing.
   *
   * @throws RenderCancelledException where {@code control} stopped the frame
   * @throws IllegalArgumentException where the frame or the volume exceeds {@link #limits()}
   */
  default Frame render(Scene scene, FrameControl control) {
    return render(scene);
  }

  /**
   * A hint that this scene will likely be drawn next (the figure's next time point while it plays):
   * a renderer may prepare its resources now, e.g. upload that time point, without giving up what
   * the last frame drew. Called on the render thread while it is idle; does nothing by default, and
   * never changes a frame.
   */
  default void prefetch(Scene scene) {}

  /**
   * The bytes of multiresolution bricks this renderer may keep for its frames (SPEC §2a's GPU
   * cache, {@code CacheBudgets.gpuBytes}). Does nothing by default: the CPU reference samples the
   * bricks of each scene where they are and keeps none; the GL renderer keeps them on the GPU.
   *
   * @throws IllegalArgumentException where bytes is not positive
   */
  default void setBrickBudget(long bytes) {
    if (bytes < 1) {
      throw new IllegalArgumentException("brick budget must be positive, got " + bytes);
    }
  }

  @Override
  void close();
}
