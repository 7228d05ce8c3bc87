package org.leversc.fiji.plugin;

import ij.ImageListener;
import ij.ImagePlus;
import ij.gui.PointRoi;
import java.awt.GraphicsEnvironment;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import javax.swing.SwingUtilities;
import net.imglib2.RandomAccessibleInterval;
import net.imglib2.type.numeric.RealType;
import org.leversc.fiji.figure.Figure;
import org.leversc.fiji.figure.PickResult;
import org.leversc.fiji.http.FigureServer;
import org.leversc.fiji.http.ServerOptions;
import org.leversc.fiji.render.Renderer;
import org.leversc.fiji.render.Renderers;
import org.leversc.fiji.ui.FigureWindow;
import org.leversc.fiji.volume.ImagePlusSource;
import org.leversc.fiji.volume.ImgLib2Source;
import org.leversc.fiji.volume.VoxelSource;
import org.scijava.log.LogService;
import org.scijava.plugin.Parameter;
import org.scijava.plugin.Plugin;
import org.scijava.service.AbstractService;
import org.scijava.service.Service;

/** The figures of one SciJava context: windows where there is a display, servers always. */
@Plugin(type = Service.class)
public final class DefaultLeverscService extends AbstractService implements LeverscService {

  /** Highest figure number tried for a new figure. */
  static final int MAX_FIGURES = 99;

  /** System property: open figures without windows even where a display exists. */
  public static final String HEADLESS_PROPERTY = "leversc.headless";

  @Parameter(required = false)
  private LogService log;

  private final Map<Integer, LeverscFigure> figures = new TreeMap<>();
  private final ImageListener imageListener =
      new ImageListener() {
        @Override
        public void imageOpened(ImagePlus imp) {}

        @Override
        public void imageClosed(ImagePlus imp) {
          for (LeverscFigure f : figures()) {
            if (f.source() == imp) {
              close(f.number());
            }
          }
        }

        @Override
        public void imageUpdated(ImagePlus imp) {}
      };

  @Override
  public void initialize() {
    ImagePlus.addImageListener(imageListener);
  }

  @Override
  public boolean isHeadless() {
    return GraphicsEnvironment.isHeadless() || Boolean.getBoolean(HEADLESS_PROPERTY);
  }

  @Override
  public LeverscFigure show(ImagePlus image) {
    return show(image, 0);
  }

  @Override
  public LeverscFigure show(ImagePlus image, int number) {
    if (image == null) {
      throw new IllegalArgumentException("no image to show");
    }
    LeverscFigure f = showSource(new ImagePlusSource(image), number, image.getTitle());
    f.setSource(image);
    return f;
  }

  @Override
  public <T extends RealType<T>> LeverscFigure show(
      RandomAccessibleInterval<T> image, String axes, double[] voxelSize, String title) {
    return showSource(new ImgLib2Source<>(image, axes, voxelSize), 0, title);
  }

  /** Shows a source in figure {@code number} (0: a new figure with the lowest free number). */
  LeverscFigure showSource(VoxelSource source, int number, String title) {
    LeverscFigure f;
    boolean created;
    synchronized (this) {
      f = number > 0 ? figures.get(number) : null;
      created = f == null;
      if (created) {
        f = open(number, title);
      }
    }
    // The window opens outside the lock: the event thread may be closing another figure.
    if (created && !isHeadless()) {
      openWindow(f, title);
    }
    try {
      f.figure().show(source);
    } catch (RuntimeException e) {
      if (created) {
        close(f.number());
      }
      throw e;
    }
    LeverscFigure shown = f;
    if (shown.window() != null) {
      SwingUtilities.invokeLater(() -> shown.window().setTitle(windowTitle(shown, title)));
    }
    return f;
  }

  private static String windowTitle(LeverscFigure f, String title) {
    return "Leversc " + f.number() + ": " + title;
  }

