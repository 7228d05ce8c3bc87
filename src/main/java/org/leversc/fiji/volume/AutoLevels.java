package org.leversc.fiji.volume;

/**
 * Render settings chosen from the data (SPEC §2 "The first look"), for images shown without any,
 * and for the sidebar's Auto; and ImageJ's Auto contrast, the fallback where the rule finds no
 * background.
 *
 * <p>The rule, per channel, on the stored values of the whole volume (a regular sample of at most
 * {@value #SAMPLE_VOXELS} voxels spread over every time point's grid where it is larger):
 *
 * <ol>
 *   <li><b>Background</b>: the mode m of the histogram between its 0.1 and 99.9 percentiles (256
 *       bins, smoothed over three), the level most voxels sit at in dense noisy microscopy or the
 *       air around an MRI head. Its noise σ is measured below the mode, where no structure is: the
 *       distance from m to the value that leaves 32 % of the voxels under m below it (one σ of a
 *       Gaussian). <b>dark</b> = m + 3σ (at least one bin above m), so the noise is transparent.
 *   <li><b>Bright</b>: the 99.5 percentile of the voxels above dark: the structures' top; at most
 *       the value that leaves ImageJ's 0.175 % of all voxels above it, so a few hot voxels do not
 *       set it where the structures are small.
 *   <li><b>Opacity</b>: with the linear transfer function between them, every axis-parallel ray of
 *       the sample (along x, y and z, counted in samples of the finest voxel side, as the renderer
 *       steps at sample rate 1) sums its intensities S. A ray of constant opacity α composites to
 *       about 1 − exp(−α·S). α is chosen so that the 90th percentile of the rays that meet anything
 *       reaches {@value #RAY_OPACITY} (S·α = −ln(1 − {@value #RAY_OPACITY})): most rays stay below
 *       saturation and their differences stay visible; α is at most 1. Beyond three channels the
 *       colours share components, so α is divided by ⌈C / 3⌉.
 * </ol>
 *
 * Where the channel has no background peak below its top (dark would reach the 99.9 percentile),
 * dark and bright are ImageJ's Auto (0.35 % saturated) and the opacity follows the same ray rule.
 */
public final class AutoLevels {

  /** ImageJ's default saturated percentage. */
  public static final double SATURATED_PERCENT = 0.35;

  /** Voxels of one channel the rule reads at most. */
  public static final long SAMPLE_VOXELS = 1L << 24;

  /** Opacity the 90th-percentile ray reaches under the chosen alpha. */
  public static final double RAY_OPACITY = 0.9;

  private static final int BINS = 256;

  /** Settings of one channel chosen by the first-look rule: normalized levels and an opacity. */
  public record Look(double dark, double bright, double alpha) {}

  private AutoLevels() {}

  /**
   * Normalized [dark, bright] for channel c at time t.
   *
   * @param saturatedPercent percent of voxels left outside, half each side
   */
  public static double[] of(Volume v, int t, int c, double saturatedPercent) {
    int full = v.channelInfo().get(c).full();
    long[] hist = new long[v.maxRaw() + 1];
    int n = (int) v.voxelsPerChannel();
    for (int i = 0; i < n; i++) {
      hist[v.raw(t, c, i)]++;
    }
    int[] lh = saturated(hist, n, saturatedPercent);
    return new double[] {Math.min(1, lh[0] / (double) full), Math.min(1, lh[1] / (double) full)};
  }

  private static int[] saturated(long[] hist, long n, double saturatedPercent) {
    long cut = (long) Math.floor(n * saturatedPercent / 200);
    long sum = 0;
    int low = 0;
    while (low < hist.length - 1 && sum + hist[low] <= cut) {
      sum += hist[low++];
    }
    sum = 0;
    int high = hist.length - 1;
    while (high > low && sum + hist[high] <= cut) {
      sum += hist[high--];
    }
    return new int[] {low, high};
  }

  /** The first look of every channel of a volume (see the class comment). */
  public static Look[] firstLook(Volume v) {
    Look[] out = new Look[v.channels()];
    for (int c = 0; c < out.length; c++) {
      out[c] = firstLook(v, c);
    }
    return out;
  }

