package org.leversc.fiji.render.gl;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import org.leversc.fiji.render.Frame;
import org.leversc.fiji.render.Scene;
import org.leversc.fiji.render.TestScenes;
import org.leversc.fiji.volume.LoadOptions;
import org.leversc.fiji.volume.Volume;
import org.leversc.fiji.volume.VolumeLoader;
import org.leversc.fiji.volume.VoxelSource;

/** Time points stay on the GPU: stepping through a series uploads each point once. */
class TimePointTexturesTest extends GlTestBase {

  private static VoxelSource series(int frames, double shift) {
    return TestScenes.function(
        20,
        16,
        10,
        2,
        frames,
        new double[] {1, 1, 1.5},
        (t, c, x, y, z) ->
            Math.round(
                1000
                    * Math.exp(
                        -((x - 5 - 3 * t - shift) * (x - 5 - 3 * t - shift)
                                + (y - 8) * (y - 8)
                                + (z - 5) * (z - 5) * 2)
                            / (12.0 + 4 * c))));
  }

  @Test
  void steppingTimeUploadsEachPointOnceAndMatchesTheReference() {
    Volume v = VolumeLoader.load(series(4, 0), LoadOptions.DEFAULT);
    Scene base = TestScenes.scene(v, 48, 40);
    int[] before = gl.residentTimePoints();
    Frame[] first = new Frame[4];
    for (int round = 0; round < 2; round++) {
      for (int t = 0; t < 4; t++) {
        Scene s = base.withView(base.view().withTime(t));
        Frame f = gl.render(s);
        if (round == 0) {
          first[t] = f;
          assertTrue(within(f, cpu.render(s)), "time " + t + " against the reference");
        } else {
          assertArrayEquals(first[t].rgb(), f.rgb(), "time " + t + " drawn again");
        }
      }
    }
    int[] after = gl.residentTimePoints();
    assertEquals(4, after[0], "all four time points resident");
    assertEquals(4, after[1] - before[1], "each uploaded once");
    // Replacing one time point keeps the others' textures: only the new one is uploaded.
    Volume one = VolumeLoader.load(series(1, 6), LoadOptions.DEFAULT);
    assertEquals(v.channelInfo().get(0).min(), one.channelInfo().get(0).min());
    Volume replaced = VolumeLoader.replaceFrame(v, series(1, 6), 2);
    for (int t = 0; t < 4; t++) {
      Scene s = base.withView(base.view().withTime(t));
      gl.render(new Scene(replaced, s.view(), s.channels(), false, 48, 40));
    }
    assertEquals(5, gl.residentTimePoints()[1] - before[1]);
  }
}
