package org.leversc.fiji.ui;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.GraphicsEnvironment;
import javax.swing.SwingUtilities;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;
import org.leversc.fiji.params.FigureModel;
import org.leversc.fiji.params.FigureState;
import org.leversc.fiji.render.TestScenes;
import org.leversc.fiji.volume.AutoLevels;
import org.leversc.fiji.volume.ChannelInfo;
import org.leversc.fiji.volume.Volume;
import org.leversc.fiji.volume.VolumeLoader;

/** The sidebar shows dark and bright in raw units, has Auto, and names constant channels. */
class ChannelPanelLevelsTest {

  @Test
  void levelsInRawUnitsAutoAndConstantChannels() throws Exception {
    Assumptions.assumeFalse(GraphicsEnvironment.isHeadless(), "needs a display");
    Volume v =
        VolumeLoader.load(
            TestScenes.function(
                8,
                8,
                4,
                2,
                1,
                new double[] {1, 1, 1},
                (t, c, x, y, z) ->
                    c == 0 ? 100 + 10 * x + (x == 7 && y == 7 && z == 3 ? 60000 : 0) : 42));
    FigureModel params = new FigureModel(FigureState.of(v));
    SwingUtilities.invokeAndWait(
        () -> {
          ChannelPanel p = new ChannelPanel(params, 0, "a");
          p.describe(v.channelInfo().get(0), () -> AutoLevels.of(v, 0, 0, 0.35 * 100));
          ChannelInfo ci = v.channelInfo().get(0);
          p.refresh(params.state().render().get(0));
          // the first look's levels (SPEC §2), in raw units
          assertEquals(
              ReadoutFormat.raw(ci.min() + ci.dark() * (ci.max() - ci.min())), p.darkRaw.getText());
          assertEquals(
              ReadoutFormat.raw(ci.min() + ci.bright() * (ci.max() - ci.min())),
              p.brightRaw.getText());
          assertTrue(p.auto.isEnabled());
          p.auto.doClick();
          // 35 % saturated here, so the hot voxel and the ramp's ends are left out.
          double bright =
              ci.min() + params.state().render().get(0).bright() * (ci.max() - ci.min());
          assertTrue(bright < 200, "bright " + bright);
          p.refresh(params.state().render().get(0)); // as the window does when the model changes
          assertEquals(ReadoutFormat.raw(bright), p.brightRaw.getText());
          ChannelPanel constant = new ChannelPanel(params, 1, "b");
          constant.describe(v.channelInfo().get(1), () -> new double[] {0, 1});
          assertEquals("constant: 42 everywhere", constant.note.getText());
          assertFalse(constant.auto.isEnabled());
        });
  }
}
