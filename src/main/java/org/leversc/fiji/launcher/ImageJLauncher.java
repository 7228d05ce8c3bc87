package org.leversc.fiji.launcher;

import ij.ImageJ;
import ij.ImagePlus;
import java.nio.file.Path;
import org.leversc.fiji.figure.Renderers;
import org.leversc.fiji.http.FigureServer;
import org.leversc.fiji.plugin.DefaultLeverscService;
import org.leversc.fiji.plugin.LeverscFigure;
import org.leversc.fiji.plugin.LeverscService;
import org.leversc.fiji.plugin.LeverscViewerPlugin;
import org.leversc.fiji.volume.ImagePlusExport;
import org.leversc.fiji.volume.SampleSpheroid;
import org.scijava.Context;

/**
 * The project's own ImageJ: ImageJ 1 with Plugins › Leversc Viewer in its menu, without a Fiji
 * installation. It opens the built-in sample and shows it in figure 1 (port 3001), ready for
 * scripts. Without a display it serves figure 1 headless and says how to get a window.
 *
 * <p>Options: {@code --no-sample}, {@code --headless}, {@code --figure=N} or {@code --port=3000+N}
 * (the sample's figure, 1 by default; where its port is taken the launcher says so and exits with
 * status 1), {@code --png=FILE} (write the sample's first frame), {@code --exit} (quit once that is
 * written), and as {@code leverjs} takes them {@code --open-roots=DIR[,DIR…]}, {@code --open-urls},
 * {@code --gpu-cache=SIZE}, {@code --ram-cache=SIZE}.
 */
public final class ImageJLauncher {

  private ImageJLauncher() {}

  /** The figure number {@code --figure=N} or {@code --port=3000+N} names (exits where bad). */
  static int figureNumber(String flag, String value) {
    int n;
    try {
      n = Integer.parseInt(value.trim());
    } catch (NumberFormatException e) {
      n = -1;
    }
    int figure = flag.equals("--port") ? n - FigureServer.BASE_PORT : n;
    if (n < 0 || figure < 1 || figure > 99) {
      System.err.println(
          "leversc: "
              + flag
              + " must be "
              + (flag.equals("--port") ? "3001…3099 (figure 1…99)" : "1…99")
              + ", got \""
              + value
              + "\"");
      System.exit(2);
    }
    return figure;
  }

  public static void main(String[] args) {
    try {
      run(args);
    } catch (Exception | LinkageError e) {
      // Exiting here, not from main: ImageJ's windows would keep the process up, unseen.
      System.err.println("leversc: " + e);
      e.printStackTrace();
      System.exit(1);
    }
  }

  private static void run(String[] args) throws Exception {
    System.setProperty("org.slf4j.simpleLogger.defaultLogLevel", "warn");
    boolean sample = true;
    boolean headless = false;
    boolean exit = false;
    Path png = null;
    int figure = 1;
    OpenFlags open = new OpenFlags();
    for (String a : args) {
      try {
        if (open.accept(a)) {
          continue;
        }
      } catch (IllegalArgumentException e) {
        System.err.println("leversc: " + e.getMessage());
        System.exit(2);
      }
      String[] kv = a.split("=", 2);
      switch (kv[0]) {
        case "--no-sample" -> sample = false;
        case "--headless" -> headless = true;
        case "--exit" -> exit = true;
        case "--png" -> png = Path.of(kv.length > 1 ? kv[1] : "sample.png");
        case "--figure", "--port" -> figure = figureNumber(kv[0], kv.length > 1 ? kv[1] : "");
        default -> {
          System.err.println("unknown option " + a);
          System.err.println(
              "usage: ImageJLauncher [--no-sample] [--headless] [--figure=N | --port=N]"
                  + " [--png=FILE] [--exit] "
                  + OpenFlags.USAGE);
          System.exit(2);
        }
      }
    }
    String noDisplay = Renderers.displayProblem();
    if (headless || noDisplay != null) {
      System.setProperty(DefaultLeverscService.HEADLESS_PROPERTY, "true");
      System.setProperty("java.awt.headless", "true");
      if (!headless) {
        System.err.println(
            "leversc: no display ("
                + noDisplay
                + "), so no windows: serving figure 1"
                + " headless.\nleversc: for the viewer window, run this where a desktop is, or"
                + " over ssh -X; `xvfb-run -a` gives a virtual one.");
      }
    }
    Context context = new Context();
    LeverscService lsc = context.service(LeverscService.class);
    if (open.policy().allowsAny()) {
      lsc.setOpenPolicy(open.policy()); // the flags replace what Open Settings saved
    }
    lsc.setCacheBudgets(open.budgetsOver(lsc.cacheBudgets())); // over what Cache Settings saved
    LeverscViewerPlugin.setContext(context);
    if (!lsc.isHeadless()) {
      new ImageJ(ImageJ.STANDALONE);
      ScriptRunner.installCommand();
    }
    if (sample) {
      ImagePlus imp = ImagePlusExport.toImagePlus(new SampleSpheroid(), "Sample spheroid");
      if (!lsc.isHeadless()) {
        imp.show();
      }
      LeverscFigure f;
      try {
        f = lsc.show(imp, figure);
      } catch (IllegalStateException e) {
        // e.g. the port is taken: say so and stop (ImageJ's windows would keep the JVM up)
        System.err.println(
            "leversc: cannot open figure "
                + figure
                + " on port "
                + (FigureServer.BASE_PORT + figure)
                + ": "
                + e.getMessage()
                + ".\nleversc: another viewer may be serving it; pick another with --figure=N.");
        System.exit(1);
        return;
      }
      System.out.println(
          "leversc: the sample is in figure "
              + figure
              + ", scriptable on http://127.0.0.1:"
              + f.port()
              + "/");
      if (png != null) {
        f.figure().capture().writePng(png);
        System.out.println("leversc: wrote " + png);
      }
    }
    if (exit) {
      lsc.closeAll();
      context.dispose();
      System.exit(0);
    }
    if (lsc.isHeadless()) {
      Thread.currentThread().join(); // serve until stopped
    }
  }
}
