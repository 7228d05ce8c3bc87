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

  @Override
  void close();
}
