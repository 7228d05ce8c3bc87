package org.leversc.fiji.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import org.leversc.fiji.volume.Volume;
import org.leversc.fiji.volume.VolumeLoader;

/** The per-frame sample budget of SPEC §6, enforced where both renderers take their step. */
class RaySetupTest {

  /** A single-channel volume of smooth ramps, so every sample counts. */
  private static Volume ramp(int nx, int ny, int nz, double[] size) {
    return VolumeLoader.load(
        TestScenes.function(
            nx, ny, nz, 1, 1, size, (t, c, x, y, z) -> x + 2.0 * y + 3.0 * z + (x * y) % 5));
  }

  /** No ray inside the box is longer than its diagonal. */
  private static int worstRay(RaySetup s) {
    return s.sampleCount(2 * s.scene.volume().geometry().boundingRadius());
  }

  @Test
  void theSampleBudgetBoundsEveryRayOfAnAbsurdlyThinVolumeSeenEdgeOn() throws Exception {
    // A 4³ image as anisotropic as a volume may be, at the highest sample rate, seen edge-on:
    // SPEC §4's Δ alone would put 3.6 million samples on the middle row's rays.
    Volume v = ramp(4, 4, 4, new double[] {1, 1, 1 / VolumeLoader.MAX_ANISOTROPY});
    Scene s = TestScenes.scene(v, 801, 601);
    s = s.withView(TestScenes.rotated(s.view(), 1, 0, 0, 90).withSampleRate(64));
    RaySetup setup = new RaySetup(s);
    assertTrue(worstRay(setup) <= RaySetup.MAX_SAMPLES_PER_RAY, "samples " + worstRay(setup));
    assertTrue(setup.budgetBinds);
    assertTrue(setup.sampleRate < 64, "the opacity correction follows the coarser step");

    try (CpuRenderer r = new CpuRenderer(2)) {
      long t0 = System.nanoTime();
      Frame f = r.render(s);
      double seconds = (System.nanoTime() - t0) / 1e9;
      assertTrue(seconds < 10, "an 801×601 frame took " + seconds + " s");
      int lit = 0;
      for (int p : f.rgb()) {
        lit += (p & 0xffffff) != 0 ? 1 : 0;
      }
      assertTrue(lit > 0, "the slab is still drawn");
    }
  }

  @Test
  void theBudgetLeavesOrdinaryFramesToSpecSection4() {
    for (Volume v :
        new Volume[] {TestScenes.ramps(), TestScenes.spheroid(8), TestScenes.blobs(3, 8)}) {
      for (double rate : new double[] {0.5, 1, 4, 64}) {
        Scene s = TestScenes.scene(v, 64, 48);
        RaySetup setup = new RaySetup(s.withView(s.view().withSampleRate(rate)));
        assertFalse(setup.budgetBinds);
        assertEquals(v.geometry().finestSpacingWorld() / rate, setup.step);
        assertEquals(rate, setup.sampleRate);
      }
    }
  }

  @Test
  void aFrameWhoseBudgetBindsLooksLikeTheSameViewAtALowerRate() {
    // 128×128×8: at sampleRate 64 the diagonal would take 11,585 samples, over the budget.
    Volume v = ramp(128, 128, 8, new double[] {1, 1, 1});
    Scene s = TestScenes.scene(v, 40, 30);
    s = s.withView(TestScenes.rotated(s.view(), 1, 0, 0, 30));
    Scene bound = s.withView(s.view().withSampleRate(64));
    assertTrue(new RaySetup(bound).budgetBinds);
    Scene free = s.withView(s.view().withSampleRate(16));
    assertFalse(new RaySetup(free).budgetBinds);
    try (CpuRenderer r = new CpuRenderer(2)) {
      int[] a = r.render(bound).rgb();
      int[] b = r.render(free).rgb();
      double sum = 0;
      int max = 0;
      int lit = 0;
      for (int i = 0; i < a.length; i++) {
        for (int sh = 0; sh < 24; sh += 8) {
          int d = Math.abs(((a[i] >> sh) & 0xff) - ((b[i] >> sh) & 0xff));
          sum += d;
          max = Math.max(max, d);
        }
        lit += (b[i] & 0xff) > 20 ? 1 : 0;
      }
      assertTrue(lit > a.length / 4, "the volume fills the view");
      double mean = sum / (3.0 * a.length);
      assertTrue(mean < 0.5 && max <= 2, "mean " + mean + ", max " + max);
    }
  }
}
