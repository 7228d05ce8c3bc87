package org.leversc.fiji.ui;

import java.awt.BorderLayout;
import java.awt.Color;
import java.awt.Dimension;
import java.awt.event.WindowAdapter;
import java.awt.event.WindowEvent;
import java.util.ArrayList;
import java.util.List;
import java.util.function.UnaryOperator;
import javax.swing.BoxLayout;
import javax.swing.JButton;
import javax.swing.JColorChooser;
import javax.swing.JComboBox;
import javax.swing.JFrame;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JScrollPane;
import javax.swing.JSlider;
import javax.swing.JSpinner;
import javax.swing.JToggleButton;
import javax.swing.JToolBar;
import javax.swing.SpinnerNumberModel;
import javax.swing.SwingUtilities;
import javax.swing.Timer;
import javax.swing.WindowConstants;
import org.leversc.fiji.figure.Figure;
import org.leversc.fiji.figure.PickResult;
import org.leversc.fiji.params.ClipMode;
import org.leversc.fiji.params.FigureModel;
import org.leversc.fiji.params.FigureState;
import org.leversc.fiji.params.RenderMode;
import org.leversc.fiji.params.UiElement;
import org.leversc.fiji.params.ViewParams;
import org.leversc.fiji.volume.AutoLevels;
import org.leversc.fiji.volume.Volume;

/**
 * A figure's window: render area in the middle, channel sidebar on the right, toolbar on top, time
 * control below. Every control is a view of the figure's parameter model, refreshed when the model
 * changes, whoever changed it.
 */
public final class FigureWindow extends JFrame {

  private static final long serialVersionUID = 1L;
  static final int PLANE_STEPS = 1000;

  /** What the window asks of whoever owns the figure. */
  public interface Actions {
    /** A voxel was clicked. */
    void voxelClicked(PickResult pick);

    /** The snapshot button: show the current frame as an image. */
    void snapshot();

    /** The re-send button (shown where this returns true from {@link #canResend()}). */
    void resend();

    boolean canResend();

    /** The window was closed by the user. */
    void closed();

    /**
     * The Open OME-Zarr button: ask for a multiresolution image and show it in this figure (shown
     * where {@link #canOpen()} is true).
     */
    default void open() {}

    default boolean canOpen() {
      return false;
    }

    /** Where the Movie panel writes AVI files and stacks; null: preview and keyframes only. */
    default MovieOutput movieOutput() {
      return null;
    }
  }

  private final transient Figure figure;
  private final transient Actions actions;
  private final RenderArea area;
  private final JToolBar toolbar = new JToolBar();
  private final JPanel sidebar = new JPanel();
  private final JScrollPane sidebarScroll;
  private final JPanel timeBar = new JPanel(new BorderLayout(6, 0));
  final JComboBox<String> clipMode =
      new JComboBox<>(new String[] {"No clip", "Behind plane", "Slice"});
  final JComboBox<String> renderMode = new JComboBox<>(new String[] {"Composite", "MIP"});
  final JSlider plane = new JSlider(-PLANE_STEPS, PLANE_STEPS, 0);
  final JSpinner sampleRate = new JSpinner(new SpinnerNumberModel(1.0, 0.25, 8.0, 0.25));
  final JSlider time = new JSlider(0, 0, 0);
  final JToggleButton play = new JToggleButton("Play");
  private final JLabel timeLabel = new JLabel();

  /** Which resolution level of a multiresolution image the view is drawn from. */
  final JLabel level = new JLabel();

