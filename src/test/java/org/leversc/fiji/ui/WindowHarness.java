package org.leversc.fiji.ui;

import static org.junit.jupiter.api.Assertions.fail;

import java.awt.Component;
import java.awt.Dimension;
import java.awt.GraphicsEnvironment;
import java.awt.event.InputEvent;
import java.awt.event.KeyEvent;
import java.awt.event.MouseEvent;
import java.awt.event.MouseWheelEvent;
import java.util.concurrent.TimeUnit;
import java.util.function.Consumer;
import javax.swing.SwingUtilities;
import org.junit.jupiter.api.Assumptions;
import org.leversc.fiji.figure.Figure;
import org.leversc.fiji.figure.PickResult;
import org.leversc.fiji.render.CpuRenderer;
import org.leversc.fiji.render.Frame;
import org.leversc.fiji.volume.SampleSpheroid;
import org.leversc.fiji.volume.VoxelSource;

/** A figure window on the sample under Xvfb, and synthetic events to drive it. */
final class WindowHarness implements AutoCloseable {

  final Figure figure;
  FigureWindow window;
  Component surface;

  WindowHarness(int width, int height) throws Exception {
    this(width, height, new SampleSpheroid(48, 48, 24));
  }

  WindowHarness(int width, int height, VoxelSource source) throws Exception {
    this(width, height, source, pick -> {});
  }

  /** A window on {@code source} whose voxel clicks go to {@code clicked}. */
  WindowHarness(int width, int height, VoxelSource source, Consumer<PickResult> clicked)
      throws Exception {
    this(width, height, source, clicked, new CpuRenderer(2));
  }

  /** A window on {@code source} drawn by {@code renderer} (e.g. one that holds frames back). */
  WindowHarness(
      int width,
      int height,
      VoxelSource source,
      Consumer<PickResult> clicked,
      org.leversc.fiji.render.Renderer renderer)
      throws Exception {
    if (GraphicsEnvironment.isHeadless()) {
      if (Boolean.getBoolean("leversc.requireGL")) {
        fail("a display is required for the window tests");
      }
      Assumptions.abort("no display");
    }
    figure = new Figure(6, "window test", renderer, width, height, m -> {});
    figure.show(source);
    SwingUtilities.invokeAndWait(
        () -> {
          window =
              new FigureWindow(
                  figure,
                  "window test",
                  new FigureWindow.Actions() {
                    public void voxelClicked(PickResult pick) {
                      clicked.accept(pick);
                    }

                    public void snapshot() {}

                    public void resend() {}

                    public boolean canResend() {
                      return false;
                    }

                    public void closed() {}
                  });
          window.renderArea().setPreferredSize(new Dimension(width, height));
          window.pack();
          window.setVisible(true);
        });
    surface = window.renderArea().surface();
    flush();
  }

  @Override
  public void close() throws Exception {
    if (window != null) {
      SwingUtilities.invokeAndWait(window::dispose);
    }
    figure.close();
  }

  static void flush() throws Exception {
    SwingUtilities.invokeAndWait(() -> {});
  }

  /** Flushes the event queue until the model's listeners' refreshes have run. */
  static void settle() throws Exception {
    for (int i = 0; i < 3; i++) {
      flush();
    }
  }

  void mouse(int id, int x, int y, int modifiers, int button, int clicks) throws Exception {
    SwingUtilities.invokeAndWait(
        () ->
            surface.dispatchEvent(
                new MouseEvent(
                    surface,
                    id,
                    System.currentTimeMillis(),
                    modifiers,
                    x,
                    y,
                    clicks,
                    false,
                    button)));
  }

  void drag(int x0, int y0, int x1, int y1) throws Exception {
    drag(x0, y0, x1, y1, 0);
  }

  /** A left-button drag in four steps, with modifier keys held (e.g. shift to pan). */
  void drag(int x0, int y0, int x1, int y1, int modifiers) throws Exception {
    int down = modifiers | InputEvent.BUTTON1_DOWN_MASK;
    mouse(MouseEvent.MOUSE_PRESSED, x0, y0, down, MouseEvent.BUTTON1, 1);
    for (int k = 1; k <= 4; k++) {
      mouse(
          MouseEvent.MOUSE_DRAGGED,
          x0 + (x1 - x0) * k / 4,
          y0 + (y1 - y0) * k / 4,
          down,
          MouseEvent.NOBUTTON,
          0);
    }
    mouse(MouseEvent.MOUSE_RELEASED, x1, y1, modifiers, MouseEvent.BUTTON1, 1);
  }

  void wheel(int x, int y, int clicks, int modifiers) throws Exception {
    SwingUtilities.invokeAndWait(
        () ->
            surface.dispatchEvent(
                new MouseWheelEvent(
                    surface,
                    MouseEvent.MOUSE_WHEEL,
                    System.currentTimeMillis(),
                    modifiers,
                    x,
                    y,
                    0,
                    false,
                    MouseWheelEvent.WHEEL_UNIT_SCROLL,
                    1,
                    clicks)));
  }

  void key(int code, int modifiers) throws Exception {
    SwingUtilities.invokeAndWait(
        () ->
            surface.dispatchEvent(
                new KeyEvent(
                    surface,
                    KeyEvent.KEY_PRESSED,
                    System.currentTimeMillis(),
                    modifiers,
                    code,
                    KeyEvent.CHAR_UNDEFINED)));
  }

  /** The render area's next painted full frame of the current state. */
  Frame shown() throws Exception {
    return window.renderArea().surface().nextPaintedFrame().get(30, TimeUnit.SECONDS);
  }

  int cx() {
    return surface.getWidth() / 2;
  }

  int cy() {
    return surface.getHeight() / 2;
  }
}
