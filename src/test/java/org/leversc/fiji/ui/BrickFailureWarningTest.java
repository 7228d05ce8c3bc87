package org.leversc.fiji.ui;

import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;

import java.awt.Dimension;
import java.awt.GraphicsEnvironment;
import java.io.IOException;
import javax.swing.JFrame;
import javax.swing.SwingUtilities;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;
import org.leversc.fiji.Awaiting;
import org.leversc.fiji.figure.Figure;
import org.leversc.fiji.params.FigureState;
import org.leversc.fiji.render.CpuRenderer;
import org.leversc.fiji.volume.multires.CacheBudgets;
import org.leversc.fiji.volume.multires.ForwardingSource;
import org.leversc.fiji.volume.multires.InMemoryLevels;
import org.leversc.fiji.volume.multires.MultiResolutionImage;

/** The render area says when bricks of a multiresolution image cannot be read, naming one. */
class BrickFailureWarningTest {

  /** A 2-level pyramid whose level-0 reads fail (a corrupt store). */
  private static final class Corrupt extends ForwardingSource {
    Corrupt() {
      super(pyramid());
    }

    private static InMemoryLevels pyramid() {
      int[] d = {32, 32, 16};
      float[][] level0 = new float[1][d[0] * d[1] * d[2]];
      for (int i = 0; i < level0[0].length; i++) {
        level0[0][i] = i % 97;
      }
      return InMemoryLevels.pyramid(
          "corrupt", d, new double[] {1, 1, 1}, 1, 1, level0, 2, true, null);
    }

    @Override
    public void read(int level, int time, int channel, int[] min, int[] size, float[] out)
        throws IOException {
      if (level == 0) {
        throw new IOException("chunk 0.0.0 of level 0 cannot be decoded (test)");
      }
      super.read(level, time, channel, min, size, out);
    }
  }

  @Test
  void bricksThatCannotBeReadAreNamedAboveTheFrame() throws Exception {
    if (GraphicsEnvironment.isHeadless()) {
      if (Boolean.getBoolean("leversc.requireGL")) {
        fail("a display is required for the window tests");
      }
      Assumptions.abort("no display");
    }
    Figure figure = new Figure(7, "failures", new CpuRenderer(2), 64, 48, m -> {});
    RenderArea[] area = new RenderArea[1];
    JFrame[] window = new JFrame[1];
    SwingUtilities.invokeAndWait(
        () -> {
          area[0] = new RenderArea(figure, p -> {});
          area[0].setPreferredSize(new Dimension(64, 48));
          window[0] = new JFrame("failures");
          window[0].add(area[0]);
          window[0].pack();
          window[0].setVisible(true);
        });
    try {
      SwingUtilities.invokeAndWait(() -> assertNull(area[0].failureText()));
      MultiResolutionImage image =
          MultiResolutionImage.open(new Corrupt(), new CacheBudgets(16L << 20, 16L << 20));
      figure.show(image, FigureState.ImageLink.NONE);
      figure.model().update(s -> s.withView(s.view().withLevel(0)));
      assertTrue(figure.screenCap().complete(), "failed bricks are drawn from the coarser level");
      String[] text = new String[1];
      Awaiting.until(
          "the window warns of the failed bricks",
          () -> {
            try {
              SwingUtilities.invokeAndWait(() -> text[0] = area[0].failureText());
            } catch (Exception e) {
              throw new IllegalStateException(e);
            }
            return text[0] != null;
          });
      assertTrue(text[0] != null && text[0].contains("chunk 0.0.0"), String.valueOf(text[0]));
    } finally {
      SwingUtilities.invokeAndWait(
          () -> {
            area[0].dispose();
            window[0].dispose();
          });
      figure.close();
    }
  }
}
