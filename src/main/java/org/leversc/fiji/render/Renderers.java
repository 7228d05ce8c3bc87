package org.leversc.fiji.render;

import java.util.function.Consumer;
import org.leversc.fiji.render.gl.GlRenderer;

/** Picks a renderer: GL where it can be had, else the CPU reference renderer (SPEC §8). */
public final class Renderers {

  private Renderers() {}

  /**
   * @param kind "gl" (GL or fail), "cpu", or "auto" (GL, falling back to CPU)
   * @param log hears why the fallback was taken
   */
  public static Renderer create(String kind, Consumer<String> log) {
    switch (kind) {
      case "cpu":
        return new CpuRenderer();
      case "gl":
        return new GlRenderer();
      case "auto":
        try {
          return new GlRenderer();
        } catch (RuntimeException | LinkageError e) {
          log.accept("OpenGL unavailable (" + e.getMessage() + "); using the CPU renderer");
          return new CpuRenderer();
        }
      default:
        throw new IllegalArgumentException(
            "renderer must be gl, cpu or auto, got \"" + kind + "\"");
    }
  }
}