  /** The first look of channel c, from all of its time points (sampled where large). */
  public static Look firstLook(Volume v, int c) {
    if (v.channelInfo().get(c).constant()) {
      return new Look(0, 1, 1);
    }
    Sampling g = new Sampling(v);
    long[] hist = new long[v.maxRaw() + 1];
    for (int t : g.ts) {
      for (int z = 0; z < g.dims[2]; z += g.k) {
        for (int y = 0; y < g.dims[1]; y += g.k) {
          int row = g.dims[0] * (y + g.dims[1] * z);
          for (int x = 0; x < g.dims[0]; x += g.k) {
            hist[v.raw(t, c, row + x)]++;
          }
        }
      }
    }
    return firstLook(v, c, hist);
  }

  /**
   * The first look of channel c with its levels from a histogram of stored values (index: stored
   * value) gathered elsewhere, e.g. from a sample of a multiresolution image's finest level while
   * the volume is its coarsest; the opacity still comes from the volume's rays.
   */
  public static Look firstLook(Volume v, int c, long[] hist) {
    return firstLook(v, c, hist, v.channels(), new double[] {1, 1, 1});
  }

  /**
   * As {@link #firstLook(Volume, int, long[])} on a stand-in for the image shown: {@code v} holds
   * channel c of a sample of it (a mosaic of boxes spread over it), the image has {@code channels}
   * channels, and a ray along axis a of the image takes {@code raySteps[a]} times as many samples
   * per voxel of {@code v} as one of {@code v} would.
   */
  public static Look firstLook(Volume v, int c, long[] hist, int channels, double[] raySteps) {
    ChannelInfo ci = v.channelInfo().get(c);
    int full = ci.full();
    if (ci.constant()) {
      return new Look(0, 1, 1);
    }
    long n = 0;
    for (long h : hist) {
      n += h;
    }
    if (n == 0) {
      return new Look(0, 1, 1);
    }
    Sampling g = new Sampling(v);
    int[] dims = g.dims;
    int k = g.k;
    int nx = (dims[0] + k - 1) / k;
    int ny = (dims[1] + k - 1) / k;
    int nz = (dims[2] + k - 1) / k;
    int[] ts = g.ts;
    int times = ts.length;
    double[] levels = levels(hist, n);
    if (levels == null) {
      int[] lh = saturated(hist, n, SATURATED_PERCENT);
      levels = new double[] {lh[0], Math.max(lh[0] + 1, lh[1])};
    }
    double dark = levels[0];
    double bright = levels[1];
    // Column sums of the linear transfer function along x, y and z, in samples.
    double[] size = v.geometry().voxelSize();
    double finest = Math.min(size[0], Math.min(size[1], size[2]));
    double[] perVoxel = {
      size[0] / finest * k * raySteps[0],
      size[1] / finest * k * raySteps[1],
      size[2] / finest * k * raySteps[2]
    };
    double[] sx = new double[ny * nz];
    double[] sy = new double[nx * nz];
    double[] sz = new double[nx * ny];
    double[] all = new double[(sx.length + sy.length + sz.length) * times];
    int at = 0;
    double span = bright - dark;
    for (int t : ts) {
      java.util.Arrays.fill(sx, 0);
      java.util.Arrays.fill(sy, 0);
      java.util.Arrays.fill(sz, 0);
      for (int z = 0, iz = 0; z < dims[2]; z += k, iz++) {
        for (int y = 0, iy = 0; y < dims[1]; y += k, iy++) {
          int row = dims[0] * (y + dims[1] * z);
          for (int x = 0, ix = 0; x < dims[0]; x += k, ix++) {
            double i = (v.raw(t, c, row + x) - dark) / span;
            if (i <= 0) {
              continue;
            }
            i = Math.min(1, i);
            sx[iy + ny * iz] += i;
            sy[ix + nx * iz] += i;
            sz[ix + nx * iy] += i;
          }
        }
      }
      at = lit(sx, perVoxel[0], all, at);
      at = lit(sy, perVoxel[1], all, at);
      at = lit(sz, perVoxel[2], all, at);
    }
    double alpha = 1;
    if (at > 0) {
      double[] lit = java.util.Arrays.copyOf(all, at);
      java.util.Arrays.sort(lit);
      double ref = lit[(int) Math.min(at - 1, Math.floor(0.9 * at))];
      int share = (channels + 2) / 3;
      alpha = Math.min(1, -Math.log(1 - RAY_OPACITY) / (ref * share));
    }
    return new Look(Math.min(1, dark / full), Math.min(1, bright / full), alpha);
  }

