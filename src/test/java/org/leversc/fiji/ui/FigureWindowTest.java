package org.leversc.fiji.ui;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.event.InputEvent;
import java.awt.event.KeyEvent;
import java.awt.event.MouseEvent;
import java.util.ArrayList;
import java.util.List;
import javax.swing.SwingUtilities;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.leversc.fiji.figure.Figure;
import org.leversc.fiji.figure.PickResult;
import org.leversc.fiji.math.Mat3;
import org.leversc.fiji.params.ClipMode;
import org.leversc.fiji.params.RenderMode;
import org.leversc.fiji.params.ViewParams;
import org.leversc.fiji.render.Frame;
import org.leversc.fiji.volume.SampleSpheroid;

/** The real window under Xvfb, driven by synthetic mouse and key events. */
class FigureWindowTest {

  private final List<PickResult> clicks = new ArrayList<>();
  private WindowHarness h;
  private Figure figure;
  private FigureWindow window;

  @BeforeEach
  void open() throws Exception {
    h = new WindowHarness(160, 120, new SampleSpheroid(48, 48, 24), clicks::add);
    figure = h.figure;
    window = h.window;
  }

  @AfterEach
  void close() throws Exception {
    if (h != null) {
      h.close();
    }
  }

  private static void flush() throws Exception {
    WindowHarness.flush();
  }

  private void mouse(int id, int x, int y, int modifiers, int button, int clicks) throws Exception {
    h.mouse(id, x, y, modifiers, button, clicks);
  }

  private void drag(int x0, int y0, int x1, int y1, int modifiers) throws Exception {
    h.drag(x0, y0, x1, y1, modifiers);
  }

  private void wheel(int x, int y, int clicks, int modifiers) throws Exception {
    h.wheel(x, y, clicks, modifiers);
  }

  private void key(int code) throws Exception {
    h.key(code, 0);
  }

  /** What the render area shows now (its next painted frame of the current state). */
  private Frame shown() throws Exception {
    return h.shown();
  }

  private int cx() {
    return h.cx();
  }

  private int cy() {
    return h.cy();
  }

  @Test
  void draggingRotatesTheViewAndTheImage() throws Exception {
    Frame before = shown();
    drag(cx() - 20, cy(), cx() + 20, cy(), 0);
    ViewParams v = figure.state().view();
    assertTrue(v.rotation().get(0, 2) != 0, "rotated about y: " + v);
    assertEquals(0, v.rotation().orthonormalityError(), 1e-9);
    assertEquals(1.0, figure.previewScale(), "refined on release");
    assertFalse(figure.previewing(), "previews end on release");
    Frame after = shown();
    assertTrue(after.difference(before)[0] > 1, "the picture turned");
  }

  @Test
  void shiftDraggingPansAndTheWheelZooms() throws Exception {
    drag(cx(), cy(), cx() + 20, cy() - 10, InputEvent.SHIFT_DOWN_MASK);
    double[] pan = figure.state().view().pan();
    assertTrue(pan[0] > 0 && pan[1] < 0, "panned right and up");
    assertEquals(Mat3.identity().toColumnMajor4x4()[0], figure.state().view().worldRot()[0]);
    Frame before = shown();
    wheel(cx(), cy(), -3, 0);
    assertEquals(1 - Math.pow(Navigation.ZOOM_STEP, -3), figure.state().view().zoom(), 1e-12);
    assertTrue(shown().difference(before)[0] > 1, "the picture grew");
  }

  @Test
  void ctrlWheelAndPageKeysMoveThePlane() throws Exception {
    double z0 = figure.state().view().planeCenter()[2];
    wheel(cx(), cy(), 2, InputEvent.CTRL_DOWN_MASK);
    double z1 = figure.state().view().planeCenter()[2];
    // Two steps of the finest spacing (x: 80/48 µm) away, in z voxels of 80/24 µm.
    assertEquals(z0 + 2 * (80.0 / 48) / (80.0 / 24), z1, 1e-9, "two finest steps away");
    key(KeyEvent.VK_PAGE_UP);
    assertTrue(figure.state().view().planeCenter()[2] < z1);
    assertEquals(0, figure.state().view().zoom(), "ctrl-wheel does not zoom");
  }

  @Test
  void clipModesFromKeysComboAndApiAreOneState() throws Exception {
    Frame off = shown();
    key(KeyEvent.VK_C);
    assertEquals(ClipMode.BEHIND_PLANE, figure.state().view().clipMode());
    flush();
    assertEquals(1, window.clipMode.getSelectedIndex(), "the combo follows");
    SwingUtilities.invokeAndWait(() -> window.clipMode.setSelectedIndex(2));
    assertEquals(ClipMode.SLICE, figure.state().view().clipMode());
    Frame slice = shown();
    assertTrue(slice.difference(off)[0] > 1, "the slice looks different");
    figure.model().updateView(v -> v.withClipMode(ClipMode.OFF));
    flush();
    flush();
    assertEquals(0, window.clipMode.getSelectedIndex(), "an API change shows in the window");
    key(KeyEvent.VK_R);
    assertEquals(
        ViewParams.defaults(figure.volume().sourceGeometry().centreVoxel().toArray()).zoom(),
        figure.state().view().zoom());
  }

