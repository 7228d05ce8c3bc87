package org.leversc.fiji.launcher;

import java.util.concurrent.CountDownLatch;
import org.leversc.fiji.figure.Figure;
import org.leversc.fiji.figure.MultiResolutionShower;
import org.leversc.fiji.figure.Renderers;
import org.leversc.fiji.http.FigureServer;
import org.leversc.fiji.http.OpenPolicy;
import org.leversc.fiji.http.ServerOptions;
import org.leversc.fiji.render.Renderer;
import org.leversc.fiji.volume.SampleSpheroid;
import org.leversc.fiji.volume.multires.CacheBudgets;

/**
 * The standalone viewer process, started as {@code leverjs} (the command the original LEVERSC
 * clients run when no viewer answers): one figure serving the HTTP API, rendering offscreen.
 *
 * <p>Options: {@code --port=N} (3001), {@code --figure=N} (sets the port to 3000 + N), {@code
 * --title=T}, {@code --headless}, {@code --renderer=auto|gl|cpu} (auto: GL where an X display is
 * available, else the CPU reference renderer), {@code --size=WxH} of the render area (800x600),
 * {@code --sample} (open the built-in sample), {@code --window} (show the figure in the viewer
 * window where there is a display, as the Python client asks under one; ignored with {@code
 * --headless}, and where no display answers the figure is served headless with a note), and for
 * multiresolution images {@code --open-roots=DIR[,DIR…]} and {@code --open-urls} (what {@code POST
 * /open} may open; nothing without them), {@code --gpu-cache=SIZE} and {@code --ram-cache=SIZE}
 * (e.g. 256m, 2g).
 */
public final class Leverjs {

  private Leverjs() {}

  /** Parsed command line. */
  record Options(
      int port,
      String title,
      boolean headless,
      String renderer,
      int width,
      int height,
      boolean sample,
      boolean window,
      OpenPolicy openPolicy,
      CacheBudgets budgets) {

    static Options parse(String[] args) {
      int port = FigureServer.BASE_PORT + 1;
      String title = null;
      boolean headless = false;
      String renderer = "auto";
      int w = 800;
      int h = 600;
      boolean sample = false;
      boolean window = false;
      OpenFlags open = new OpenFlags();
      for (String a : args) {
        if (open.accept(a)) {
          continue;
        }
        String[] kv = a.split("=", 2);
        String v = kv.length > 1 ? kv[1] : "";
        switch (kv[0]) {
          case "--port" -> port = Integer.parseInt(v);
          case "--figure" -> port = FigureServer.BASE_PORT + Integer.parseInt(v);
          case "--title" -> title = v;
          case "--headless" -> headless = true;
          case "--renderer" -> renderer = v;
          case "--size" -> {
            String[] wh = v.split("x");
            w = Integer.parseInt(wh[0]);
            h = Integer.parseInt(wh[1]);
          }
          case "--sample" -> sample = true;
          case "--window" -> window = true;
          default -> throw new IllegalArgumentException("unknown option " + a);
        }
      }
      if (port < 1 || port > 65535) {
        throw new IllegalArgumentException("--port must be 1…65535, got " + port);
      }
      int figure = port - FigureServer.BASE_PORT;
      return new Options(
          port,
          title != null ? title : "figure " + figure,
          headless,
          renderer,
          w,
          h,
          sample,
          window && !headless,
          open.policy(),
          open.budgets());
    }
  }

  public static void main(String[] args) throws Exception {
    System.setProperty("org.slf4j.simpleLogger.defaultLogLevel", "warn");
    Options o;
    try {
      o = Options.parse(args);
    } catch (IllegalArgumentException e) {
      System.err.println("leverjs: " + e.getMessage());
      System.err.println(
          "usage: leverjs [--port=N | --figure=N] [--title=T] [--headless] [--window]"
              + " [--renderer=auto|gl|cpu] [--size=WxH] [--sample] "
              + OpenFlags.USAGE);
      System.exit(2);
      return;
    }
    String noDisplay = Renderers.displayProblem();
    if (noDisplay != null) {
      // Before anything touches AWT: frames and their text are then drawn without a display.
      System.setProperty("java.awt.headless", "true");
    }
    boolean window = o.window();
    if (window && noDisplay != null) {
      System.err.println("leverjs: no display (" + noDisplay + "): serving headless, no window");
      window = false;
    }
    String kind = o.renderer();
    Renderer renderer;
    try {
      renderer = Renderers.create(kind, msg -> System.err.println("leverjs: " + msg));
    } catch (RuntimeException | LinkageError e) {
      System.err.println(
          "leverjs: cannot start the "
              + kind
              + " renderer: "
              + e.getMessage()
              + "\nleverjs: run it under an X display (e.g. xvfb-run) or use --renderer=cpu");
      System.exit(1);
      return;
    }
    int number = o.port() - FigureServer.BASE_PORT;
    Figure figure =
        new Figure(
            number,
            o.title(),
            renderer,
            o.width(),
            o.height(),
            msg -> System.err.println("leverjs: " + msg));
    if (o.sample()) {
      figure.show(new SampleSpheroid()); // before serving: the first answer already has it
    }
    // The window opens before the server answers, so a client that sees /info sees it too.
    if (window) {
      try {
        LeverjsWindow.open(
            figure, o.title(), () -> System.exit(0), msg -> System.err.println("leverjs: " + msg));
      } catch (Exception | LinkageError e) {
        System.err.println("leverjs: cannot open the viewer window (" + e + "): serving headless");
        window = false;
      }
    }
    FigureServer server;
    try {
      server =
          FigureServer.start(
              figure,
              o.port(),
              ServerOptions.fromEnvironment().withOpenPolicy(o.openPolicy()),
              MultiResolutionShower.standard(o.budgets()));
    } catch (IllegalStateException e) {
      figure.close(); // the window, if any, goes with the process (closing it would exit 0)
      System.err.println("leverjs: " + e.getMessage());
      System.exit(1);
      return;
    }
    CountDownLatch stop = new CountDownLatch(1);
    System.out.printf(
        "leverjs: %s on http://127.0.0.1:%d/ (%s, %s)%n",
        o.title(),
        server.port(),
        renderer.description(),
        window ? "in a window" : "offscreen " + o.width() + "×" + o.height());
    System.out.flush();
    Runtime.getRuntime()
        .addShutdownHook(
            new Thread(
                () -> {
                  server.close();
                  figure.close();
                  stop.countDown();
                }));
    stop.await();
  }
}
