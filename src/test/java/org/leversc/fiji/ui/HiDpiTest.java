package org.leversc.fiji.ui;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;

import java.awt.event.MouseEvent;
import javax.swing.SwingUtilities;
import org.junit.jupiter.api.Test;
import org.leversc.fiji.render.Frame;

/** On a screen scaled by 2, frames are drawn at device pixels and the readout picks alike. */
class HiDpiTest {

  @Test
  void aScaledScreenGetsFramesAtDevicePixelsAndTheSamePicks() throws Exception {
    try (WindowHarness h = new WindowHarness(160, 120)) {
      RenderArea area = h.window.renderArea();
      h.figure.model().updateView(v -> v.withZoom(0.4));
      int x = h.cx() + 7;
      int y = h.cy() - 9;
      h.mouse(MouseEvent.MOUSE_MOVED, x, y, 0, MouseEvent.NOBUTTON, 0);
      String at1 = area.readoutText();
      SwingUtilities.invokeAndWait(() -> area.setDeviceScale(2));
      assertEquals(2 * area.getWidth(), h.figure.viewWidth());
      assertEquals(2 * area.getHeight(), h.figure.viewHeight());
      Frame f = h.shown();
      assertEquals(2 * area.getWidth(), f.width(), "the frame has a pixel per device pixel");
      h.mouse(MouseEvent.MOUSE_MOVED, x, y, 0, MouseEvent.NOBUTTON, 0);
      assertEquals(at1, area.readoutText(), "the same voxel under the same point");
      assertArrayEquals(
          h.figure.pick(2 * x, 2 * y).voxel(), h.figure.pick(2 * x + 1, 2 * y + 1).voxel());
      SwingUtilities.invokeAndWait(() -> area.setDeviceScale(0));
      assertEquals(area.getWidth(), h.figure.viewWidth(), "the screen's scale, 1 here");
    }
  }
}
