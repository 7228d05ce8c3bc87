package org.leversc.fiji.render.gl;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.Rectangle;
import org.junit.jupiter.api.Test;
import org.leversc.fiji.figure.Figure;
import org.leversc.fiji.params.ClipMode;
import org.leversc.fiji.params.UiElement;
import org.leversc.fiji.render.CpuRenderer;
import org.leversc.fiji.render.Frame;
import org.leversc.fiji.render.Overlays;
import org.leversc.fiji.volume.SampleSpheroid;

/**
 * The overlays go over GL frames as over CPU ones: a GL figure's frames with them differ from its
 * frames without them only where they are drawn, and GL and CPU figures still agree within the
 * renderers' tolerance with the overlays on.
 */
class GlOverlaysTest {

  private static final int W = 160;
  private static final int H = 120;

  private static Frame capture(Figure f, boolean overlays) {
    f.model()
        .update(
            s ->
                s.withUi(
                    s.ui()
                        .withShown(UiElement.SCALE_BAR, overlays)
                        .withShown(UiElement.AXES, overlays)));
    return f.capture();
  }

  @Test
  void glAndCpuFiguresDrawTheSameOverlays() {
    try (Figure gl = new Figure(8, "gl", GlTestSupport.open(), W, H, m -> {});
        Figure cpu = new Figure(8, "cpu", new CpuRenderer(2), W, H, m -> {})) {
      for (Figure f : new Figure[] {gl, cpu}) {
        f.show(new SampleSpheroid(48, 48, 24));
        f.model()
            .updateView(
                v ->
                    v.withZoom(0.2)
                        .withWorldRot(
                            org.leversc.fiji.math.Mat3.rotation(1, 1, 0, 0.5).toColumnMajor4x4())
                        .withClipMode(ClipMode.OFF));
      }
      Frame glOn = capture(gl, true);
      Frame glOff = capture(gl, false);
      Frame cpuOn = capture(cpu, true);
      Frame cpuOff = capture(cpu, false);
      assertTrue(GlTestBase.within(glOn, cpuOn), "with overlays, GL ≈ CPU");
      Rectangle bar = Overlays.scaleBarBounds(W, H);
      Rectangle axes = Overlays.axesBounds(W, H);
      int changed = 0;
      for (int y = 0; y < H; y++) {
        for (int x = 0; x < W; x++) {
          boolean inside = bar.contains(x, y) || axes.contains(x, y);
          if (glOn.pixel(x, y) != glOff.pixel(x, y)) {
            assertTrue(inside, "GL frame changed outside the overlays at " + x + "," + y);
            changed++;
          }
          // Where the overlay is opaque over the black background, both renderers show it alike.
          if (glOff.pixel(x, y) == 0 && cpuOff.pixel(x, y) == 0) {
            assertTrue(glOn.pixel(x, y) == cpuOn.pixel(x, y), "overlay pixel " + x + "," + y);
          }
        }
      }
      assertTrue(changed > 20, "drawn over the GL frame: " + changed);
      assertArrayEquals(glOff.rgb(), gl.capture().rgb());
    }
  }
}
