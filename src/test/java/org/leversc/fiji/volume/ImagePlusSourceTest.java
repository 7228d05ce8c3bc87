package org.leversc.fiji.volume;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import ij.CompositeImage;
import ij.IJ;
import ij.ImagePlus;
import ij.measure.Calibration;
import ij.process.LUT;
import java.awt.Color;
import org.junit.jupiter.api.Test;

class ImagePlusSourceTest {

  private static ImagePlus hyperstack(String type, int c, int z, int t) {
    ImagePlus imp = IJ.createImage("h", type, 5, 4, c, z, t);
    for (int ci = 1; ci <= c; ci++) {
      for (int zi = 1; zi <= z; zi++) {
        for (int ti = 1; ti <= t; ti++) {
          var ip = imp.getStack().getProcessor(imp.getStackIndex(ci, zi, ti));
          for (int y = 0; y < 4; y++) {
            for (int x = 0; x < 5; x++) {
              ip.putPixelValue(x, y, x + 5 * y + 20 * (zi - 1) + 7 * ci + 50 * (ti - 1));
            }
          }
        }
      }
    }
    return imp;
  }

  @Test
  void eightBitPlanesAreCopiedByteForByteIntoEveryGroup() {
    // Six channels (groups of four and two), two time points: each stored channel is the
    // ImagePlus's planes, in order, whichever group and place it has.
    ImagePlus imp = hyperstack("8-bit", 6, 3, 2);
    Volume v = ImagePlusSource.load(imp, LoadOptions.DEFAULT);
    for (int t = 0; t < 2; t++) {
      for (int c = 0; c < 6; c++) {
        byte[] want = new byte[5 * 4 * 3];
        for (int z = 0; z < 3; z++) {
          byte[] plane = (byte[]) imp.getStack().getPixels(imp.getStackIndex(c + 1, z + 1, t + 1));
          System.arraycopy(plane, 0, want, 20 * z, 20);
        }
        byte[] got = new byte[want.length];
        v.copyChannel(t, c, 0, got);
        assertArrayEquals(want, got, "t " + t + ", c " + c);
      }
    }
  }

  @Test
  void eightBitPassesThroughInStackOrder() {
    ImagePlus imp = hyperstack("8-bit", 2, 3, 2);
    Volume v = ImagePlusSource.load(imp, LoadOptions.DEFAULT);
    assertEquals(2, v.channels());
    assertEquals(3, v.sizeZ());
    assertEquals(2, v.frames());
    // voxel (x=2, y=1, z=2) of channel 2 at time 2: 2 + 5 + 40 + 14 + 50
    assertEquals(111, v.raw(1, 1, 2 + 5 * (1 + 4 * 2)));
    assertEquals(7, v.raw(0, 0, 0));
  }

  @Test
  void sixteenBitNormalizesPerChannelOverAllTimePoints() {
    ImagePlus imp = hyperstack("16-bit", 2, 2, 3);
    Volume v = ImagePlusSource.load(imp, LoadOptions.DEFAULT.withBitDepth(16));
    // channel 1 spans 7 … 4+15+20+7+100 = 146, stored exactly as raw − 7
    assertEquals(0, v.raw(0, 0, 0));
    assertEquals(146 - 7, v.raw(2, 0, 5 * 4 * 2 - 1));
    assertEquals(1, v.value(2, 0, 4, 3, 1));
    assertEquals(57 - 7, v.raw(1, 0, 0));
    assertEquals(57, v.sourceValue(1, 0, 0, 0, 0));
    assertEquals((57.0 - 7) / (146 - 7), v.value(1, 0, 0, 0, 0), 1e-15);
    assertTrue(v.isExact(0));
    assertEquals(16, ImagePlusSource.load(imp, LoadOptions.DEFAULT).bitDepth(), "16 by default");
    Volume eight = ImagePlusSource.load(imp, LoadOptions.DEFAULT.withBitDepth(8));
    assertEquals(Math.round((57.0 - 7) / (146 - 7) * 255), eight.raw(1, 0, 0));
    assertFalse(eight.isExact(0));
  }

  @Test
  void thirtyTwoBitAndCalibrationCarryOver() {
    ImagePlus imp = hyperstack("32-bit", 1, 2, 1);
    Calibration cal = imp.getCalibration();
    cal.pixelWidth = 0.2;
    cal.pixelHeight = 0.3;
    cal.pixelDepth = 1.5;
    Volume v = ImagePlusSource.load(imp, LoadOptions.DEFAULT);
    assertArrayEquals(new double[] {0.2, 0.3, 1.5}, v.sourceGeometry().voxelSize(), 1e-12);
    assertEquals(0, v.value(0, 0, 0, 0, 0));
    assertEquals(1, v.value(0, 0, 4, 3, 1));
    assertEquals(16, v.bitDepth());
  }

