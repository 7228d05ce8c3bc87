package org.leversc.fiji.ui;

import java.awt.BorderLayout;
import java.awt.FlowLayout;
import java.awt.GridLayout;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.CancellationException;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.atomic.AtomicBoolean;
import javax.swing.BorderFactory;
import javax.swing.DefaultListModel;
import javax.swing.JButton;
import javax.swing.JComboBox;
import javax.swing.JFileChooser;
import javax.swing.JLabel;
import javax.swing.JList;
import javax.swing.JPanel;
import javax.swing.JProgressBar;
import javax.swing.JScrollPane;
import javax.swing.JSpinner;
import javax.swing.JToggleButton;
import javax.swing.ListSelectionModel;
import javax.swing.SpinnerNumberModel;
import javax.swing.SwingUtilities;
import javax.swing.Timer;
import org.leversc.fiji.DaemonThreads;
import org.leversc.fiji.figure.Figure;
import org.leversc.fiji.math.Mat3;
import org.leversc.fiji.math.Quaternion;
import org.leversc.fiji.params.FigureState;
import org.leversc.fiji.params.Keyframe;
import org.leversc.fiji.params.Movie;
import org.leversc.fiji.params.ParamsJson;

/**
 * Movies without code (SPEC §7): keyframes taken from the current view, listed, reordered, deleted
 * and timed; previewed in the window; written at a chosen size and rate as AVI or an ImageJ stack,
 * off the event thread with progress and cancel; "Record 360°" turns the current view once about
 * the screen's vertical axis. Keyframes save and load as the JSON of {@link Movie}.
 */
final class MoviePanel extends JPanel {

  private static final long serialVersionUID = 1L;

  private final transient Figure figure;
  private final transient MovieOutput output;
  final DefaultListModel<Keyframe> keyframes = new DefaultListModel<>();
  final JList<Keyframe> list = new JList<>(keyframes);
  final JSpinner seconds =
      new JSpinner(new SpinnerNumberModel(2.0, 0.1, Keyframe.MAX_SECONDS, 0.5));
  final JSpinner fps = new JSpinner(new SpinnerNumberModel(25.0, 1.0, Movie.MAX_FPS, 1.0));
  final JSpinner width;
  final JSpinner height;
  final JSpinner turnSeconds = new JSpinner(new SpinnerNumberModel(6.0, 0.5, 600.0, 0.5));
  final JComboBox<String> format = new JComboBox<>(new String[] {"AVI file", "ImageJ stack"});
  final JToggleButton preview = new JToggleButton("Preview");
  final JButton write = new JButton("Write movie…");
  final JButton turn = new JButton("Record 360°");
  final JButton cancel = new JButton("Cancel");
  final JProgressBar progress = new JProgressBar();
  final JLabel status = new JLabel(" ");
  private final Timer previewTimer;
  private transient Movie previewing;
  private int previewFrame;
  private final transient AtomicBoolean cancelled = new AtomicBoolean();
  private final transient ExecutorService worker =
      Executors.newSingleThreadExecutor(DaemonThreads.named("leversc-movie"));

