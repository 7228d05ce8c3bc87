package org.leversc.fiji.ui;

import java.awt.Color;
import java.awt.Dimension;
import java.awt.Font;
import java.awt.event.KeyAdapter;
import java.awt.event.KeyEvent;
import java.awt.event.MouseAdapter;
import java.awt.event.MouseEvent;
import java.awt.event.MouseWheelEvent;
import java.util.Locale;
import java.util.function.BiFunction;
import java.util.function.Consumer;
import javax.swing.JLabel;
import javax.swing.JLayeredPane;
import javax.swing.SwingUtilities;
import org.leversc.fiji.DaemonThreads;
import org.leversc.fiji.figure.ChangeListener;
import org.leversc.fiji.figure.Figure;
import org.leversc.fiji.figure.PickResult;
import org.leversc.fiji.math.VolumeGeometry;
import org.leversc.fiji.params.FigureState;
import org.leversc.fiji.params.UiElement;
import org.leversc.fiji.params.ViewParams;
import org.leversc.fiji.volume.Volume;

/**
 * The render area of a figure window: the figure's own frames (drawn by its renderer, GL or CPU, on
 * its render thread, so the window never blocks on a frame), the voxel readout at the bottom left,
 * and the mouse and keyboard navigation.
 *
 * <p>Drag rotates (arcball), shift- or right-drag pans, the wheel zooms, ctrl- or alt-wheel (and
 * Page Up/Down) moves the sampling plane, double-click or R resets the view, C cycles the clip
 * mode. While the user drags, frames are previews kept to the figure's time budget ({@link
 * Figure#preview()}: resolution and sample step adapt so that they keep coming at 15 a second), and
 * the full frame follows once the mouse rests or is released.
 */
public final class RenderArea extends JLayeredPane {

  private static final long serialVersionUID = 1L;

  private final transient Figure figure;
  private final transient Consumer<PickResult> onVoxelClick;
  private final FrameView surface;
  private final JLabel readout = new JLabel();
  private final JLabel warning = new JLabel(); // bricks of a multiresolution image that failed
  private final transient org.leversc.fiji.figure.FrameListener failures =
      (frame, version, preview) -> SwingUtilities.invokeLater(this::showFailures);
  private final transient ChangeListener changes = this::sceneChanged;
  private String readoutText = "";
  // The mouse position the readout speaks of (event thread): the last one over the area, kept
  // when the mouse leaves so that the readout stays true to the image, time and plane shown (it
  // was left stale when a script replaced the image); x < 0 before the mouse ever came.
  private volatile int mouseX = -1;
  private volatile int mouseY = -1;
  private double deviceScale; // 0: the screen's

  /**
   * @param figure the figure shown
   * @param onVoxelClick hears a click on a voxel (not a drag), with its pick
   */
  public RenderArea(Figure figure, Consumer<PickResult> onVoxelClick) {
    this.figure = figure;
    this.onVoxelClick = onVoxelClick;
    surface = new FrameView(figure);
    surface.setFocusable(true);
    add(surface, JLayeredPane.DEFAULT_LAYER);
    readout.setOpaque(true);
    readout.setBackground(new Color(0, 0, 0, 160));
    readout.setForeground(Color.WHITE);
    readout.setFont(new Font(Font.MONOSPACED, Font.PLAIN, 12));
    add(readout, JLayeredPane.PALETTE_LAYER);
    warning.setOpaque(true);
    warning.setBackground(new Color(120, 0, 0, 200));
    warning.setForeground(Color.WHITE);
    warning.setVisible(false);
    add(warning, JLayeredPane.PALETTE_LAYER);
    figure.addFrameListener(failures);
    setPreferredSize(new Dimension(figure.viewWidth(), figure.viewHeight()));
    Gestures g = new Gestures();
    surface.addMouseListener(g);
    surface.addMouseMotionListener(g);
    surface.addMouseWheelListener(g);
    surface.addKeyListener(new Keys());
    figure.addChangeListener(changes);
    sceneChanged();
  }

  /**
   * Device pixels per pixel of the area: the screen's scale (2 on a HiDPI screen scaled 200 %), or
   * the one set by {@link #setDeviceScale}.
   */
  double deviceScale() {
    if (deviceScale > 0) {
      return deviceScale;
    }
    java.awt.GraphicsConfiguration gc = getGraphicsConfiguration();
    return gc == null ? 1 : Math.max(1, gc.getDefaultTransform().getScaleX());
  }

