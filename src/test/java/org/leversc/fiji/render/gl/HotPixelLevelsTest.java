package org.leversc.fiji.render.gl;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import ij.IJ;
import ij.ImagePlus;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.leversc.fiji.params.ChannelParams;
import org.leversc.fiji.params.ClipMode;
import org.leversc.fiji.params.FigureState;
import org.leversc.fiji.render.Frame;
import org.leversc.fiji.render.Scene;
import org.leversc.fiji.volume.ImagePlusSource;
import org.leversc.fiji.volume.LoadOptions;
import org.leversc.fiji.volume.Volume;

/**
 * SPEC §2: a 100–2000 image with one hot pixel at 65535, shown with narrow levels, keeps its
 * gradations at 16 bits (GL equal to the CPU reference) and loses them at 8.
 */
class HotPixelLevelsTest extends GlTestBase {

  private static ImagePlus image() {
    int n = 24;
    ImagePlus imp = IJ.createImage("hot", "16-bit black", n, n, 1, 8, 1);
    for (int z = 0; z < 8; z++) {
      var ip = imp.getStack().getProcessor(z + 1);
      for (int y = 0; y < n; y++) {
        for (int x = 0; x < n; x++) {
          // A smooth ramp 100…2000 across x, slightly tilted in y.
          ip.putPixelValue(x, y, 100 + Math.round(1900.0 * (x + 0.3 * y) / (1.3 * (n - 1))));
        }
      }
    }
    imp.getStack().getProcessor(1).putPixelValue(0, 0, 65535);
    return imp;
  }

  /** Slice view of the middle plane, levels over raw 600…1600 of the 100…65535 range. */
  private static Scene scene(Volume v) {
    FigureState m = FigureState.of(v);
    var ci = v.channelInfo().get(0);
    double dark = (600 - ci.min()) / (ci.max() - ci.min());
    double bright = (1600 - ci.min()) / (ci.max() - ci.min());
    List<ChannelParams> ch = new ArrayList<>();
    for (ChannelParams c : m.render()) {
      ch.add(c.withAlpha(1).withLevels(dark, 0.5, bright));
    }
    return new Scene(v, m.view().withClipMode(ClipMode.SLICE), ch, false, 72, 64);
  }

  @Test
  void narrowLevelsMatchTheReferenceAtSixteenBitsAndVisiblyNotAtEight() {
    ImagePlus imp = image();
    Volume wide = ImagePlusSource.load(imp, LoadOptions.DEFAULT);
    Volume narrow = ImagePlusSource.load(imp, LoadOptions.DEFAULT.withBitDepth(8));
    assertEquals(16, wide.bitDepth());
    Frame reference = cpu.render(scene(wide));
    Frame gl16 = gl.render(scene(wide));
    Frame gl8 = gl.render(scene(narrow));
    double[] d16 = gl16.difference(reference);
    double[] d8 = gl8.difference(reference);
    assertTrue(within(gl16, reference), "16-bit GL vs reference: " + d16[0] + " / " + d16[1]);
    // At 8 bits one level is 257 raw units: the 1000-unit ramp keeps about 4 steps.
    assertTrue(d8[1] > 20, "8-bit GL should visibly differ: p99 " + d8[1] + ", mean " + d8[0]);
    int g16 = distinctGreys(gl16);
    int g8 = distinctGreys(gl8);
    assertTrue(g16 > 4 * g8, "posterized at 8 bits: " + g16 + " vs " + g8 + " grey levels");
  }

  private static int distinctGreys(Frame f) {
    java.util.Set<Integer> s = new java.util.HashSet<>();
    for (int p : f.rgb()) {
      s.add(p & 0xff);
    }
    return s.size();
  }
}