  /**
   * @param output writes the frames (AVI, stack), or null where there is no writer: the panel then
   *     previews and saves keyframes only
   */
  MoviePanel(Figure figure, MovieOutput output) {
    super(new BorderLayout(4, 4));
    this.figure = figure;
    this.output = output;
    setBorder(BorderFactory.createEmptyBorder(6, 6, 6, 6));
    width =
        new JSpinner(
            new SpinnerNumberModel(
                Math.max(16, figure.viewWidth()), 16, Figure.MAX_CAPTURE_SIZE, 16));
    height =
        new JSpinner(
            new SpinnerNumberModel(
                Math.max(16, figure.viewHeight()), 16, Figure.MAX_CAPTURE_SIZE, 16));
    list.setSelectionMode(ListSelectionModel.SINGLE_SELECTION);
    list.setVisibleRowCount(6);
    list.setCellRenderer(
        (l, k, index, selected, focus) -> {
          JLabel c = new JLabel(describe(index, k));
          c.setOpaque(true);
          c.setBackground(selected ? l.getSelectionBackground() : l.getBackground());
          c.setForeground(selected ? l.getSelectionForeground() : l.getForeground());
          return c;
        });
    list.addListSelectionListener(
        e -> {
          Keyframe k = list.getSelectedValue();
          if (k != null) {
            seconds.setValue(k.seconds());
          }
        });
    seconds.setToolTipText("seconds from the selected keyframe to the next");
    seconds.addChangeListener(
        e -> {
          int i = list.getSelectedIndex();
          double s = (Double) seconds.getValue();
          if (i >= 0 && keyframes.get(i).seconds() != s) {
            keyframes.set(i, keyframes.get(i).withSeconds(s));
          }
        });

    JPanel edit = new JPanel(new GridLayout(0, 1, 2, 2));
    edit.add(button("Add keyframe", "the current view and render parameters", this::addKeyframe));
    edit.add(button("Delete", "delete the selected keyframe", this::deleteSelected));
    edit.add(button("Up", "move the selected keyframe earlier", () -> moveSelected(-1)));
    edit.add(button("Down", "move the selected keyframe later", () -> moveSelected(1)));
    edit.add(button("Go to", "show the selected keyframe in the window", this::goToSelected));
    edit.add(button("Save…", "save the keyframes as JSON", this::saveDialog));
    edit.add(button("Load…", "load keyframes from JSON", this::loadDialog));
    add(new JScrollPane(list), BorderLayout.CENTER);
    add(edit, BorderLayout.EAST);

    JPanel settings = new JPanel(new GridLayout(0, 4, 4, 2));
    settings.add(new JLabel("seconds"));
    settings.add(seconds);
    settings.add(new JLabel("fps"));
    settings.add(fps);
    settings.add(new JLabel("width"));
    settings.add(width);
    settings.add(new JLabel("height"));
    settings.add(height);
    settings.add(new JLabel("360° in s"));
    settings.add(turnSeconds);
    settings.add(new JLabel("output"));
    settings.add(format);
    JPanel run = new JPanel(new FlowLayout(FlowLayout.LEFT, 4, 0));
    preview.setToolTipText("play the keyframes in the window");
    preview.addActionListener(e -> togglePreview());
    write.setToolTipText("render the keyframe movie at this size and rate");
    write.addActionListener(e -> writeDialog(false));
    turn.setToolTipText("one turn of the current view about the screen's vertical axis");
    turn.addActionListener(e -> writeDialog(true));
    cancel.addActionListener(e -> cancelled.set(true));
    cancel.setEnabled(false);
    write.setEnabled(output != null);
    turn.setEnabled(output != null);
    run.add(preview);
    run.add(write);
    run.add(turn);
    run.add(cancel);
    progress.setStringPainted(true);
    JPanel south = new JPanel(new BorderLayout(2, 2));
    south.add(settings, BorderLayout.NORTH);
    south.add(run, BorderLayout.CENTER);
    JPanel bottom = new JPanel(new BorderLayout());
    bottom.add(progress, BorderLayout.NORTH);
    bottom.add(status, BorderLayout.SOUTH);
    south.add(bottom, BorderLayout.SOUTH);
    add(south, BorderLayout.SOUTH);
    previewTimer = new Timer(40, e -> previewStep());
  }

  /**
   * A keyframe's line in the list: its number, time, zoom, clip mode and rotation, so keyframes
   * that differ only in how the volume is turned are told apart.
   */
  static String describe(int index, Keyframe k) {
    return String.format(
        Locale.ROOT,
        "%d.  %.1f s  zoom %.2f  clip %d  %s",
        index + 1,
        k.seconds(),
        k.view().zoom(),
        k.view().clipMode().code(),
        rotation(k.view().worldRot()));
  }