  @Test
  void theRenderModeComboAndTheApiAreOneState() throws Exception {
    Frame composite = shown();
    SwingUtilities.invokeAndWait(() -> window.renderMode.setSelectedIndex(1));
    assertEquals(RenderMode.MIP, figure.state().view().renderMode());
    Frame mip = shown();
    assertTrue(mip.difference(composite)[0] > 1, "the projection looks different");
    figure.model().updateView(v -> v.withRenderMode(RenderMode.COMPOSITE));
    flush();
    flush();
    assertEquals(0, window.renderMode.getSelectedIndex(), "an API change shows in the window");
  }

  @Test
  void channelSlidersEditTheRenderParameters() throws Exception {
    Frame before = shown();
    SwingUtilities.invokeAndWait(() -> window.channelPanel(0).dark.setValue(300));
    assertEquals(0.3, figure.state().render().get(0).dark(), 1e-12);
    SwingUtilities.invokeAndWait(() -> window.channelPanel(1).visible.doClick());
    assertFalse(figure.state().render().get(1).visible());
    assertTrue(shown().difference(before)[0] > 1, "the picture changed");
    // Dragging dark past bright pushes bright along.
    SwingUtilities.invokeAndWait(() -> window.channelPanel(0).dark.setValue(900));
    assertEquals(0.9, figure.state().render().get(0).bright(), 1e-12);
    post("renderParams", "[{\"alpha\": 0.25}]");
    flush();
    flush();
    assertEquals(250, window.channelPanel(0).alpha.getValue(), "API edits show in the sidebar");
  }

  @Test
  void uiParamsHideAndShowTheWindowsParts() throws Exception {
    post("uiParams", "{\"sidebar\": \"none\", \"webToolbar\": \"none\"}");
    flush();
    flush();
    assertFalse(window.sidebar().isVisible());
    assertFalse(window.toolbar().isVisible());
    post("uiParams", "{\"sidebar\": \"block\"}");
    flush();
    flush();
    assertTrue(window.sidebar().isVisible());
    assertFalse(window.timeControl().isVisible(), "no time control for one time point");
  }

  @Test
  void theReadoutShowsThePickedVoxelAndAClickReportsIt() throws Exception {
    figure.model().updateView(v -> v.withZoom(0.4).withPlaneCenter(new double[] {30, 20, 10}));
    int x = cx() + 10;
    int y = cy() - 10;
    mouse(MouseEvent.MOUSE_MOVED, x, y, 0, MouseEvent.NOBUTTON, 0);
    PickResult p = figure.pick(x, y);
    assertTrue(p.inside());
    String text = window.renderArea().readoutText();
    assertTrue(
        text.startsWith(
            String.format(
                " x %d  y %d  slice %d (z %d)",
                p.voxel()[0], p.voxel()[1], p.voxel()[2] + 1, p.voxel()[2])),
        text);
    // Raw value first, normalized second, after the channel's name.
    String name = figure.volume().channelInfo().get(0).name();
    String raw = ReadoutFormat.raw(p.raw()[0]);
    String norm = String.format(java.util.Locale.ROOT, "%.3f", p.values()[0]);
    assertTrue(text.contains("  " + name + " " + raw + " (" + norm + ")"), text);
    assertTrue(window.renderArea().readoutLabel().isVisible());
    assertEquals(10, p.voxel()[2], "on the plane");
    mouse(MouseEvent.MOUSE_PRESSED, x, y, InputEvent.BUTTON1_DOWN_MASK, MouseEvent.BUTTON1, 1);
    mouse(MouseEvent.MOUSE_RELEASED, x, y, 0, MouseEvent.BUTTON1, 1);
    assertEquals(1, clicks.size());
    assertEquals(
        List.of(p.voxel()[0], p.voxel()[1], p.voxel()[2]),
        List.of(clicks.get(0).voxel()[0], clicks.get(0).voxel()[1], clicks.get(0).voxel()[2]));
    post("uiParams", "{\"coordinates\": \"none\"}");
    mouse(MouseEvent.MOUSE_MOVED, x + 1, y, 0, MouseEvent.NOBUTTON, 0);
    assertFalse(window.renderArea().readoutLabel().isVisible());
    assertNotEquals("", window.renderArea().readoutText());
  }

  @Test
  void resizingTheWindowResizesTheFiguresView() throws Exception {
    SwingUtilities.invokeAndWait(
        () -> {
          window.setSize(window.getWidth() + 60, window.getHeight() + 30);
          window.validate();
        });
    flush();
    assertEquals(window.renderArea().getWidth(), figure.viewWidth());
    assertEquals(window.renderArea().getHeight(), figure.viewHeight());
    Frame f = shown();
    assertEquals(figure.viewWidth(), f.width());
  }

  /** A (partial) parameter update as a script sends it. */
  private void post(String kind, String json) {
    var update = org.leversc.fiji.params.ParamsJson.parse(json);
    figure.model().update(s -> org.leversc.fiji.params.ParamsJson.merge(s, kind, update));
  }
}
