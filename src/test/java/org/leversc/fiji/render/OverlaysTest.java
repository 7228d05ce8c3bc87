package org.leversc.fiji.render;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.Rectangle;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.leversc.fiji.figure.Figure;
import org.leversc.fiji.math.Vec3;
import org.leversc.fiji.params.ParamsJson;
import org.leversc.fiji.params.ViewCamera;
import org.leversc.fiji.volume.SampleSpheroid;

/** The scale bar and triad drawn over every frame a figure hands out. */
class OverlaysTest {

  private static final int W = 200;
  private static final int H = 150;
  private Figure figure;
  private final CpuRenderer plain = new CpuRenderer(2);

  @BeforeEach
  void open() {
    figure = new Figure(7, "overlays", new CpuRenderer(2), W, H, m -> {});
    figure.show(new SampleSpheroid(48, 48, 24));
  }

  @AfterEach
  void close() {
    figure.close();
    plain.close();
  }

  private void ui(String json) {
    var u = ParamsJson.parse(json);
    figure.model().update(s -> ParamsJson.merge(s, "uiParams", u));
  }

  /** The frame as the renderer alone draws it. */
  private Frame rendered() {
    return plain.render(Scene.of(figure.state(), W, H));
  }

  /** Asserts that the frames differ, and only inside {@code where}. */
  private static void differOnlyIn(Frame a, Frame b, Rectangle where) {
    int inside = 0;
    for (int y = 0; y < a.height(); y++) {
      for (int x = 0; x < a.width(); x++) {
        if (a.pixel(x, y) != b.pixel(x, y)) {
          assertTrue(where.contains(x, y), "changed at " + x + "," + y + " outside " + where);
          inside++;
        }
      }
    }
    assertTrue(inside > 20, "the overlay is drawn: " + inside + " pixels");
  }

  @Test
  void hiddenOverlaysLeaveTheRenderedFramePixelIdentical() {
    ui("{\"scaleBar\": \"none\", \"axes\": \"none\"}");
    assertArrayEquals(rendered().rgb(), figure.capture().rgb());
    assertArrayEquals(
        plain.render(Scene.of(figure.state(), 120, 90)).rgb(), figure.capture(120, 90).rgb());
  }

  @Test
  void eachOverlayChangesOnlyItsOwnCorner() {
    ui("{\"scaleBar\": \"none\", \"axes\": \"none\"}");
    Frame none = figure.capture();
    ui("{\"scaleBar\": \"block\"}");
    differOnlyIn(none, figure.capture(), Overlays.scaleBarBounds(W, H));
    ui("{\"scaleBar\": \"none\", \"axes\": \"\"}");
    figure.model().updateView(v -> v.withWorldRot(rotY(0.6)));
    Frame turned = rendered();
    differOnlyIn(turned, figure.capture(), Overlays.axesBounds(W, H));
    Frame big = figure.capture(400, 300);
    differOnlyIn(
        plain.render(Scene.of(figure.state(), 400, 300)), big, Overlays.axesBounds(400, 300));
  }

  @Test
  void bothAreShownByDefaultInCaptures() {
    Frame shown = figure.capture();
    Frame bare = rendered();
    Rectangle bar = Overlays.scaleBarBounds(W, H);
    Rectangle axes = Overlays.axesBounds(W, H);
    boolean inBar = false;
    boolean inAxes = false;
    for (int y = 0; y < H; y++) {
      for (int x = 0; x < W; x++) {
        if (shown.pixel(x, y) != bare.pixel(x, y)) {
          inBar |= bar.contains(x, y);
          inAxes |= axes.contains(x, y);
        }
      }
    }
    assertTrue(inBar && inAxes, "bar " + inBar + ", axes " + inAxes);
  }

  @Test
  void theBarSpansItsLengthOnThePlane() {
    for (double zoom : new double[] {0, 0.6}) {
      figure.model().updateView(v -> v.withZoom(zoom));
      var s = figure.state();
      var grid = s.volume().sourceGeometry();
      Overlays.Bar b = Overlays.scaleBar(grid, s.view(), W, H);
      assertNotNull(b);
      assertTrue(b.pixels() <= W * Overlays.BAR_FRACTION + 1e-9 && b.pixels() > W * 0.07, "" + b);
      // Pick the plane at both ends of the bar: they lie its length apart, in µm.
      var p0 = ViewCamera.pick(grid, s.view(), W, H, W / 2.0, H / 2.0);
      var p1 = ViewCamera.pick(grid, s.view(), W, H, W / 2.0 + b.pixels(), H / 2.0);
      Vec3 d = p1.position().minus(p0.position());
      double[] size = grid.voxelSize();
      double um = Math.sqrt(sq(d.x() * size[0]) + sq(d.y() * size[1]) + sq(d.z() * size[2]));
      assertEquals(b.length(), um, b.length() * 0.02, "zoom " + zoom);
    }
  }

  private static double sq(double x) {
    return x * x;
  }

  private static double[] rotY(double a) {
    double c = Math.cos(a);
    double s = Math.sin(a);
    return new double[] {c, 0, -s, 0, 0, 1, 0, 0, s, 0, c, 0, 0, 0, 0, 1};
  }
}
