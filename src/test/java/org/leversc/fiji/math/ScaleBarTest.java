package org.leversc.fiji.math;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

class ScaleBarTest {

  @Test
  void roundLengthsAreOneTwoOrFiveTimesAPowerOfTen() {
    assertEquals(5, ScaleBar.roundLength(7.3), 1e-12);
    assertEquals(10, ScaleBar.roundLength(19.99), 1e-12);
    assertEquals(20, ScaleBar.roundLength(20), 1e-12);
    assertEquals(0.02, ScaleBar.roundLength(0.034), 1e-15);
    assertEquals(1000, ScaleBar.roundLength(1000), 1e-9);
    assertEquals(0.1, ScaleBar.roundLength(0.1), 1e-15);
    assertThrows(IllegalArgumentException.class, () -> ScaleBar.roundLength(0));
  }

  @Test
  void labelsHaveNoTrailingZeros() {
    assertEquals("20 µm", ScaleBar.label(20, "µm"));
    assertEquals("0.5 µm", ScaleBar.label(0.5, "µm"));
    assertEquals("0.002 mm", ScaleBar.label(0.002, "mm"));
  }

  @Test
  void aPixelAtTheDepthSpansWhatTheCameraSees() {
    VolumeGeometry g = new VolumeGeometry(new int[] {100, 50, 10}, new double[] {0.5, 0.5, 2});
    Camera cam = new Camera(g, Mat3.identity(), 0.3, 0, 0, 400, 300);
    double depth = cam.distance(); // the volume centre
    double perPixel = ScaleBar.physicalPerPixel(g, depth, 300);
    // Two rays 100 pixels apart across the centre meet the z = 0 world plane this far apart.
    Ray a = cam.ray(150, 150);
    Ray b = cam.ray(250, 150);
    double ta = -a.origin().z() / a.direction().z();
    double tb = -b.origin().z() / b.direction().z();
    double world = a.at(ta).minus(b.at(tb)).length();
    assertEquals(world * g.physicalExtent() / 2, 100 * perPixel, 1e-9);
    assertTrue(Double.isNaN(ScaleBar.physicalPerPixel(g, -1, 300)), "behind the camera");
  }
}
