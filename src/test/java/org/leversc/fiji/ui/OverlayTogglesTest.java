package org.leversc.fiji.ui;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import javax.swing.SwingUtilities;
import org.junit.jupiter.api.Test;
import org.leversc.fiji.render.Frame;

/** The Grid, Scale bar and Axes toggles are uiParams fields, both ways. */
class OverlayTogglesTest {

  @Test
  void togglesHideAndShowWhatIsDrawnAndFollowTheApi() throws Exception {
    try (WindowHarness h = new WindowHarness(160, 120)) {
      var b = h.window.overlayToggles.buttons;
      assertTrue(b.get("scaleBar").isSelected() && b.get("axes").isSelected());
      Frame all = h.shown();
      SwingUtilities.invokeAndWait(b.get("scaleBar")::doClick);
      assertFalse(h.figure.state().isShown("scaleBar"));
      SwingUtilities.invokeAndWait(b.get("axes")::doClick);
      SwingUtilities.invokeAndWait(b.get("planeGrid")::doClick);
      assertFalse(h.figure.state().isShown("axes") || h.figure.state().isShown("planeGrid"));
      Frame bare = h.shown();
      assertTrue(bare.difference(all)[2] > 0, "the overlays went away");
      h.figure.model().update(s -> s.withUi(s.ui().with("axes", "block")));
      WindowHarness.settle();
      assertTrue(b.get("axes").isSelected(), "an API change shows in the button");
      SwingUtilities.invokeAndWait(b.get("axes")::doClick);
      assertArrayEquals(bare.rgb(), h.shown().rgb());
    }
  }
}