  /**
   * A rotation as its angle about its axis, e.g. {@code "turned 30° about (0.00, 1.00, 0.00)"}, or
   * {@code "not turned"}.
   */
  static String rotation(double[] worldRot) {
    Quaternion q = Quaternion.of(Mat3.fromColumnMajor4x4(worldRot)).normalized();
    double w = q.w();
    double x = q.x();
    double y = q.y();
    double z = q.z();
    if (w < 0) { // the same rotation; this one turns by at most 180°
      w = -w;
      x = -x;
      y = -y;
      z = -z;
    }
    double s = Math.sqrt(x * x + y * y + z * z);
    double degrees = Math.toDegrees(2 * Math.atan2(s, w));
    if (degrees < 0.05) {
      return "not turned";
    }
    return String.format(
        Locale.ROOT, "turned %.1f° about (%.2f, %.2f, %.2f)", degrees, x / s, y / s, z / s);
  }

  private static JButton button(String label, String tip, Runnable r) {
    JButton b = new JButton(label);
    b.setToolTipText(tip);
    b.addActionListener(e -> r.run());
    return b;
  }

  void addKeyframe() {
    FigureState s = figure.state();
    if (s.volume() == null) {
      status.setText("no image to take a keyframe of");
      return;
    }
    int at = list.getSelectedIndex() < 0 ? keyframes.size() : list.getSelectedIndex() + 1;
    keyframes.add(at, Keyframe.of(s, (Double) seconds.getValue()));
    list.setSelectedIndex(at);
  }

  void deleteSelected() {
    int i = list.getSelectedIndex();
    if (i >= 0) {
      keyframes.remove(i);
      list.setSelectedIndex(Math.min(i, keyframes.size() - 1));
    }
  }

  void moveSelected(int by) {
    int i = list.getSelectedIndex();
    int j = i + by;
    if (i >= 0 && j >= 0 && j < keyframes.size()) {
      Keyframe k = keyframes.remove(i);
      keyframes.add(j, k);
      list.setSelectedIndex(j);
    }
  }

  private void goToSelected() {
    Keyframe k = list.getSelectedValue();
    if (k != null) {
      figure.model().update(s -> s.volume() == null ? s : new Movie(List.of(k), 1).frame(s, 0));
    }
  }

  /** The keyframe movie at the chosen rate (throws where there are no keyframes). */
  Movie movie() {
    List<Keyframe> k = new ArrayList<>();
    for (int i = 0; i < keyframes.size(); i++) {
      k.add(keyframes.get(i));
    }
    return new Movie(k, (Double) fps.getValue());
  }

  private void togglePreview() {
    if (preview.isSelected()) {
      try {
        previewing = movie();
      } catch (IllegalArgumentException e) {
        status.setText(e.getMessage());
        preview.setSelected(false);
        return;
      }
      previewFrame = 0;
      previewTimer.setDelay((int) Math.round(1000 / previewing.fps()));
      previewTimer.start();
    } else {
      previewTimer.stop();
    }
  }

  private void previewStep() {
    Movie m = previewing;
    int k = previewFrame++;
    if (m == null || k >= m.frames()) {
      previewTimer.stop();
      preview.setSelected(false);
      return;
    }
    figure.model().update(s -> s.volume() == null ? s : m.frame(s, k));
  }

  void saveKeyframes(Path file) throws IOException {
    Files.write(file, ParamsJson.bytes(movie().toJson()));
  }

  void loadKeyframes(Path file) throws IOException {
    Movie m = Movie.fromJson(ParamsJson.parse(file), figure.state());
    keyframes.clear();
    m.keyframes().forEach(keyframes::addElement);
    fps.setValue(m.fps());
    list.setSelectedIndex(keyframes.size() - 1);
  }

