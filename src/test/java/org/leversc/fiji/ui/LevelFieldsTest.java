package org.leversc.fiji.ui;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import javax.swing.JTextField;
import javax.swing.SwingUtilities;
import org.junit.jupiter.api.Test;

/** The levels as numbers beside the sliders: typed, refused, and following the model. */
class LevelFieldsTest {

  private static void type(JTextField f, String text) throws Exception {
    SwingUtilities.invokeAndWait(
        () -> {
          f.setText(text);
          f.postActionEvent();
        });
  }

  @Test
  void typedLevelsGoToTheModelAndTheSliders() throws Exception {
    try (WindowHarness h = new WindowHarness(160, 120)) {
      ChannelPanel p = h.window.channelPanel(0);
      type(p.levels.field(LevelFields.DARK), "0.25");
      assertEquals(0.25, h.figure.state().render().get(0).dark(), 1e-12);
      WindowHarness.settle();
      assertEquals(250, p.dark.getValue(), "the slider follows");
      type(p.levels.field(LevelFields.BRIGHT), "0.1");
      var c = h.figure.state().render().get(0);
      assertEquals(0.1, c.bright(), 1e-12);
      assertEquals(0.1, c.dark(), 1e-12, "bright below dark pushes dark along");
      type(p.levels.field(LevelFields.OPACITY), "0,5");
      type(h.window.channelPanel(1).levels.field(LevelFields.MEDIUM), "0.7");
      assertEquals(0.5, h.figure.state().render().get(0).alpha(), 1e-12);
      assertEquals(0.7, h.figure.state().render().get(1).medium(), 1e-12);
    }
  }

  @Test
  void badNumbersAreRefusedWithAReasonAndChangeNothing() throws Exception {
    try (WindowHarness h = new WindowHarness(160, 120)) {
      JTextField dark = h.window.channelPanel(0).levels.field(LevelFields.DARK);
      var before = h.figure.state().render();
      java.awt.Color normal = dark.getBackground();
      type(dark, "abc");
      assertEquals(before, h.figure.state().render());
      assertNotEquals(normal, dark.getBackground());
      assertTrue(dark.getToolTipText().contains("not a number"), dark.getToolTipText());
      type(dark, "1.5");
      assertEquals(before, h.figure.state().render());
      assertTrue(dark.getToolTipText().contains("must be in 0…1"), dark.getToolTipText());
      type(dark, "0.2");
      assertEquals(normal, dark.getBackground());
      assertTrue(dark.getToolTipText().contains("not drawn"), dark.getToolTipText());
    }
  }

  @Test
  void apiEditsShowInTheFieldsAndEachFieldSaysWhatItDoes() throws Exception {
    try (WindowHarness h = new WindowHarness(160, 120)) {
      h.figure.model().update(s -> s.withChannel(0, s.render().get(0).withLevels(0.125, 0.3, 0.8)));
      WindowHarness.settle();
      LevelFields l = h.window.channelPanel(0).levels;
      assertEquals("0.125", l.field(LevelFields.DARK).getText());
      assertEquals("0.3", l.field(LevelFields.MEDIUM).getText());
      assertEquals("0.8", l.field(LevelFields.BRIGHT).getText());
      for (String level : new String[] {"opacity", "dark", "medium", "bright"}) {
        assertTrue(l.field(level).getToolTipText().length() > 20, level);
      }
    }
  }
}
