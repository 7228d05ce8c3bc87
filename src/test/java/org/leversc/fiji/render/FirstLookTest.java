package org.leversc.fiji.render;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Random;
import org.junit.jupiter.api.Test;
import org.leversc.fiji.params.FigureState;
import org.leversc.fiji.volume.ChannelInfo;
import org.leversc.fiji.volume.Volume;
import org.leversc.fiji.volume.VolumeLoader;

/**
 * The first look (SPEC §2) on a volume that looks like fluorescence microscopy: a dense noisy
 * background with bright blobs. With no settings the default frame is neither a silhouette nor
 * black: of its lit pixels (brightest component above 8/255) at most 5 % are saturated (a component
 * at 250/255 or more), and their luminance spreads (standard deviation ≥ 0.08).
 */
class FirstLookTest {

  private static final int N = 48;

  /** Background 400 ± 20 everywhere, 20 blobs up to ~3000 with texture. */
  private static Volume nuclei() {
    Random r = new Random(7);
    double[][] blobs = new double[20][4];
    for (double[] b : blobs) {
      b[0] = 6 + r.nextDouble() * (N - 12);
      b[1] = 6 + r.nextDouble() * (N - 12);
      b[2] = 4 + r.nextDouble() * (N / 2.0 - 8);
      b[3] = 0.5 + 0.5 * r.nextDouble();
    }
    float[] noise = new float[N * N * N / 2];
    for (int i = 0; i < noise.length; i++) {
      noise[i] = (float) r.nextGaussian();
    }
    return VolumeLoader.load(
        TestScenes.function(
            N,
            N,
            N / 2,
            1,
            1,
            new double[] {0.5, 0.5, 1},
            (t, c, x, y, z) -> {
              double s = 0;
              for (double[] b : blobs) {
                double d2 =
                    ((x - b[0]) * (x - b[0]) + (y - b[1]) * (y - b[1])) / 16
                        + (z - b[2]) * (z - b[2]) / 4;
                s = Math.max(s, b[3] / (1 + Math.exp(Math.min(50, (d2 - 1) * 6))));
              }
              double n = noise[x + N * (y + N * z)];
              return Math.round(400 + 2600 * s * (1 + 0.2 * n) + 20 * n);
            }));
  }

  @Test
  void aNoisyStackWithBrightStructuresIsNeitherASilhouetteNorBlack() {
    Volume v = nuclei();
    ChannelInfo ci = v.channelInfo().get(0);
    double dark = ci.min() + ci.dark() * (ci.max() - ci.min());
    assertTrue(dark > 440 && dark < 1000, "dark " + dark + " above the background's noise");
    assertTrue(ci.alpha() < 1, "alpha " + ci.alpha());
    FigureState s = FigureState.of(v);
    double[] look = measure(v, s.render());
    assertTrue(look[0] > 0.05, "lit " + look[0]);
    assertTrue(look[1] <= 0.05, look[1] + " of the lit pixels saturated");
    assertTrue(look[2] >= 0.08, "luminance spread " + look[2]);
    // The measure can fail: the earlier defaults (opaque, levels 0…1) make a silhouette.
    java.util.List<org.leversc.fiji.params.ChannelParams> old = new java.util.ArrayList<>();
    for (var c : s.render()) {
      old.add(c.withAlpha(1).withLevels(0, 0.5, 1));
    }
    double[] before = measure(v, old);
    assertTrue(before[1] > 0.05 || before[2] < 0.08, java.util.Arrays.toString(before));
  }

  /** [lit fraction of the frame, saturated fraction of the lit pixels, luminance spread]. */
  private static double[] measure(
      Volume v, java.util.List<org.leversc.fiji.params.ChannelParams> channels) {
    FigureState s = FigureState.of(v);
    Frame f = new CpuRenderer(2).render(new Scene(v, s.view(), channels, false, 96, 72));
    int lit = 0;
    int saturated = 0;
    double sum = 0;
    double sum2 = 0;
    for (int y = 0; y < f.height(); y++) {
      for (int x = 0; x < f.width(); x++) {
        int[] rgb = {f.component(x, y, 0), f.component(x, y, 1), f.component(x, y, 2)};
        int max = Math.max(rgb[0], Math.max(rgb[1], rgb[2]));
        if (max <= 8) {
          continue;
        }
        lit++;
        saturated += max >= 250 ? 1 : 0;
        double lum = (0.2126 * rgb[0] + 0.7152 * rgb[1] + 0.0722 * rgb[2]) / 255;
        sum += lum;
        sum2 += lum * lum;
      }
    }
    if (lit == 0) {
      return new double[] {0, 0, 0};
    }
    double spread = Math.sqrt(Math.max(0, sum2 / lit - (sum / lit) * (sum / lit)));
    return new double[] {lit / (double) (f.width() * f.height()), saturated / (double) lit, spread};
  }
}