  private void saveDialog() {
    JFileChooser c = new JFileChooser();
    if (c.showSaveDialog(this) == JFileChooser.APPROVE_OPTION) {
      report(() -> saveKeyframes(c.getSelectedFile().toPath()), "saved");
    }
  }

  private void loadDialog() {
    JFileChooser c = new JFileChooser();
    if (c.showOpenDialog(this) == JFileChooser.APPROVE_OPTION) {
      report(() -> loadKeyframes(c.getSelectedFile().toPath()), "loaded");
    }
  }

  private interface IoAction {
    void run() throws IOException;
  }

  private void report(IoAction a, String done) {
    try {
      a.run();
      status.setText(done);
    } catch (IOException | IllegalArgumentException e) {
      status.setText("failed: " + e.getMessage());
    }
  }

  private void writeDialog(boolean turntable) {
    Path file = null;
    if (format.getSelectedIndex() == 0) {
      JFileChooser c = new JFileChooser();
      if (c.showSaveDialog(this) != JFileChooser.APPROVE_OPTION) {
        return;
      }
      file = c.getSelectedFile().toPath();
      if (!file.getFileName().toString().toLowerCase(Locale.ROOT).endsWith(".avi")) {
        file = file.resolveSibling(file.getFileName() + ".avi");
      }
    }
    start(turntable, file);
  }

  /**
   * Starts writing the keyframe movie (or the 360° turn) to an AVI file, or to a stack where {@code
   * file} is null, on the panel's worker thread.
   *
   * @return completes when the movie is written, exceptionally where it failed or was cancelled
   */
  CompletableFuture<Void> start(boolean turntable, Path file) {
    CompletableFuture<Void> result = new CompletableFuture<>();
    Movie m;
    try {
      m =
          turntable
              ? Movie.turntable(
                  Keyframe.of(figure.state(), 1),
                  (Double) turnSeconds.getValue(),
                  (Double) fps.getValue())
              : movie();
    } catch (IllegalArgumentException e) {
      status.setText(e.getMessage());
      result.completeExceptionally(e);
      return result;
    }
    if (output == null || figure.volume() == null) {
      IllegalStateException e = new IllegalStateException("nothing to write with");
      result.completeExceptionally(e);
      return result;
    }
    int w = (Integer) width.getValue();
    int h = (Integer) height.getValue();
    double rate = m.fps();
    String title = figure.title() + (turntable ? " 360°" : " movie");
    cancelled.set(false);
    setRunning(true, m.frames());
    worker.execute(
        () -> {
          String outcome;
          Throwable failure = null;
          try {
            MovieOutput.Sink sink = output.open(file, w, h, rate, title);
            MovieRecorder.record(
                figure,
                m,
                w,
                h,
                sink,
                k -> SwingUtilities.invokeLater(() -> progress.setValue(k)),
                cancelled::get);
            outcome = m.frames() + " frames written" + (file == null ? "" : " to " + file);
          } catch (CancellationException e) {
            outcome = "cancelled";
            failure = e;
          } catch (IOException | RuntimeException e) {
            outcome = "failed: " + e.getMessage();
            failure = e;
          }
          String said = outcome;
          Throwable failed = failure;
          SwingUtilities.invokeLater( // after the progress updates queued before it
              () -> {
                setRunning(false, 0);
                status.setText(said);
                if (failed == null) {
                  result.complete(null);
                } else {
                  result.completeExceptionally(failed);
                }
              });
        });
    return result;
  }

  private void setRunning(boolean running, int frames) {
    if (running) {
      progress.setMaximum(frames);
      progress.setValue(0);
      status.setText("writing " + frames + " frames…");
    }
    write.setEnabled(!running && output != null);
    turn.setEnabled(!running && output != null);
    cancel.setEnabled(running);
  }

  /** Stops the preview and the worker (the window is closing). */
  void dispose() {
    previewTimer.stop();
    cancelled.set(true);
    worker.shutdown();
  }
}