  private final transient java.util.concurrent.ExecutorService levels =
      java.util.concurrent.Executors.newSingleThreadExecutor(
          r -> {
            Thread t = new Thread(r, "leversc-level-shown");
            t.setDaemon(true);
            return t;
          });
  private transient FigureState levelOf; // the state the level label was last asked for
  private final Timer player;
  final JSpinner playRate = new JSpinner(new SpinnerNumberModel(4.0, 0.5, 60.0, 0.5));
  private long lastStepNanos;
  private int playRun; // counts starts and stops, so a frame painted for an old run is ignored
  private final List<ChannelPanel> channels = new ArrayList<>();
  private transient Volume shownVolume;
  private final String baseTitle;
  final OverlayToggles overlayToggles;
  final ViewHistory history;
  final MoviePanel movies;
  private boolean updating;

  /**
   * @param figure the figure shown
   * @param title the window's title; the image's own title, where it has one, follows it
   * @param actions what the window asks of the figure's owner
   */
  public FigureWindow(Figure figure, String title, Actions actions) {
    super(title);
    this.baseTitle = title;
    this.figure = figure;
    this.actions = actions;
    setDefaultCloseOperation(WindowConstants.DISPOSE_ON_CLOSE);
    area =
        new RenderArea(
            figure,
            pick -> {
              labelsPicked(pick);
              actions.voxelClicked(pick);
            });
    buildToolbar();
    toolbar.addSeparator();
    overlayToggles = new OverlayToggles(figure.model(), toolbar);
    history = new ViewHistory(figure.model());
    area.surface().addKeyListener(history.keys());
    movies = new MoviePanel(figure, actions.movieOutput());
    toolbar.add(MovieDialog.button(this, movies));
    level.setName("level");
    level.setToolTipText(
        "the resolution level the view is drawn from (0 the finest): viewParams.level fixes it");
    toolbar.add(level);
    sidebar.setLayout(new BoxLayout(sidebar, BoxLayout.Y_AXIS));
    JPanel sidebarTop = new SidebarColumn();
    sidebarTop.add(sidebar, BorderLayout.NORTH); // channels stack at the top, unstretched
    sidebarScroll = new JScrollPane(sidebarTop);
    SidebarColumn.configure(sidebarScroll);
    sidebarScroll.setPreferredSize(new Dimension(240, 300));
    sidebarScroll.setBorder(null);
    buildTimeBar();
    player = new Timer(0, e -> playStep()); // one-shot: the next step, once its time has come
    player.setRepeats(false);
    JPanel content = new JPanel(new BorderLayout());
    content.add(toolbar, BorderLayout.NORTH);
    content.add(area, BorderLayout.CENTER);
    content.add(sidebarScroll, BorderLayout.EAST);
    content.add(timeBar, BorderLayout.SOUTH);
    setContentPane(content);
    FigureModel.Listener refresher = (b, n, c) -> SwingUtilities.invokeLater(this::refresh);
    figure.model().addListener(refresher);
    addWindowListener(
        new WindowAdapter() {
          @Override
          public void windowOpened(WindowEvent e) {
            figure.setWindowShown(true);
          }

          @Override
          public void windowClosed(WindowEvent e) {
            figure.setWindowShown(false);
            player.stop();
            levels.shutdownNow();
            figure.model().removeListener(refresher);
            overlayToggles.dispose();
            history.dispose();
            movies.dispose();
            area.dispose();
            actions.closed();
          }
        });
    refresh();
    pack();
  }

  public RenderArea renderArea() {
    return area;
  }

  public JToolBar toolbar() {
    return toolbar;
  }

  public JScrollPane sidebar() {
    return sidebarScroll;
  }

  /** The Movie panel (for scripts and screenshots; the toolbar's "Movie…" opens it). */
  public JPanel moviePanel() {
    return movies;
  }

  public JPanel timeControl() {
    return timeBar;
  }

  /** The controls of channel {@code c} (for tests and scripts that drive the window). */
  ChannelPanel channelPanel(int c) {
    return channels.get(c);
  }

