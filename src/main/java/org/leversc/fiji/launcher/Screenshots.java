package org.leversc.fiji.launcher;

import java.awt.Component;
import java.awt.Container;
import java.awt.Rectangle;
import java.awt.Robot;
import java.awt.Window;
import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.TimeUnit;
import javax.imageio.ImageIO;
import javax.swing.AbstractButton;
import javax.swing.SwingUtilities;
import org.leversc.fiji.math.Mat3;
import org.leversc.fiji.params.ClipMode;
import org.leversc.fiji.plugin.LeverscFigure;
import org.leversc.fiji.plugin.LeverscService;
import org.leversc.fiji.ui.FigureWindow;
import org.leversc.fiji.volume.ImagePlusExport;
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
                      .withWorldRot(
                          Mat3.rotation(0, 1, 0, Math.toRadians(deg)).toColumnMajor4x4()));
      SwingUtilities.invokeAndWait(() -> click(w.moviePanel(), "Add keyframe"));
    }
    Rectangle[] bounds = new Rectangle[1];
    SwingUtilities.invokeAndWait(
        () -> {
          Window d = SwingUtilities.getWindowAncestor(w.moviePanel());
          w.setSize(1280 - d.getWidth() - 4, w.getHeight());
          w.validate();
          d.setLocation(w.getX() + w.getWidth() + 4, w.getY());
          bounds[0] = w.getBounds().union(d.getBounds());
        });
    w.renderArea().surface().nextPaintedFrame().get(60, TimeUnit.SECONDS);
    Thread.sleep(500);
    ImageIO.write(new Robot().createScreenCapture(bounds[0]), "png", file.toFile());
    System.out.println("wrote " + file);
  }

  /** A multiresolution image in a window of its own, once its frame is complete. */
  private static void pyramidShot(LeverscService lsc, String pyramid, Path file) throws Exception {
    LeverscFigure f = lsc.open(pyramid, 2);
    FigureWindow w = f.window();
    SwingUtilities.invokeAndWait(
        () -> {
          w.setLocation(0, 0);
          w.setSize(1280, 700);
          w.validate();
        });
    f.figure()
        .model()
        .updateView(
            v ->
                v.withZoom(0.25)
                    .withWorldRot(
                        Mat3.rotation(0, 1, 0, Math.toRadians(30))
                            .times(Mat3.rotation(1, 0, 0, Math.toRadians(-20)))
                            .toColumnMajor4x4()));
    if (!f.figure().drawComplete(300_000)) {
      System.err.println("the pyramid's frame was not complete within 5 minutes");
    }
    f.figure().requestRedisplay();
    w.renderArea().surface().nextPaintedFrame().get(60, TimeUnit.SECONDS);
    Thread.sleep(500);
    Rectangle[] bounds = new Rectangle[1];
    SwingUtilities.invokeAndWait(() -> bounds[0] = w.getBounds());
    ImageIO.write(new Robot().createScreenCapture(bounds[0]), "png", file.toFile());
    System.out.println("wrote " + file);
  }

  /** Generated nuclei with their labels drawn as label surfaces, in a window of their own. */
  private static void labelsShot(LeverscService lsc, Path file) throws Exception {
    LeverscFigure f =
        lsc.show(
            org.leversc.fiji.volume.ImagePlusExport.toImagePlus(
                new org.leversc.fiji.volume.SampleNuclei(), "Nuclei and their labels"),
            3);
    FigureWindow w = f.window();
    SwingUtilities.invokeAndWait(
        () -> {
          w.setLocation(0, 0);
          w.setSize(1280, 700);
          w.validate();
        });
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
                            .withWorldRot(
                                Mat3.rotation(0, 1, 0, Math.toRadians(30))
                                    .times(Mat3.rotation(1, 0, 0, Math.toRadians(-35)))
                                    .toColumnMajor4x4())));
    w.renderArea().surface().nextPaintedFrame().get(60, TimeUnit.SECONDS);
    Thread.sleep(500);
    Rectangle[] bounds = new Rectangle[1];
    SwingUtilities.invokeAndWait(() -> bounds[0] = w.getBounds());
    ImageIO.write(new Robot().createScreenCapture(bounds[0]), "png", file.toFile());
    System.out.println("wrote " + file);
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
    FigureWindow w = f.window();
    SwingUtilities.invokeAndWait(
        () -> {
          w.setLocation(0, 0);
          w.setSize(1280, 700);
          w.validate();
        });
    String[] names = {"window-no-clip.png", "window-behind-plane.png", "window-slice.png"};
    for (int mode = 0; mode < 3; mode++) {
      int clip = mode;
      f.figure()
          .model()
          .updateView(
              v ->
                  v.withZoom(0.3)
                      .withClipMode(ClipMode.values()[clip])
                      .withWorldRot(
                          Mat3.rotation(0, 1, 0, Math.toRadians(35))
                              .times(Mat3.rotation(1, 0, 0, Math.toRadians(-25)))
                              .toColumnMajor4x4()));
      // Wait until the window has painted this state, then a little for the screen.
      w.renderArea().surface().nextPaintedFrame().get(60, TimeUnit.SECONDS);
      Thread.sleep(500);
      Rectangle[] bounds = new Rectangle[1];
      SwingUtilities.invokeAndWait(() -> bounds[0] = w.getBounds());
      BufferedImage shot = new Robot().createScreenCapture(bounds[0]);
      ImageIO.write(shot, "png", out.resolve(names[mode]).toFile());
      System.out.println("wrote " + out.resolve(names[mode]));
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
