package org.leversc.fiji.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;

import ij.IJ;
import ij.ImagePlus;
import java.util.Arrays;
import org.junit.jupiter.api.Test;
import org.leversc.fiji.params.FigureState;
import org.leversc.fiji.volume.ImagePlusSource;
import org.leversc.fiji.volume.LoadOptions;
import org.leversc.fiji.volume.Volume;

/** The scale bar is labelled in the image's own unit (SPEC §2 "Units"). */
class ScaleBarUnitsTest {

  private static final int W = 96;
  private static final int H = 72;

  private static Volume image(String unit) {
    ImagePlus imp = IJ.createImage("u", "8-bit ramp", 32, 32, 1, 16, 1);
    if (unit != null) {
      var cal = imp.getCalibration();
      cal.pixelWidth = cal.pixelHeight = cal.pixelDepth = 1;
      cal.setUnit(unit);
    }
    return ImagePlusSource.load(imp, LoadOptions.DEFAULT);
  }

  private static Overlays.Bar bar(Volume v) {
    FigureState s = FigureState.of(v);
    return Overlays.scaleBar(v.sourceGeometry(), s.view(), W, H, v.unit());
  }

  @Test
  void millimetresSayMmAndUncalibratedImagesSayVoxels() {
    Volume mm = image("mm");
    Volume px = image(null);
    Volume um = image("micron");
    assertEquals("mm", mm.unit());
    assertEquals("voxels", px.unit());
    assertEquals("10 mm", bar(mm).label());
    assertEquals("10 voxels", bar(px).label());
    assertEquals("10 µm", bar(um).label());
  }

  @Test
  void theDrawnBarCarriesTheUnit() {
    // Same grid, same length: only the label's unit differs, and so do the drawn pixels.
    int[] mm = Overlays.draw(new Frame(W, H, new int[W * H]), FigureState.of(image("mm"))).rgb();
    int[] um = Overlays.draw(new Frame(W, H, new int[W * H]), FigureState.of(image("um"))).rgb();
    int[] um2 = Overlays.draw(new Frame(W, H, new int[W * H]), FigureState.of(image("µm"))).rgb();
    assertFalse(Arrays.equals(mm, um));
    assertEquals(Arrays.hashCode(um), Arrays.hashCode(um2));
  }
}