  private void buildToolbar() {
    toolbar.setFloatable(false);
    // Wraps onto more rows rather than cutting controls off at the window's width.
    toolbar.setLayout(
        new ToolbarLayout(
            () -> {
              JScrollPane side = this.sidebarScroll; // made after the toolbar
              return area.getPreferredSize().width
                  + (side != null && side.isVisible() ? side.getPreferredSize().width : 0);
            }));
    JButton reset = new JButton("Reset view");
    reset.addActionListener(e -> edit(FigureState::withViewReset));
    toolbar.add(reset);
    toolbar.addSeparator();
    clipMode.setName("clipMode");
    clipMode.setMaximumSize(clipMode.getPreferredSize());
    clipMode.addActionListener(
        e -> {
          ClipMode mode = ClipMode.values()[clipMode.getSelectedIndex()];
          editView(v -> v.withClipMode(mode));
        });
    toolbar.add(clipMode);
    renderMode.setName("renderMode");
    renderMode.setToolTipText("compositing or maximum intensity projection");
    renderMode.setMaximumSize(renderMode.getPreferredSize());
    renderMode.addActionListener(
        e -> {
          RenderMode mode = RenderMode.values()[renderMode.getSelectedIndex()];
          editView(v -> v.withRenderMode(mode));
        });
    toolbar.add(renderMode);
    toolbar.add(new JLabel(" Plane "));
    plane.setName("plane");
    plane.setToolTipText("sampling plane depth (ctrl+wheel, Page Up/Down)");
    plane.setMaximumSize(new Dimension(160, 24));
    plane.addChangeListener(
        e -> {
          double fraction = plane.getValue() / (double) PLANE_STEPS;
          edit(
              s -> {
                Volume v = s.volume();
                double r = v.sourceGeometry().boundingRadius();
                return s.withView(
                    Navigation.withPlaneOffset(s.view(), v.sourceGeometry(), r * fraction));
              });
        });
    toolbar.add(plane);
    toolbar.addSeparator();
    JButton bg = new JButton("Background");
    bg.addActionListener(
        e -> {
          double[] c = figure.state().view().bgColor();
          Color chosen =
              JColorChooser.showDialog(
                  this, "Background", new Color((float) c[0], (float) c[1], (float) c[2]));
          if (chosen != null) {
            double[] rgb = {
              chosen.getRed() / 255.0, chosen.getGreen() / 255.0, chosen.getBlue() / 255.0
            };
            editView(v -> v.withBgColor(rgb));
          }
        });
    toolbar.add(bg);
    toolbar.add(new JLabel(" Samples "));
    sampleRate.setName("sampleRate");
    sampleRate.setMaximumSize(new Dimension(70, 24));
    sampleRate.setToolTipText("samples per finest voxel spacing");
    sampleRate.addChangeListener(
        e -> {
          double rate = (Double) sampleRate.getValue();
          editView(v -> v.withSampleRate(rate));
        });
    toolbar.add(sampleRate);
    toolbar.addSeparator();
    JButton snapshot = new JButton("Snapshot");
    snapshot.setToolTipText("open the current view as an ImageJ image");
    snapshot.addActionListener(e -> actions.snapshot());
    toolbar.add(snapshot);
    if (actions.canResend()) {
      JButton resend = new JButton("Re-send image");
      resend.setToolTipText("show the source image again, as it is now");
      resend.addActionListener(e -> actions.resend());
      toolbar.add(resend);
    }
    if (actions.canOpen()) {
      JButton open = new JButton("Open OME-Zarr…");
      open.setToolTipText("show a multiresolution image (a directory or an http(s) URL) here");
      open.addActionListener(e -> actions.open());
      toolbar.add(open);
    }
  }

