package org.leversc.fiji.figure;

import java.awt.GraphicsEnvironment;
import java.io.IOException;
import java.net.InetSocketAddress;
import java.net.Socket;
import java.net.UnixDomainSocketAddress;
import java.nio.channels.SocketChannel;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;
import java.util.function.Consumer;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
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
   * Whether GL can have a display: on X11 systems DISPLAY must name an X server that answers
   * (without one JOGL fails, slowly, and AWT throws an {@link java.awt.AWTError} on the first
   * drawing); elsewhere, whether AWT has a screen.
   */
  public static boolean displayAvailable() {
    return displayProblem() == null;
  }

  /**
   * Why there is no display to use, as a sentence for the user ("DISPLAY is not set", "DISPLAY
   * ':77' names no X server that answers"), or null where there is one. A process without one must
   * set {@code java.awt.headless} before anything touches AWT, so that images and text are still
   * drawn offscreen.
   */
  public static String displayProblem() {
    String os = System.getProperty("os.name", "").toLowerCase(Locale.ROOT);
    if (os.contains("linux") || os.contains("bsd")) {
      return x11Problem(System.getenv("DISPLAY"), Path.of("/tmp/.X11-unix"));
    }
    return GraphicsEnvironment.isHeadless() ? "AWT has no screen" : null;
  }

  /**
   * As {@link #displayProblem()} for an X11 DISPLAY value ({@code [host]:number[.screen]}), with
   * the local servers' sockets in {@code socketDir}: a local display must have a socket there that
   * accepts a connection, a remote one (e.g. {@code localhost:10.0} over ssh) its TCP port 6000 +
   * number. A value of another form is left to X to judge.
   */
  static String x11Problem(String display, Path socketDir) {
    if (display == null || display.isEmpty()) {
      return "DISPLAY is not set";
    }
    Matcher m = Pattern.compile("(.*):(\\d+)(\\.\\d+)?").matcher(display);
    if (!m.matches()) {
      return null;
    }
    String host = m.group(1);
    if (host.contains("/")) {
      return null; // a launcher's socket path (XQuartz): X's own business
    }
    int number;
    try {
      number = Integer.parseInt(m.group(2));
    } catch (NumberFormatException e) {
      return null;
    }
    String none = "DISPLAY '" + display + "' names no X server that answers";
    if (host.isEmpty() || host.equals("unix")) {
      Path socket = socketDir.resolve("X" + number);
      if (!Files.exists(socket)) {
        return none;
      }
      try (SocketChannel c = SocketChannel.open(UnixDomainSocketAddress.of(socket))) {
        return null;
      } catch (IOException | RuntimeException e) {
        return none;
      }
    }
    if (number > 65535 - 6000) {
      return none;
    }
    try (Socket s = new Socket()) {
      s.connect(new InetSocketAddress(host, 6000 + number), 1000);
      return null;
    } catch (IOException | RuntimeException e) {
      return none;
    }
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
        String problem = displayProblem();
        if (problem != null) {
          log.accept("no display (" + problem + "), rendering offscreen with the CPU renderer");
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
