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

  @Test
  void aSeriesBeyondTheBudgetFindsThePrefetchedPointResidentAndMatchesTheReference() {
    Volume v = VolumeLoader.load(series(4, 0), LoadOptions.DEFAULT);
    Scene base = TestScenes.scene(v, 48, 40);
    gl.setTimePointBudget(2 * v.bytesPerFrame()); // two of the four points fit
    try {
      for (int round = 0; round < 2; round++) {
        for (int t = 0; t < 4; t++) {
          Scene s = base.withView(base.view().withTime(t));
          int[] before = gl.residentTimePoints();
          Frame f = gl.render(s);
          int[] drawn = gl.residentTimePoints();
          if (round > 0 || t > 0) {
            assertEquals(before[2], drawn[2], "time " + t + " was uploaded ahead of its frame");
          }
          assertTrue(within(f, cpu.render(s)), "time " + t + " against the reference");
          Scene next = base.withView(base.view().withTime((t + 1) % 4));
          gl.prefetch(next);
          int[] after = gl.residentTimePoints();
          assertEquals(drawn[1] + 1, after[1], "time " + (t + 1) % 4 + " uploaded ahead");
          assertEquals(2, after[0], "the budget holds two points");
          // The point shown stayed resident: drawing it again uploads nothing.
          assertArrayEquals(f.rgb(), gl.render(s).rgb(), "time " + t + " drawn again");
          assertEquals(after[1], gl.residentTimePoints()[1], "time " + t + " kept");
        }
      }
      // A budget that holds one point only: prefetching would evict the point shown, so it waits.
      gl.setTimePointBudget(v.bytesPerFrame());
      gl.render(base);
      int[] one = gl.residentTimePoints();
      gl.prefetch(base.withView(base.view().withTime(1)));
      assertArrayEquals(one, gl.residentTimePoints(), "nothing evicted for a prefetch");
    } finally {
      gl.setTimePointBudget(TimePointTextures.DEFAULT_BUDGET);
    }
  }
}