  private void buildTimeBar() {
    play.addActionListener(
        e -> {
          playRun++;
          if (play.isSelected()) {
            player.setInitialDelay(0);
            player.restart();
          } else {
            player.stop();
          }
          play.setText(play.isSelected() ? "Pause" : "Play");
        });
    playRate.setName("playRate");
    playRate.setToolTipText(
        "time points per second Play aims at (each is shown before the next: slower where"
            + " frames take longer)");
    playRate.setMaximumSize(new Dimension(70, 24));
    time.setName("time");
    time.addChangeListener(
        e -> {
          int t = time.getValue();
          editView(v -> v.withTime(t));
        });
    JPanel playControls = new JPanel(new java.awt.FlowLayout(java.awt.FlowLayout.LEFT, 4, 0));
    playControls.add(play);
    playControls.add(playRate);
    playControls.add(new JLabel("/s"));
    timeBar.add(playControls, BorderLayout.WEST);
    timeBar.add(time, BorderLayout.CENTER);
    timeBar.add(timeLabel, BorderLayout.EAST);
  }

  /**
   * One step of Play: the next time point, then the next step once the window painted its frame and
   * the rate's period has passed since this one, so Play never moves past a time point that was not
   * shown (a slow frame slows Play down instead).
   */
  private void playStep() {
    if (!play.isSelected()) {
      return;
    }
    int run = playRun;
    lastStepNanos = System.nanoTime();
    figure
        .model()
        .update(
            s ->
                s.frames() > 1
                    ? s.withView(s.view().withTime((s.view().time() + 1) % s.frames()))
                    : s);
    area.surface()
        .nextPaintedFrame()
        .whenComplete(
            (frame, failed) ->
                SwingUtilities.invokeLater(
                    () -> {
                      if (run != playRun || !play.isSelected()) {
                        return; // paused (or restarted) meanwhile
                      }
                      if (failed != null) {
                        play.doClick(); // drawing failed (the view says why): stop
                        return;
                      }
                      double rate = ((Number) playRate.getValue()).doubleValue();
                      long due = lastStepNanos + (long) (1e9 / rate) - System.nanoTime();
                      player.setInitialDelay((int) Math.max(0, due / 1_000_000));
                      player.restart();
                    }));
  }

  private void editView(UnaryOperator<ViewParams> change) {
    edit(s -> s.withView(change.apply(s.view())));
  }

  /**
   * Applies a control's edit to the state current when it lands, atomically with every other change
   * (a script's POST meanwhile is kept); nothing while the figure is empty or the window is showing
   * the model's values.
   */
  private void edit(UnaryOperator<FigureState> change) {
    if (!updating) {
      figure.model().update(s -> s.volume() == null ? s : change.apply(s));
    }
  }

  /** Shows the model's state in every control. */
  void refresh() {
    updating = true;
    try {
      FigureState s = figure.state();
      Volume v = s.volume();
      String imageTitle = s.link().title();
      setTitle(imageTitle == null ? baseTitle : baseTitle + ": " + imageTitle);
      if (v != shownVolume) {
        rebuildChannels(v);
      }
      for (int c = 0; c < channels.size() && c < s.render().size(); c++) {
        channels.get(c).refresh(s.render().get(c));
      }
      ViewParams view = s.view();
      clipMode.setSelectedIndex(view.clipMode().ordinal());
      renderMode.setSelectedIndex(view.renderMode().ordinal());
      sampleRate.setValue(Math.max(0.25, Math.min(8.0, view.sampleRate())));
      if (v != null) {
        double r = v.sourceGeometry().boundingRadius();
        double offset = Navigation.planeOffset(view, v.sourceGeometry());
        plane.setValue((int) Math.round(Math.max(-1, Math.min(1, offset / r)) * PLANE_STEPS));
      }
      int frames = s.frames();
      time.setMaximum(Math.max(0, frames - 1));
      time.setValue(view.time());
      // 1-based as ImageJ's frame slider, with the 0-based index scripts use (SPEC §2).
      timeLabel.setText(
          "frame " + (view.time() + 1) + " / " + frames + " (t " + view.time() + ") ");
      showLevel(s);
      toolbar.setVisible(s.ui().isShown(UiElement.WEB_TOOLBAR));
      sidebarScroll.setVisible(s.ui().isShown(UiElement.SIDEBAR));
      timeBar.setVisible(frames > 1 && s.ui().isShown(UiElement.CLOCK_BUTTON));
      revalidate();
    } finally {
      updating = false;
    }
  }

