package org.leversc.fiji.volume;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import ij.IJ;
import ij.ImagePlus;
import java.util.Random;
import org.junit.jupiter.api.Test;
import org.leversc.fiji.render.TestScenes;

/** SPEC §2: wider than 8-bit sources are stored at 16 bits, integer data exactly. */
class SixteenBitStorageTest {

  /** A 16-bit sCMOS-like image: 100…2000 with one hot pixel at 65535. */
  static ImagePlus hotPixelImage(int nx, int ny, int nz) {
    ImagePlus imp = IJ.createImage("hot", "16-bit black", nx, ny, 1, nz, 1);
    Random r = new Random(7);
    for (int z = 0; z < nz; z++) {
      var ip = imp.getStack().getProcessor(z + 1);
      for (int y = 0; y < ny; y++) {
        for (int x = 0; x < nx; x++) {
          ip.putPixelValue(x, y, 100 + r.nextInt(1901));
        }
      }
    }
    imp.getStack().getProcessor(1).putPixelValue(0, 0, 65535);
    imp.getStack().getProcessor(1).putPixelValue(1, 0, 100);
    return imp;
  }

  @Test
  void uint16IsStoredExactlyAtSixteenBitsByDefault() {
    ImagePlus imp = hotPixelImage(9, 7, 5);
    Volume v = ImagePlusSource.load(imp, LoadOptions.DEFAULT);
    assertEquals(16, v.bitDepth());
    assertTrue(v.isExact(0));
    assertNull(v.note());
    ChannelInfo ci = v.channelInfo().get(0);
    assertEquals(100, ci.min());
    assertEquals(65535, ci.max());
    for (int z = 0; z < 5; z++) {
      var ip = imp.getStack().getProcessor(z + 1);
      for (int y = 0; y < 7; y++) {
        for (int x = 0; x < 9; x++) {
          double raw = ip.getPixelValue(x, y);
          assertEquals(raw, v.sourceValue(0, 0, x, y, z), "raw at " + x + "," + y + "," + z);
          assertEquals((raw - 100) / (65535 - 100), v.value(0, 0, x, y, z), 1e-15);
        }
      }
    }
  }

  @Test
  void signedIntegersAreExactToo() {
    VoxelSource src =
        TestScenes.function(
            6,
            5,
            4,
            2,
            2,
            new double[] {1, 1, 1},
            (t, c, x, y, z) -> (x * 997 + y * 37 * z) % 6001 - 3000 + 500 * t * c);
    Volume v = VolumeLoader.load(src);
    assertEquals(16, v.bitDepth());
    float[] plane = new float[30];
    for (int t = 0; t < 2; t++) {
      for (int c = 0; c < 2; c++) {
        assertTrue(v.isExact(c));
        for (int z = 0; z < 4; z++) {
          src.readPlane(t, c, z, plane);
          for (int i = 0; i < 30; i++) {
            assertEquals(plane[i], v.sourceValue(t, c, i % 6, i / 6, z), "t" + t + " c" + c);
          }
        }
      }
    }
  }

  @Test
  void floatDataIsWithinOneSixteenBitLevel() {
    Random r = new Random(3);
    float[] values = new float[8 * 8 * 8];
    for (int i = 0; i < values.length; i++) {
      values[i] = (float) (r.nextGaussian() * 3.3 + 0.1);
    }
    VoxelSource src =
        TestScenes.function(
            8, 8, 8, 1, 1, new double[] {1, 1, 1}, (t, c, x, y, z) -> values[x + 8 * (y + 8 * z)]);
    Volume v = VolumeLoader.load(src);
    assertEquals(16, v.bitDepth());
    assertFalse(v.isExact(0));
    ChannelInfo ci = v.channelInfo().get(0);
    double level = (ci.max() - ci.min()) / 65535;
    for (int i = 0; i < values.length; i++) {
      double got = v.sourceValue(0, 0, i % 8, (i / 8) % 8, i / 64);
      assertEquals(values[i], got, level, "voxel " + i);
    }
  }

  @Test
  void eightBitsOnlyWhereSixteenDoNotFitTheBudget() {
    ImagePlus imp = hotPixelImage(16, 16, 8);
    long eightBitBytes = 16 * 16 * 8;
    Volume v = ImagePlusSource.load(imp, LoadOptions.DEFAULT.withLimits(2048, eightBitBytes + 100));
    assertEquals(8, v.bitDepth());
    assertFalse(v.isDownsampled(), "same resolution at 8 bits");
    assertNotNull(v.note());
    assertTrue(v.note().contains("8 bits"), v.note());
    assertFalse(v.isExact(0));
    // Within one 8-bit level of the range.
    double level = (65535 - 100) / 255.0;
    assertEquals(
        imp.getStack().getProcessor(3).getPixelValue(5, 6), v.sourceValue(0, 0, 5, 6, 2), level);
  }

  @Test
  void eightBitSourcesStayAtEightBits() {
    ImagePlus imp = IJ.createImage("r", "8-bit ramp", 10, 4, 3);
    Volume v = ImagePlusSource.load(imp, LoadOptions.DEFAULT);
    assertEquals(8, v.bitDepth());
    assertTrue(v.isExact(0));
    int raw = imp.getStack().getProcessor(2).get(7, 1);
    assertEquals(raw, v.sourceValue(0, 0, 7, 1, 1));
    assertEquals(raw / 255.0, v.value(0, 0, 7, 1, 1), 1e-15);
  }
}