  /** Overrides the screen's scale (0: the screen's again), e.g. to test HiDPI on any screen. */
  void setDeviceScale(double scale) {
    deviceScale = scale;
    revalidate();
    doLayout();
  }

  /** The component that shows the figure's frames. */
  public FrameView surface() {
    return surface;
  }

  /**
   * Shows, at the top of the area, that bricks of the multiresolution image shown could not be read
   * (drawn from a coarser level there), naming the first; hides it otherwise.
   */
  private void showFailures() {
    String text = figure.brickErrors(figure.state());
    if (text == null) {
      warning.setVisible(false);
      return;
    }
    warning.setText(" " + text + " (drawn from a coarser level there) ");
    warning.setToolTipText(text);
    warning.setVisible(true);
    doLayout();
  }

  /** The warning shown about bricks that could not be read, or null where none is shown. */
  public String failureText() {
    return warning.isVisible() ? warning.getText().trim() : null;
  }

  /** The readout text currently shown (empty where the mouse is outside the volume). */
  public String readoutText() {
    return readoutText;
  }

  public JLabel readoutLabel() {
    return readout;
  }

  @Override
  public void doLayout() {
    int w = getWidth();
    int h = getHeight();
    surface.setBounds(0, 0, w, h);
    Dimension d = readout.getPreferredSize();
    readout.setBounds(4, h - d.height - 4, d.width, d.height);
    Dimension e = warning.getPreferredSize();
    warning.setBounds(4, 4, Math.min(e.width, Math.max(1, w - 8)), e.height);
    // Frames at device pixels: on a screen scaled by s (HiDPI), the view is s times the area.
    double scale = deviceScale();
    int dw = (int) Math.round(w * scale);
    int dh = (int) Math.round(h * scale);
    if (w > 0 && h > 0 && (dw != figure.viewWidth() || dh != figure.viewHeight())) {
      figure.setViewSize(dw, dh);
    }
  }

  private void sceneChanged() {
    figure.requestDraw();
    // The voxel under a resting mouse changes with the view (Page Up/Down) and the image.
    SwingUtilities.invokeLater(
        () -> {
          if (mouseX >= 0) {
            showReadout(mouseX, mouseY);
          } else {
            readout.setVisible(
                figure.state().isShown(UiElement.COORDINATES) && !readoutText.isEmpty());
          }
        });
  }

  /** A gesture: previews within the figure's time budget; the full frame once the mouse rests. */
  private void interacting() {
    figure.preview();
  }

  /**
   * Updates the readout for a mouse position. A multiresolution image's raw values come from its
   * finest level, which may mean I/O: that pick runs off the event thread and the readout follows
   * when it answers, if the mouse has not moved on.
   */
  void showReadout(int x, int y) {
    mouseX = x;
    mouseY = y;
    double scale = deviceScale();
    if (!figure.state().isMultiResolution()) {
      applyReadout(figure.pick(x * scale, y * scale));
      return;
    }
    picks.execute(
        () -> {
          if (mouseX != x || mouseY != y) {
            return; // moved on before this pick started
          }
          PickResult p;
          try {
            p = figure.pick(x * scale, y * scale);
          } catch (RuntimeException e) {
            p = null; // a chunk that cannot be read: no readout, the view stays
          }
          PickResult done = p;
          SwingUtilities.invokeLater(
              () -> {
                if (mouseX == x && mouseY == y) {
                  applyReadout(done);
                }
              });
        });
  }

  /** Picks that may read the disk, one at a time, off the event thread. */
  private final transient java.util.concurrent.ExecutorService picks =
      java.util.concurrent.Executors.newSingleThreadExecutor(
          DaemonThreads.named("leversc-readout"));

  private void applyReadout(PickResult p) {
    Volume v = figure.volume();
    if (p == null || v == null || !p.inside()) {
      readoutText = "";
    } else {
      // Voxel indices are 0-based; slice and frame as ImageJ labels them, 1-based (SPEC §2).
      int z = p.voxel()[2];
      StringBuilder sb =
          new StringBuilder(
              String.format(
                  Locale.ROOT,
                  " x %d  y %d  slice %d (z %d)",
                  p.voxel()[0],
                  p.voxel()[1],
                  z + 1,
                  z));
      if (v.frames() > 1) {
        sb.append(String.format(Locale.ROOT, "  frame %d (t %d)", p.time() + 1, p.time()));
      }
      for (int c = 0; c < p.values().length; c++) {
        sb.append("  ").append(v.channelInfo().get(c).name()).append(' ');
        sb.append(ReadoutFormat.raw(p.raw()[c]));
        sb.append(String.format(Locale.ROOT, " (%.3f)", p.values()[c]));
      }
      readoutText = sb.append(' ').toString();
    }
    readout.setText(
        ReadoutText.wrap(readoutText, getFontMetrics(readout.getFont()), getWidth() - 8));
    readout.setVisible(figure.state().isShown(UiElement.COORDINATES) && !readoutText.isEmpty());
    doLayout();
  }