  @Test
  void rgbBecomesRedGreenBlueChannels() {
    ImagePlus imp = IJ.createImage("rgb", "RGB", 3, 2, 2);
    imp.getStack().getProcessor(2).putPixel(1, 1, new int[] {10, 20, 30});
    Volume v = ImagePlusSource.load(imp, LoadOptions.DEFAULT);
    assertEquals(3, v.channels());
    int idx = 1 + 3 * (1 + 2 * 1);
    assertEquals(10, v.raw(0, 0, idx));
    assertEquals(20, v.raw(0, 1, idx));
    assertEquals(30, v.raw(0, 2, idx));
    assertArrayEquals(new double[] {0, 1, 0}, v.channelInfo().get(1).color());
    assertEquals("blue", v.channelInfo().get(2).name());
  }

  @Test
  void compositeLutsAndDisplayRangesGiveColoursAndLevels() {
    ImagePlus imp = hyperstack("16-bit", 2, 2, 1);
    CompositeImage ci = new CompositeImage(imp, IJ.COMPOSITE);
    ci.setChannelLut(LUT.createLutFromColor(Color.MAGENTA), 1);
    ci.setChannelLut(LUT.createLutFromColor(new Color(0, 128, 255)), 2);
    // channel 1 spans 7…46; display 17…27 is a quarter in, a half in
    ci.setC(1);
    ci.setDisplayRange(16.75, 26.5);
    Volume v = ImagePlusSource.load(ci, LoadOptions.DEFAULT);
    ChannelInfo c1 = v.channelInfo().get(0);
    assertArrayEquals(new double[] {1, 0, 1}, c1.color(), 1e-12);
    assertEquals(0.25, c1.dark(), 1e-9);
    assertEquals(0.5, c1.bright(), 1e-9);
    assertArrayEquals(new double[] {0, 128 / 255.0, 1}, v.channelInfo().get(1).color(), 1e-12);
  }

  @Test
  void singleGrayChannelIsWhiteWithItsDisplayRange() {
    ImagePlus imp = hyperstack("8-bit", 1, 2, 1);
    imp.setDisplayRange(51, 204);
    Volume v = ImagePlusSource.load(imp, LoadOptions.DEFAULT);
    ChannelInfo c = v.channelInfo().get(0);
    assertArrayEquals(new double[] {1, 1, 1}, c.color(), 1e-12);
    assertEquals(0.2, c.dark(), 1e-12);
    assertEquals(0.8, c.bright(), 1e-12);
  }

  private static LUT table(java.util.function.IntFunction<int[]> entry) {
    byte[] r = new byte[256];
    byte[] g = new byte[256];
    byte[] b = new byte[256];
    for (int k = 0; k < 256; k++) {
      int[] e = entry.apply(k);
      r[k] = (byte) e[0];
      g[k] = (byte) e[1];
      b[k] = (byte) e[2];
    }
    return new LUT(r, g, b);
  }

  @Test
  void aLutThatIsNotOneColoursRampComesThroughAsACustomMap() {
    ImagePlus imp = hyperstack("16-bit", 1, 2, 1);
    // Black to red to yellow: no single colour's ramp.
    imp.getProcessor()
        .setLut(table(k -> new int[] {Math.min(255, 2 * k), Math.max(0, 2 * k - 255), 0}));
    ImagePlusSource src = new ImagePlusSource(imp);
    org.leversc.fiji.math.ColorMap map = src.channelMap(0);
    assertEquals("custom", map.name());
    assertArrayEquals(new double[] {1, 1 / 255.0, 0}, map.color(128 / 255.0, null), 1e-6);
    assertFalse(src.labelChannel(0));
    Volume v = ImagePlusSource.load(imp, LoadOptions.DEFAULT);
    assertEquals(map, v.channelInfo().get(0).lut());
    var state = org.leversc.fiji.params.FigureState.of(v);
    assertEquals(map, state.render().get(0).lut());
    // A ramp (ImageJ's Green) stays the channel's solid colour.
    imp.getProcessor().setLut(LUT.createLutFromColor(Color.GREEN));
    assertEquals(null, new ImagePlusSource(imp).channelMap(0));
  }

  @Test
  void aLabelLutMakesTheChannelALabelChannel() {
    ImagePlus imp = hyperstack("16-bit", 1, 2, 1);
    java.util.Random rnd = new java.util.Random(3);
    int[][] entries = new int[256][];
    entries[0] = new int[] {0, 0, 0};
    for (int k = 1; k < 256; k++) {
      entries[k] = new int[] {rnd.nextInt(256), rnd.nextInt(256), rnd.nextInt(256)};
    }
    imp.getProcessor().setLut(table(k -> entries[k]));
    ImagePlusSource src = new ImagePlusSource(imp);
    assertTrue(src.labelChannel(0));
    assertEquals(null, src.channelMap(0));
    Volume v = ImagePlusSource.load(imp, LoadOptions.DEFAULT);
    assertTrue(org.leversc.fiji.params.FigureState.of(v).render().get(0).labels());
    imp.getProcessor().setLut(LUT.createLutFromColor(Color.WHITE));
    assertFalse(new ImagePlusSource(imp).labelChannel(0));
  }
}
