package org.leversc.fiji.ui;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import javax.swing.SwingUtilities;
import org.junit.jupiter.api.Test;
import org.leversc.fiji.params.UiElement;
import org.leversc.fiji.render.Frame;

/** The Grid, Scale bar and Axes toggles are uiParams fields, both ways. */
class OverlayTogglesTest {

  @Test
  void togglesHideAndShowWhatIsDrawnAndFollowTheApi() throws Exception {
    try (WindowHarness h = new WindowHarness(160, 120)) {
      var b = h.window.overlayToggles.buttons;
      assertTrue(b.get(UiElement.SCALE_BAR).isSelected() && b.get(UiElement.AXES).isSelected());
      Frame all = h.shown();
      SwingUtilities.invokeAndWait(b.get(UiElement.SCALE_BAR)::doClick);
      assertFalse(h.figure.state().isShown(UiElement.SCALE_BAR));
      SwingUtilities.invokeAndWait(b.get(UiElement.AXES)::doClick);
      SwingUtilities.invokeAndWait(b.get(UiElement.PLANE_GRID)::doClick);
      assertFalse(
          h.figure.state().isShown(UiElement.AXES)
              || h.figure.state().isShown(UiElement.PLANE_GRID));
      Frame bare = h.shown();
      assertTrue(bare.difference(all)[2] > 0, "the overlays went away");
      h.figure.model().update(s -> s.withUi(s.ui().withShown(UiElement.AXES, true)));
      WindowHarness.settle();
      assertTrue(b.get(UiElement.AXES).isSelected(), "an API change shows in the button");
      SwingUtilities.invokeAndWait(b.get(UiElement.AXES)::doClick);
      assertArrayEquals(bare.rgb(), h.shown().rgb());
    }
  }
}
