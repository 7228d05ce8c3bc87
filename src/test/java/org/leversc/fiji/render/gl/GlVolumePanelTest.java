package org.leversc.fiji.render.gl;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;

import java.awt.Dimension;
import java.awt.GraphicsEnvironment;
import java.util.concurrent.TimeUnit;
import javax.swing.JFrame;
import javax.swing.SwingUtilities;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;
import org.leversc.fiji.render.CpuRenderer;
import org.leversc.fiji.render.Frame;
import org.leversc.fiji.render.Scene;
import org.leversc.fiji.render.TestScenes;

class GlVolumePanelTest {

  @Test
  void aShownPanelPaintsWhatTheReferenceRenders() throws Exception {
    if (GraphicsEnvironment.isHeadless()) {
      if (GlTestSupport.required()) {
        fail("a display is required for the Swing GL test");
      }
      Assumptions.abort("no display");
    }
    GlVolumePanel[] panel = new GlVolumePanel[1];
    JFrame[] frame = new JFrame[1];
    Scene scene = TestScenes.scene(TestScenes.spheroid(8), 1, 1);
    scene = scene.withView(TestScenes.rotated(scene.view(), 1, 1, 0, 30));
    Scene shown = scene;
    SwingUtilities.invokeAndWait(
        () -> {
          panel[0] = new GlVolumePanel();
          panel[0].setPreferredSize(new Dimension(96, 72));
          frame[0] = new JFrame("panel test");
          frame[0].add(panel[0]);
          frame[0].pack();
          frame[0].setVisible(true);
          panel[0].setScene(shown);
        });
    try {
      Frame painted = panel[0].captureNextFrame().get(30, TimeUnit.SECONDS);
      assertEquals(null, panel[0].lastError());
      try (CpuRenderer cpu = new CpuRenderer()) {
        Frame ref = cpu.render(shown.withSize(painted.width(), painted.height()));
        double[] d = painted.difference(ref);
        assertTrue(
            GlTestBase.within(painted, ref), "panel vs reference: mean " + d[0] + " p99 " + d[1]);
        assertTrue(ref.countDifferentFrom(0) > 500);
      }
      // What Swing shows on screen is that frame too (the panel presents what it drew).
      java.awt.Point[] at = new java.awt.Point[1];
      SwingUtilities.invokeAndWait(() -> at[0] = panel[0].getLocationOnScreen());
      java.awt.image.BufferedImage screen =
          new java.awt.Robot()
              .createScreenCapture(
                  new java.awt.Rectangle(at[0].x, at[0].y, painted.width(), painted.height()));
      int[] onScreen =
          screen.getRGB(0, 0, painted.width(), painted.height(), null, 0, painted.width());
      for (int i = 0; i < onScreen.length; i++) {
        onScreen[i] &= 0xffffff;
      }
      double[] ds = new Frame(painted.width(), painted.height(), onScreen).difference(painted);
      assertTrue(ds[0] < 1, "on screen vs drawn: mean " + ds[0]);
      // At half resolution the picture is coarser but the same.
      panel[0].setResolutionScale(0.5);
      Frame coarse = panel[0].captureNextFrame().get(30, TimeUnit.SECONDS);
      double[] dc = coarse.difference(painted);
      assertTrue(dc[0] > 0 && dc[0] < 4, "half resolution: mean difference " + dc[0]);
      panel[0].setResolutionScale(1);
      // A new scene shows on the next paint.
      panel[0].setScene(shown.withView(shown.view().withBgColor(new double[] {0, 0, 1})));
      Frame blue = panel[0].captureNextFrame().get(30, TimeUnit.SECONDS);
      assertEquals(0x0000ff, blue.pixel(0, 0));
    } finally {
      SwingUtilities.invokeAndWait(() -> frame[0].dispose());
    }
  }
}