  /** Opens an empty figure with its server; the caller holds the lock. */
  private LeverscFigure open(int number, String title) {
    Renderer renderer = Renderers.create("auto", this::warn);
    int first = number > 0 ? number : 1;
    int last = number > 0 ? number : MAX_FIGURES;
    for (int n = first; n <= last; n++) {
      if (figures.containsKey(n)) {
        continue;
      }
      Figure figure = new Figure(n, title, renderer, 800, 600, this::warn);
      FigureServer server;
      try {
        server =
            FigureServer.start(figure, FigureServer.BASE_PORT + n, ServerOptions.fromEnvironment());
      } catch (IllegalStateException portTaken) {
        if (number > 0) {
          renderer.close();
          throw portTaken;
        }
        continue; // another viewer has this number: try the next
      }
      LeverscFigure f = new LeverscFigure(figure, server);
      figures.put(n, f);
      info(
          "figure "
              + n
              + " on http://127.0.0.1:"
              + server.port()
              + "/ ("
              + renderer.description()
              + ")");
      return f;
    }
    renderer.close();
    throw new IllegalStateException(
        "no free figure number (ports 3001…" + (3000 + MAX_FIGURES) + ")");
  }

  private void openWindow(LeverscFigure f, String title) {
    Runnable create =
        () -> {
          FigureWindow w = new FigureWindow(f.figure(), windowTitle(f, title), actions(f));
          f.setWindow(w);
          w.setLocationByPlatform(true);
          w.setVisible(true);
        };
    try {
      if (SwingUtilities.isEventDispatchThread()) {
        create.run();
      } else {
        SwingUtilities.invokeAndWait(create);
      }
    } catch (Exception e) {
      throw new IllegalStateException("cannot open the viewer window: " + e, e);
    }
  }

  private FigureWindow.Actions actions(LeverscFigure f) {
    return new FigureWindow.Actions() {
      @Override
      public void voxelClicked(PickResult pick) {
        moveSourceTo(f, pick);
      }

      @Override
      public void snapshot() {
        ImagePlus shot = f.capture();
        shot.setTitle("Snapshot of figure " + f.number());
        shot.show();
      }

      @Override
      public void resend() {
        ImagePlus src = f.source();
        if (src != null) {
          show(src, f.number());
        }
      }

      @Override
      public boolean canResend() {
        return true;
      }

      @Override
      public void closed() {
        close(f.number());
      }
    };
  }

  /** Moves the source image to the clicked voxel's slice and time point and marks it. */
  static void moveSourceTo(LeverscFigure f, PickResult pick) {
    ImagePlus imp = f.source();
    if (imp == null || pick.voxel() == null) {
      return;
    }
    int[] v = pick.voxel();
    int t = f.figure().params().view().time();
    imp.setPosition(imp.getC(), v[2] + 1, Math.min(imp.getNFrames(), t + 1));
    imp.setRoi(new PointRoi(v[0], v[1]));
  }

  @Override
  public synchronized List<LeverscFigure> figures() {
    return new ArrayList<>(figures.values());
  }

  @Override
  public synchronized LeverscFigure figure(int number) {
    return figures.get(number);
  }

  @Override
  public void close(int number) {
    LeverscFigure f;
    synchronized (this) {
      f = figures.remove(number);
    }
    if (f == null) {
      return;
    }
    f.server().close();
    FigureWindow w = f.window();
    if (w != null) {
      SwingUtilities.invokeLater(w::dispose);
    }
    f.figure().close();
  }

  @Override
  public void closeAll() {
    for (LeverscFigure f : figures()) {
      close(f.number());
    }
  }

  @Override
  public void dispose() {
    ImagePlus.removeImageListener(imageListener);
    closeAll();
  }

  private void info(String msg) {
    if (log != null) {
      log.info(msg);
    }
  }

  private void warn(String msg) {
    if (log != null) {
      log.warn(msg);
    } else {
      System.err.println(msg);
    }
  }
}