  /** A click's ids go to the label channels' panels (to hide or show only that id). */
  private void labelsPicked(PickResult pick) {
    if (pick == null || pick.raw() == null) {
      return;
    }
    java.util.List<org.leversc.fiji.params.ChannelParams> render = figure.state().render();
    for (int c = 0; c < channels.size() && c < pick.raw().length && c < render.size(); c++) {
      if (render.get(c).labels()) {
        channels.get(c).picked(pick.raw()[c]);
      }
    }
  }

  /**
   * Says which level of a multiresolution image the view is drawn from: the fixed level, or for
   * "auto" the finest the view selects (found off the event thread, as a frame finds it); hidden
   * for other images, which have one level.
   */
  private void showLevel(FigureState s) {
    org.leversc.fiji.volume.multires.MultiResolutionImage image = figure.multiResolution();
    if (image == null) {
      levelOf = null; // a level still being found is not wanted any more
      level.setVisible(false);
      return;
    }
    int finest = 0;
    int coarsest = image.grid().levels() - 1;
    String range = " of " + finest + "–" + coarsest;
    level.setVisible(true);
    if (!s.view().autoLevel()) {
      levelOf = null;
      level.setText(" Level " + s.view().level() + range + " (fixed) ");
      return;
    }
    if (levelOf == s) {
      return;
    }
    levelOf = s;
    int w = figure.viewWidth();
    int h = figure.viewHeight();
    levels.execute(
        () -> {
          if (levelOf != s) {
            return; // a newer state is asked for already
          }
          int drawn =
              org.leversc.fiji.render.BrickSelection.select(
                      org.leversc.fiji.render.Scene.of(s, w, h),
                      image.grid(),
                      org.leversc.fiji.render.BrickSelection.MAX_BRICKS)
                  .samplingLevel();
          SwingUtilities.invokeLater(
              () -> {
                if (levelOf == s) {
                  level.setText(" Level " + drawn + range + " (auto) ");
                }
              });
        });
  }

  private void rebuildChannels(Volume v) {
    shownVolume = v;
    sidebar.removeAll();
    channels.clear();
    if (v != null) {
      for (int c = 0; c < v.channels(); c++) {
        ChannelPanel p = new ChannelPanel(figure.model(), c, v.channelInfo().get(c).name());
        int ch = c;
        p.describe(
            v.channelInfo().get(c),
            () -> {
              AutoLevels.Look l = AutoLevels.firstLook(v, ch);
              return new double[] {l.dark(), l.bright(), l.alpha()};
            });
        p.histogram(v, figure.state().view().time());
        channels.add(p);
        sidebar.add(p);
      }
      redrawHistogramsWhenFilled(v);
    }
    sidebar.revalidate();
  }

  /**
   * Where {@code v} is a multiresolution preview still filling in the background, draws its
   * histograms again once it is full (they were counted over what was read so far).
   */
  private void redrawHistogramsWhenFilled(Volume v) {
    org.leversc.fiji.volume.multires.MultiResolutionImage image = figure.multiResolution();
    if (image == null || image.volume() != v || image.previewFilled()) {
      return;
    }
    Runnable[] hear = new Runnable[1];
    hear[0] =
        () -> {
          if (!image.previewFilled()) {
            return;
          }
          image.removePreviewListener(hear[0]);
          SwingUtilities.invokeLater(
              () -> {
                if (shownVolume == v) {
                  for (ChannelPanel p : channels) {
                    p.histogram(v, figure.state().view().time());
                  }
                }
              });
        };
    image.addPreviewListener(hear[0]);
    hear[0].run(); // it may have filled before the listener was added
  }
}