  /** Which voxels and time points the rule reads: every k-th along each axis, up to 4 times. */
  private static final class Sampling {
    final int[] dims;
    final int k;
    final int[] ts;

    Sampling(Volume v) {
      dims = v.geometry().dims();
      int frames = v.frames();
      int times = Math.min(frames, 4);
      double voxels = (double) dims[0] * dims[1] * dims[2] * times;
      k = (int) Math.max(1, Math.ceil(Math.cbrt(voxels / SAMPLE_VOXELS)));
      ts = new int[times];
      for (int i = 0; i < times; i++) {
        ts[i] = (int) ((long) i * (frames - 1) / Math.max(1, times - 1));
      }
    }
  }

  private static int lit(double[] sums, double weight, double[] out, int at) {
    for (double s : sums) {
      if (s > 0) {
        out[at++] = s * weight;
      }
    }
    return at;
  }

  /** [dark, bright] in stored values from the background rule, or null where it finds none. */
  private static double[] levels(long[] hist, long n) {
    int lo = quantile(hist, n, 0.001);
    int hi = quantile(hist, n, 0.999);
    if (hi <= lo) {
      return null;
    }
    double w = (hi - lo + 1) / (double) BINS;
    long[] coarse = new long[BINS];
    for (int s = lo; s <= hi; s++) {
      coarse[(int) Math.min(BINS - 1, (s - lo) / w)] += hist[s];
    }
    int mode = 0;
    double best = -1;
    for (int b = 0; b < BINS; b++) {
      double smooth =
          coarse[b] + 0.5 * ((b > 0 ? coarse[b - 1] : 0) + (b < BINS - 1 ? coarse[b + 1] : 0));
      if (smooth > best) {
        best = smooth;
        mode = b;
      }
    }
    // The mode as the most common value within its bin.
    int m = (int) Math.ceil(lo + mode * w);
    int mEnd = (int) Math.min(hi, Math.ceil(lo + (mode + 1) * w) - 1);
    int peak = m;
    for (int s = m; s <= mEnd; s++) {
      if (hist[s] > hist[peak]) {
        peak = s;
      }
    }
    long below = 0;
    for (int s = 0; s <= peak; s++) {
      below += hist[s];
    }
    int sigmaAt = quantile(hist, n, 0.32 * below / (double) n);
    double sigma = Math.max(0, peak - sigmaAt);
    double dark = peak + Math.max(3 * sigma, Math.max(1, w));
    if (dark >= hi) {
      return null;
    }
    long under = 0;
    for (int s = 0; s <= (int) dark && s < hist.length; s++) {
      under += hist[s];
    }
    double f = under / (double) n;
    // Of the voxels above dark, the 99.5th percentile; but never among the top 0.175 % of all
    // (ImageJ's saturated share on the bright side), so a few hot pixels cannot set it where
    // the structures are small.
    double bright =
        Math.min(
            quantile(hist, n, f + 0.995 * (1 - f)), quantile(hist, n, 1 - SATURATED_PERCENT / 200));
    return new double[] {dark, Math.max(bright, dark + 1)};
  }

  /** The smallest stored value with at least a fraction p of the n voxels at or below it. */
  private static int quantile(long[] hist, long n, double p) {
    long want = (long) Math.ceil(Math.max(1, p * n));
    long sum = 0;
    for (int s = 0; s < hist.length; s++) {
      sum += hist[s];
      if (sum >= want) {
        return s;
      }
    }
    return hist.length - 1;
  }
}
