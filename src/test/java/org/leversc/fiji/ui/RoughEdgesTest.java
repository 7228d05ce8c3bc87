package org.leversc.fiji.ui;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.Dimension;
import java.awt.Point;
import java.awt.Rectangle;
import java.awt.event.KeyEvent;
import java.awt.event.MouseEvent;
import java.util.List;
import javax.swing.JViewport;
import javax.swing.SwingUtilities;
import org.junit.jupiter.api.Test;
import org.leversc.fiji.Awaiting;
import org.leversc.fiji.volume.SampleSpheroid;

/** The window's rough edges, each as a user met it, driven by synthetic events. */
class RoughEdgesTest {

  @Test
  void thePointerEnteringTheRenderAreaGivesItTheKeys() throws Exception {
    try (WindowHarness h = new WindowHarness(160, 120)) {
      SwingUtilities.invokeAndWait(() -> h.window.sidebar().requestFocusInWindow());
      h.mouse(MouseEvent.MOUSE_ENTERED, 10, 10, 0, MouseEvent.NOBUTTON, 0);
      Awaiting.until(
          "the render area is focused without a click",
          () -> {
            try {
              WindowHarness.flush(); // focus moves through the event queue
            } catch (Exception e) {
              throw new IllegalStateException(e);
            }
            return h.surface.isFocusOwner();
          });
    }
  }

  @Test
  void theReadoutFollowsThePlaneAndTheImageWithoutMouseMoves() throws Exception {
    try (WindowHarness h = new WindowHarness(160, 120)) {
      h.figure.model().updateView(v -> v.withZoom(0.4));
      h.mouse(MouseEvent.MOUSE_MOVED, h.cx() + 5, h.cy() - 5, 0, MouseEvent.NOBUTTON, 0);
      String before = h.window.renderArea().readoutText();
      assertTrue(before.contains("(z 12)"), before);
      for (int i = 0; i < 6; i++) {
        h.key(KeyEvent.VK_PAGE_DOWN, 0); // half a z voxel each
      }
      WindowHarness.settle();
      String after = h.window.renderArea().readoutText();
      assertNotEquals(before, after);
      assertFalse(after.contains("(z 12)"), after);
      h.figure.show(new ManyChannels(1));
      WindowHarness.settle();
      String single = h.window.renderArea().readoutText();
      assertTrue(single.contains("A rather long channel name 1"), single);
      assertFalse(single.contains("name 2"), "no stale channels: " + single);
    }
  }

  @Test
  void fiveLongChannelNamesWrapInsideTheRenderArea() throws Exception {
    // 320 wide: one channel's item (its long name, raw and normalized value) fits on a line; the
    // window is as wide as asked now that the toolbar wraps instead of widening it.
    try (WindowHarness h = new WindowHarness(320, 160, new ManyChannels(5))) {
      h.figure.model().updateView(v -> v.withZoom(0.5));
      h.mouse(MouseEvent.MOUSE_MOVED, h.cx(), h.cy(), 0, MouseEvent.NOBUTTON, 0);
      WindowHarness.settle();
      var label = h.window.renderArea().readoutLabel();
      assertTrue(label.isVisible());
      assertTrue(h.window.renderArea().readoutText().contains("name 5"));
      assertTrue(label.getText().startsWith("<html>"), "wrapped");
      assertTrue(
          label.getX() + label.getWidth() <= h.window.renderArea().getWidth(),
          label.getBounds() + " inside " + h.window.renderArea().getSize());
      assertTrue(label.getY() >= 0, "not off the top");
    }
  }

  @Test
  void readoutLinesHoldWholeItemsWithinTheWidth() {
    List<String> lines =
        ReadoutText.lines(" x 1  y 2  z 3  aa 0.5  bbbb 0.25 ", String::length, 13);
    assertEquals(List.of(" x 1  y 2 ", " z 3  aa 0.5 ", " bbbb 0.25 "), lines.stream().toList());
  }

  @Test
  void playReadsPauseWhilePlaying() throws Exception {
    try (WindowHarness h = new WindowHarness(160, 120)) {
      SwingUtilities.invokeAndWait(h.window.play::doClick);
      assertEquals("Pause", h.window.play.getText());
      SwingUtilities.invokeAndWait(h.window.play::doClick);
      assertEquals("Play", h.window.play.getText());
    }
  }

  @Test
  void theSidebarScrollsARowANotchAndNeverSideways() throws Exception {
    try (WindowHarness h = new WindowHarness(200, 160, new ManyChannels(5))) {
      WindowHarness.settle();
      var pane = h.window.sidebar();
      assertEquals(SidebarColumn.UNIT_INCREMENT, pane.getVerticalScrollBar().getUnitIncrement(1));
      assertFalse(pane.getHorizontalScrollBar().isShowing(), "no horizontal scrollbar");
      JViewport port = pane.getViewport();
      assertEquals(port.getExtentSize().width, port.getView().getWidth(), "the column fits");
      assertTrue(port.getView().getHeight() > port.getExtentSize().height, "scrolls vertically");
    }
  }

  @Test
  void aNewWindowGoesBesideItsSource() {
    Rectangle screen = new Rectangle(0, 0, 1280, 800);
    Dimension size = new Dimension(500, 400);
    assertEquals(
        new Point(308, 50),
        WindowPlacement.place(new Rectangle(0, 50, 300, 300), null, size, screen),
        "right of it");
    assertEquals(
        new Point(1000 - 8 - 500, 50),
        WindowPlacement.place(new Rectangle(1000, 50, 280, 300), null, size, screen),
        "left where the right has no room");
    assertEquals(
        new Point(0, 108),
        WindowPlacement.place(null, new Rectangle(0, 0, 600, 100), size, screen),
        "below ImageJ's bar");
    assertEquals(new Point(390, 200), WindowPlacement.place(null, null, size, screen), "centred");
    assertEquals(
        new Rectangle(0, 50, 1000 - 8, 400),
        WindowPlacement.bounds(
            new Rectangle(1000, 50, 280, 300), null, new Dimension(1100, 400), screen),
        "narrowed to fit on the roomier side");
    assertEquals(
        new Rectangle(new Point(308, 50), size),
        WindowPlacement.bounds(new Rectangle(0, 50, 300, 300), null, size, screen));
    Point p = WindowPlacement.place(new Rectangle(100, 600, 1100, 300), null, size, screen);
    assertTrue(screen.contains(new Rectangle(p, size)), "on the screen: " + p);
  }

  @Test
  void sampleIsUnaffected() {
    assertEquals(2, new SampleSpheroid(8, 8, 4).channels());
  }
}
