package org.leversc.fiji.plugin;

import ij.ImageListener;
import ij.ImagePlus;
import java.awt.GraphicsEnvironment;
import java.io.IOException;
import java.util.List;
import java.util.function.Consumer;
import net.imglib2.RandomAccessibleInterval;
import net.imglib2.type.numeric.RealType;
import org.leversc.fiji.figure.Figure;
import org.leversc.fiji.figure.MultiResolutionShower;
import org.leversc.fiji.http.OpenPolicy;
import org.leversc.fiji.params.FigureState;
import org.leversc.fiji.volume.ImagePlusSource;
import org.leversc.fiji.volume.ImgLib2Source;
import org.leversc.fiji.volume.VoxelSource;
import org.leversc.fiji.volume.multires.CacheBudgets;
import org.leversc.fiji.volume.multires.MultiResolutionSource;
import org.leversc.fiji.volume.multires.VirtualStackSource;
import org.leversc.fiji.volume.zarr.Sources;
import org.scijava.log.LogService;
import org.scijava.plugin.Parameter;
import org.scijava.plugin.Plugin;
import org.scijava.prefs.PrefService;
import org.scijava.service.AbstractService;
import org.scijava.service.Service;

/**
 * The figures of one SciJava context: servers always, windows where there is a display. Numbers and
 * ports come from {@link FigureOpener}, windows from {@link FigureWindows}; this class only says
 * which image goes where.
 */
@Plugin(type = Service.class)
public final class DefaultLeverscService extends AbstractService implements LeverscService {

  /** System property: open figures without windows even where a display exists. */
  public static final String HEADLESS_PROPERTY = "leversc.headless";

  @Parameter(required = false)
  private LogService log;

  @Parameter private PrefService prefs;

  private volatile CacheBudgets budgets = CacheBudgets.defaults();
  private volatile OpenPolicy openPolicy = OpenPolicy.NONE;

  /** Multiresolution sources are shown under the budgets current when each is shown. */
  private final MultiResolutionShower shower = MultiResolutionShower.standard(() -> budgets);

  private final FigureOpener figures =
      new FigureOpener(this::info, this::warn, () -> openPolicy, shower);
  private final FigureWindows windows =
      new FigureWindows(f -> resend(f), this::close, this::warn, this::openFromWindow);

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
    budgets = CacheSettings.load(prefs, this::warn);
    openPolicy = OpenSettings.load(prefs, this::warn); // Fiji has no --open-roots: its settings say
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
    FigureState.ImageLink link = new FigureState.ImageLink(image.getTitle(), image);
    CacheBudgets b = budgets;
    return into(
        number,
        fig -> {
          if (ImagePlusRoute.outOfCore(image, fig.renderLimits(), b)) {
            // The link names the ImagePlus, as in core: the window follows it, and closing it
            // closes the figure.
            VirtualStackSource planes = ImagePlusRoute.source(image, b);
            try {
              MultiResolutionShower.standard(ImagePlusRoute.brickBudgets(b, planes))
                  .show(fig, planes, link);
            } catch (RuntimeException e) {
              planes.close(); // what it read so far; the image shown before stays
              throw e;
            }
          } else {
            fig.show(new ImagePlusSource(image), link);
          }
        });
  }

  @Override
  public <T extends RealType<T>> LeverscFigure show(
      RandomAccessibleInterval<T> image, String axes, double[] voxelSize, String title) {
    return showSource(
        new ImgLib2Source<>(image, axes, voxelSize), 0, new FigureState.ImageLink(title, null));
  }

  /**
   * The window's Open OME-Zarr button: asks for a location (the last one opened offered) and shows
   * it in that figure, or says why not.
   */
  private void openFromWindow(LeverscFigure f) {
    String location = OpenOmeZarrCommand.ask(LeverscPrefs.get(prefs, OpenOmeZarrCommand.LAST_KEY));
    if (location == null) {
      return; // cancelled
    }
    try {
      open(location, f.number());
      LeverscPrefs.put(prefs, OpenOmeZarrCommand.LAST_KEY, location);
    } catch (IOException | RuntimeException e) {
      String msg = "cannot open " + location + ": " + e.getMessage();
      warn(msg);
      if (ij.IJ.getInstance() != null) {
        ij.IJ.error("Leversc Viewer", msg);
      }
    }
  }

  private void resend(LeverscFigure f) {
    ImagePlus src = f.source();
    if (src != null) {
      show(src, f.number());
    }
  }

  @Override
  public LeverscFigure open(String pathOrUrl) throws IOException {
    return open(pathOrUrl, 0);
  }

  @Override
  public LeverscFigure open(String pathOrUrl, int number) throws IOException {
    // Scripts and Fiji's own dialog open anything the user can read (SPEC §2a): no OpenPolicy.
    return show(Sources.open(pathOrUrl), number);
  }

  @Override
  public LeverscFigure show(MultiResolutionSource source, int number) {
    boolean[] shown = {false};
    try {
      LeverscFigure f =
          into(
              number,
              fig -> {
                shower.show(fig, source, new FigureState.ImageLink(source.title(), source));
                shown[0] = true;
              });
      return f;
    } finally {
      if (!shown[0]) {
        source.close(); // nobody shows it: release its files and connections
      }
    }
  }

  @Override
  public <T extends RealType<T>> LeverscFigure show(
      List<? extends RandomAccessibleInterval<T>> levels,
      String axes,
      double[] voxelSize,
      String title) {
    return show(ImgLib2LevelSources.of(levels, axes, voxelSize, title), 0);
  }

  @Override
  public CacheBudgets cacheBudgets() {
    return budgets;
  }

  @Override
  public void setCacheBudgets(CacheBudgets b) {
    budgets = java.util.Objects.requireNonNull(b, "budgets");
  }

  @Override
  public OpenPolicy openPolicy() {
    return openPolicy;
  }

  @Override
  public void setOpenPolicy(OpenPolicy p) {
    openPolicy = java.util.Objects.requireNonNull(p, "policy");
  }

  /** Shows a source in figure {@code number} (0: a new figure with the lowest free number). */
  LeverscFigure showSource(VoxelSource source, int number, FigureState.ImageLink link) {
    return into(number, fig -> fig.show(source, link));
  }

  /**
   * Shows an image in figure {@code number} (0: a new figure with the lowest free number): a figure
   * opened for it is closed again where showing fails, and gets a window where there is a display.
   */
  private LeverscFigure into(int number, Consumer<Figure> show) {
    LeverscFigure f = number > 0 ? figures.get(number) : null;
    boolean created = f == null;
    if (created) {
      f = figures.open(number);
    }
    try {
      show.accept(f.figure());
    } catch (RuntimeException e) {
      if (created) {
        close(f.number());
      }
      throw e;
    }
    if (created && !isHeadless()) {
      windows.open(f); // opens on the image, titled by it; later images retitle it
    }
    return f;
  }

  @Override
  public List<LeverscFigure> figures() {
    return figures.all();
  }

  @Override
  public LeverscFigure figure(int number) {
    return figures.get(number);
  }

  @Override
  public void close(int number) {
    LeverscFigure f = figures.remove(number);
    if (f == null) {
      return;
    }
    f.server().close();
    FigureWindows.dispose(f);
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
    windows.shutdown();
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
