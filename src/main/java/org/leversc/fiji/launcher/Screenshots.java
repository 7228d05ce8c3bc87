package org.leversc.fiji.launcher;

import java.awt.Component;
import java.awt.Container;
import java.awt.Rectangle;
import java.awt.Robot;
import java.awt.Window;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.TimeUnit;
import java.util.function.Supplier;
import javax.imageio.ImageIO;
import javax.swing.AbstractButton;
import javax.swing.SwingUtilities;
import org.leversc.fiji.math.Mat3;
import org.leversc.fiji.params.ClipMode;
import org.leversc.fiji.plugin.LeverscFigure;
import org.leversc.fiji.plugin.LeverscService;
import org.leversc.fiji.ui.FigureWindow;
import org.leversc.fiji.volume.ImagePlusExport;
import org.leversc.fiji.volume.SampleNuclei;
import org.leversc.fiji.volume.SampleSpheroid;
import org.scijava.Context;

/**
 * Makes the README's screenshots: the viewer window on the built-in sample in each clip mode,
 * captured from the screen (run under a display, e.g. {@code xvfb-run}). Option {@code --out=DIR}
 * (docs/images); {@code --pyramid=PATH} also shows a multiresolution image (the big-data
 * benchmark's pyramid) once its frame is complete.
 */
public final class Screenshots {

  private Screenshots() {}

  /** Puts a figure's window at the screen's top left at the shots' size; returns it. */
  private static FigureWindow placed(LeverscFigure f) throws Exception {
    FigureWindow w = f.window();
    SwingUtilities.invokeAndWait(
        () -> {
          w.setLocation(0, 0);
          w.setSize(1280, 700);
          w.validate();
        });
    return w;
  }

  /** The view turned by {@code yaw} degrees about y after {@code pitch} degrees about x. */
  private static double[] turned(double yaw, double pitch) {
    return Mat3.rotation(0, 1, 0, Math.toRadians(yaw))
        .times(Mat3.rotation(1, 0, 0, Math.toRadians(pitch)))
        .toColumnMajor4x4();
  }

  /**
   * Waits until the window has painted the figure's current state, then writes what the screen
   * shows within {@code bounds} (read on the event thread) to {@code file}.
   */
  private static void shoot(FigureWindow w, Supplier<Rectangle> bounds, Path file)
      throws Exception {
    w.renderArea().surface().nextPaintedFrame().get(60, TimeUnit.SECONDS);
    Thread.sleep(500); // painted is not yet on the screen: give the X server a moment
    Rectangle[] area = new Rectangle[1];
    SwingUtilities.invokeAndWait(() -> area[0] = bounds.get());
    ImageIO.write(new Robot().createScreenCapture(area[0]), "png", file.toFile());
    System.out.println("wrote " + file);
  }

  /** The window with its Movie panel open and three keyframes listed. */
  private static void movieShot(LeverscFigure f, FigureWindow w, Path file) throws Exception {
    SwingUtilities.invokeAndWait(() -> click(w, "Movie…"));
    for (int k = 0; k < 3; k++) {
      double deg = 60 * k;
      f.figure()
          .model()
          .updateView(
              v ->
                  v.withZoom(0.2 + 0.1 * deg / 60)
                      .withClipMode(ClipMode.OFF)
                      .withWorldRot(turned(deg, 0)));
      SwingUtilities.invokeAndWait(() -> click(w.moviePanel(), "Add keyframe"));
    }
    SwingUtilities.invokeAndWait(
        () -> {
          Window d = SwingUtilities.getWindowAncestor(w.moviePanel());
          w.setSize(1280 - d.getWidth() - 4, w.getHeight());
          w.validate();
          d.setLocation(w.getX() + w.getWidth() + 4, w.getY());
        });
    shoot(
        w,
        () -> w.getBounds().union(SwingUtilities.getWindowAncestor(w.moviePanel()).getBounds()),
        file);
  }

  /** A multiresolution image in a window of its own, once its frame is complete. */
  private static void pyramidShot(LeverscService lsc, String pyramid, Path file) throws Exception {
    LeverscFigure f = lsc.open(pyramid, 2);
    FigureWindow w = placed(f);
    f.figure().model().updateView(v -> v.withZoom(0.25).withWorldRot(turned(30, -20)));
    if (!f.figure().drawComplete(300_000)) {
      System.err.println("the pyramid's frame was not complete within 5 minutes");
    }
    f.figure().requestRedisplay();
    shoot(w, w::getBounds, file);
  }

  /** Generated nuclei with their labels drawn as label surfaces, in a window of their own. */
  private static void labelsShot(LeverscService lsc, Path file) throws Exception {
    LeverscFigure f =
        lsc.show(ImagePlusExport.toImagePlus(new SampleNuclei(), "Nuclei and their labels"), 3);
    FigureWindow w = placed(f);
    f.figure()
        .model()
        .update(
            s ->
                s.withChannel(0, s.render().get(0).withAlpha(0.35))
                    .withChannel(1, s.render().get(1).withLabels(true).withAlpha(1))
                    .withView(
                        s.view()
                            .withZoom(0.3)
                            .withClipMode(ClipMode.BEHIND_PLANE)
                            .withWorldRot(turned(30, -35))));
    shoot(w, w::getBounds, file);
  }

  /** Clicks the first button under {@code c} labelled {@code text}. */
  private static boolean click(Container c, String text) {
    for (Component k : c.getComponents()) {
      if (k instanceof AbstractButton b && text.equals(b.getText())) {
        b.doClick();
        return true;
      }
      if (k instanceof Container inner && click(inner, text)) {
        return true;
      }
    }
    return false;
  }

  public static void main(String[] args) throws Exception {
    System.setProperty("org.slf4j.simpleLogger.defaultLogLevel", "warn");
    Path out = Path.of("docs", "images");
    String pyramid = null;
    for (String a : args) {
      if (a.startsWith("--out=")) {
        out = Path.of(a.substring("--out=".length()));
      } else if (a.startsWith("--pyramid=")) {
        pyramid = a.substring("--pyramid=".length());
      }
    }
    Files.createDirectories(out);
    Context context = new Context();
    LeverscService lsc = context.service(LeverscService.class);
    LeverscFigure f =
        lsc.show(ImagePlusExport.toImagePlus(new SampleSpheroid(), "Sample spheroid"), 1);
    FigureWindow w = placed(f);
    String[] names = {"window-no-clip.png", "window-behind-plane.png", "window-slice.png"};
    for (int mode = 0; mode < 3; mode++) {
      ClipMode clip = ClipMode.values()[mode];
      f.figure()
          .model()
          .updateView(v -> v.withZoom(0.3).withClipMode(clip).withWorldRot(turned(35, -25)));
      shoot(w, w::getBounds, out.resolve(names[mode]));
    }
    movieShot(f, w, out.resolve("window-movie.png"));
    labelsShot(lsc, out.resolve("window-labels.png"));
    if (pyramid != null) {
      pyramidShot(lsc, pyramid, out.resolve("window-big-pyramid.png"));
    }
    lsc.closeAll();
    context.dispose();
    System.exit(0);
  }
}
