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

  @Override
  void close();
}
