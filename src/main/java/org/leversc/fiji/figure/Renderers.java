package org.leversc.fiji.figure;

import java.util.function.Consumer;
import org.leversc.fiji.render.CpuRenderer;
import org.leversc.fiji.render.Renderer;
import org.leversc.fiji.render.gl.GlRenderer;

/**
 * Picks a figure's renderer: GL where it can be had, else the CPU reference renderer (SPEC §8). It
 * is here rather than in {@code render}, which {@code render.gl} builds on, so that the renderers'
 * common package does not depend on the GL one.
 */
public final class Renderers {

  private Renderers() {}

  /**
   * Whether GL can have a display: on X11 systems DISPLAY must be set (without it JOGL fails,
   * slowly); elsewhere, whether AWT has a screen.
   */
  public static boolean displayAvailable() {
    String os = System.getProperty("os.name", "").toLowerCase(java.util.Locale.ROOT);
    if (os.contains("linux") || os.contains("bsd")) {
      String d = System.getenv("DISPLAY");
      return d != null && !d.isEmpty();
    }
    return !java.awt.GraphicsEnvironment.isHeadless();
  }

  /**
   * @param kind "gl" (GL or fail), "cpu", or "auto" (GL where a display is available and GL starts,
   *     else CPU)
   * @param log hears why the fallback was taken
   */
  public static Renderer create(String kind, Consumer<String> log) {
    switch (kind) {
      case "cpu":
        return new CpuRenderer();
      case "gl":
        return new GlRenderer();
      case "auto":
        if (!displayAvailable()) {
          log.accept("no display, rendering offscreen with the CPU renderer");
          return new CpuRenderer();
        }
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
