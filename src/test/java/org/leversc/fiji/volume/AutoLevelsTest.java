package org.leversc.fiji.volume;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import ij.ImagePlus;
import org.junit.jupiter.api.Test;

class AutoLevelsTest {

  @Test
  void hotPixelsDoNotSetTheBrightLevel() {
    ImagePlus imp = SixteenBitStorageTest.hotPixelImage(20, 20, 10); // 100…2000, one at 65535
    Volume v = ImagePlusSource.load(imp, LoadOptions.DEFAULT);
    double[] l = AutoLevels.of(v, 0, 0, AutoLevels.SATURATED_PERCENT);
    ChannelInfo ci = v.channelInfo().get(0);
    double dark = ci.min() + l[0] * (ci.max() - ci.min());
    double bright = ci.min() + l[1] * (ci.max() - ci.min());
    // 4000 voxels: 0.175 % is 7 voxels each side.
    float[] sorted = new float[4000];
    for (int z = 0; z < 10; z++) {
      float[] px = (float[]) imp.getStack().getProcessor(z + 1).convertToFloat().getPixels();
      System.arraycopy(px, 0, sorted, 400 * z, 400);
    }
    java.util.Arrays.sort(sorted);
    assertEquals(sorted[7], dark, 0.5);
    assertEquals(sorted[4000 - 8], bright, 0.5);
    assertTrue(bright <= 2000, "bright " + bright);
  }
}
