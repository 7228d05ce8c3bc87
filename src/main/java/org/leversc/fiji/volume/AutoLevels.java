package org.leversc.fiji.volume;

/**
 * ImageJ's Auto contrast on a volume's channel: the dark and bright levels that leave a saturated
 * fraction of the voxels outside, half below and half above (ImageJ's default 0.35 %), so a few hot
 * pixels do not set the bright level.
 */
public final class AutoLevels {

  /** ImageJ's default saturated percentage. */
  public static final double SATURATED_PERCENT = 0.35;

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
    return new double[] {Math.min(1, low / (double) full), Math.min(1, high / (double) full)};
  }
}
