package org.leversc.fiji.volume;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import ij.IJ;
import ij.ImagePlus;
import ij.measure.Calibration;
import ij.process.ImageProcessor;
import org.junit.jupiter.api.Test;
import org.leversc.fiji.math.Vec3;

/**
 * ImageJ images read as ImageJ reads them (SPEC §2): the calibration function gives the values, the
 * calibration unit the unit, and default display ranges leave the levels to the first look.
 */
class ImagePlusValuesAndUnitsTest {

  /** A signed 16-bit stack as ImageJ opens one: raw = stored + 32768 under its function. */
  private static ImagePlus signed16() {
    ImagePlus imp = IJ.createImage("s", "16-bit", 8, 6, 1, 3, 1);
    for (int z = 1; z <= 3; z++) {
      ImageProcessor ip = imp.getStack().getProcessor(z);
      for (int y = 0; y < 6; y++) {
        for (int x = 0; x < 8; x++) {
          int value = -100 + 2 * x + 30 * y + 200 * (z - 1); // −100 … 464
          ip.set(x, y, value + 32768);
        }
      }
    }
    Calibration cal = imp.getCalibration();
    cal.setSigned16BitCalibration();
    return imp;
  }

  @Test
  void signedSixteenBitReadsAsImageJShowsIt() {
    ImagePlus imp = signed16();
    Calibration cal = imp.getCalibration();
    Volume v = ImagePlusSource.load(imp, LoadOptions.DEFAULT);
    ChannelInfo ci = v.channelInfo().get(0);
    assertEquals(-100, ci.min());
    assertEquals(464, ci.max());
    assertTrue(ci.exact());
    for (int z = 0; z < 3; z++) {
      for (int y = 0; y < 6; y++) {
        for (int x = 0; x < 8; x++) {
          double imagej =
              cal.getCValue(imp.getStack().getProcessor(z + 1).get(x, y)); // what ImageJ shows
          assertEquals(imagej, v.rawAtSource(0, new Vec3(x, y, z))[0], 0, x + "," + y + "," + z);
        }
      }
    }
    // 366 where ImageJ shows 366
    assertEquals(366, v.rawAtSource(0, new Vec3(3, 2, 2))[0]);
  }

  @Test
  void aSetDisplayRangeOfASignedImageIsMappedThroughItsFunction() {
    ImagePlus imp = signed16();
    imp.setDisplayRange(32768 + 0, 32768 + 300); // ImageJ shows 0 … 300
    Volume v = ImagePlusSource.load(imp, LoadOptions.DEFAULT);
    ChannelInfo ci = v.channelInfo().get(0);
    assertEquals(0, ci.min() + ci.dark() * (ci.max() - ci.min()), 1e-9);
    assertEquals(300, ci.min() + ci.bright() * (ci.max() - ci.min()), 1e-9);
    assertEquals(1, ci.alpha());
  }

  @Test
  void unitsComeFromTheCalibrationAndUncalibratedIsVoxels() {
    ImagePlus imp = IJ.createImage("u", "8-bit", 4, 4, 1, 2, 1);
    assertEquals("voxels", ImagePlusSource.load(imp, LoadOptions.DEFAULT).unit());
    Calibration cal = imp.getCalibration();
    cal.pixelWidth = cal.pixelHeight = cal.pixelDepth = 1;
    cal.setUnit("mm");
    assertEquals("mm", ImagePlusSource.load(imp, LoadOptions.DEFAULT).unit());
    cal.setUnit("micron");
    assertEquals("µm", ImagePlusSource.load(imp, LoadOptions.DEFAULT).unit());
  }

  @Test
  void thirtyTwoBitLevelsComeFromTheWholeStackNotSliceOne() {
    // Slice 1 holds 0 … 0.7, the stack reaches 3.14: ImageJ's display range is slice 1's.
    ImagePlus imp = IJ.createImage("f", "32-bit", 16, 16, 1, 8, 1);
    java.util.Random r = new java.util.Random(1);
    for (int z = 1; z <= 8; z++) {
      ImageProcessor ip = imp.getStack().getProcessor(z);
      for (int y = 0; y < 16; y++) {
        for (int x = 0; x < 16; x++) {
          double bg = 0.1 + 0.02 * r.nextGaussian();
          boolean blob = z > 1 && Math.hypot(x - 8, y - 8) < 4;
          ip.putPixelValue(x, y, z == 1 && x == 0 && y == 0 ? 0.7 : blob ? 3.14 * z / 8 : bg);
        }
      }
    }
    imp.setSlice(1);
    imp.resetDisplayRange();
    assertTrue(imp.getDisplayRangeMax() < 0.71);
    Volume v = ImagePlusSource.load(imp, LoadOptions.DEFAULT);
    ChannelInfo ci = v.channelInfo().get(0);
    double bright = ci.min() + ci.bright() * (ci.max() - ci.min());
    double dark = ci.min() + ci.dark() * (ci.max() - ci.min());
    assertTrue(bright > 2.5, "bright " + bright + " from the whole stack");
    assertTrue(dark > 0.1 && dark < 0.5, "dark " + dark + " above the background");
  }
}