  /**
   * Applies a gesture to the view current when it lands (a script's change meanwhile is kept, the
   * gesture's delta goes on top); nothing while the figure is empty.
   */
  private void gesture(BiFunction<ViewParams, VolumeGeometry, ViewParams> change) {
    figure
        .model()
        .update(
            s ->
                s.volume() == null
                    ? s
                    : s.withView(change.apply(s.view(), s.volume().sourceGeometry())));
  }

  private void edit(java.util.function.UnaryOperator<FigureState> change) {
    figure.model().update(s -> s.volume() == null ? s : change.apply(s));
  }

  private final class Gestures extends MouseAdapter {
    private int lastX;
    private int lastY;
    private int pressX;
    private int pressY;
    private boolean dragged;

    @Override
    public void mousePressed(MouseEvent e) {
      surface.requestFocusInWindow();
      lastX = pressX = e.getX();
      lastY = pressY = e.getY();
      dragged = false;
    }

    @Override
    public void mouseDragged(MouseEvent e) {
      if (figure.volume() == null) {
        return;
      }
      if (Math.abs(e.getX() - pressX) + Math.abs(e.getY() - pressY) > 2) {
        dragged = true;
      }
      int w = getWidth();
      int h = getHeight();
      int x0 = lastX;
      int y0 = lastY;
      int x1 = e.getX();
      int y1 = e.getY();
      if (e.isShiftDown() || SwingUtilities.isRightMouseButton(e)) {
        gesture((v, g) -> Navigation.pan(v, g, x1 - x0, y1 - y0, w, h));
      } else {
        gesture((v, g) -> Navigation.rotate(v, x0, y0, x1, y1, w, h));
      }
      lastX = x1;
      lastY = y1;
      interacting();
      showReadout(e.getX(), e.getY());
    }

    @Override
    public void mouseReleased(MouseEvent e) {
      figure.endPreview();
      if (!dragged && SwingUtilities.isLeftMouseButton(e) && e.getClickCount() == 1) {
        PickResult p = figure.pick(e.getX() * deviceScale(), e.getY() * deviceScale());
        if (p != null && p.inside()) {
          onVoxelClick.accept(p);
        }
      }
    }

    @Override
    public void mouseClicked(MouseEvent e) {
      if (e.getClickCount() == 2 && figure.volume() != null) {
        edit(FigureState::withViewReset);
      }
    }

    @Override
    public void mouseMoved(MouseEvent e) {
      showReadout(e.getX(), e.getY());
    }

    @Override
    public void mouseEntered(MouseEvent e) {
      surface.requestFocusInWindow(); // keys work without a click (which would also pick)
    }

    @Override
    public void mouseWheelMoved(MouseWheelEvent e) {
      if (figure.volume() == null) {
        return;
      }
      double clicks = e.getPreciseWheelRotation();
      if (e.isControlDown() || e.isAltDown()) {
        gesture((v, g) -> Navigation.movePlane(v, g, clicks));
      } else {
        gesture((v, g) -> Navigation.zoom(v, clicks));
      }
      interacting();
      showReadout(e.getX(), e.getY());
    }
  }

  private final class Keys extends KeyAdapter {
    @Override
    public void keyPressed(KeyEvent e) {
      if (figure.volume() == null) {
        return;
      }
      switch (e.getKeyCode()) {
        case KeyEvent.VK_R -> edit(FigureState::withViewReset);
        case KeyEvent.VK_C -> gesture((v, g) -> Navigation.nextClipMode(v));
        case KeyEvent.VK_PAGE_UP -> gesture((v, g) -> Navigation.movePlane(v, g, -1));
        case KeyEvent.VK_PAGE_DOWN -> gesture((v, g) -> Navigation.movePlane(v, g, 1));
        default -> {
          return;
        }
      }
      e.consume();
    }
  }

  /** Releases what the area holds on the figure (its listeners). */
  public void dispose() {
    picks.shutdownNow();
    figure.removeChangeListener(changes);
    figure.removeFrameListener(surface);
    figure.removeFrameListener(failures);
  }
}
