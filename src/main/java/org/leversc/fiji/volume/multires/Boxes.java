package org.leversc.fiji.volume.multires;

import java.util.Arrays;

/** Argument checks the sources share. */
public final class Boxes {

  private Boxes() {}

  /**
   * Checks a {@link MultiResolutionSource#read} request.
   *
   * @throws IllegalArgumentException naming what is outside the source
   */
  public static void check(
      MultiResolutionSource s,
      int level,
      int time,
      int channel,
      int[] min,
      int[] size,
      float[] out) {
    check(s, level, time, channel, min, size, out.length);
  }

  /** As {@link #check(MultiResolutionSource, int, int, int, int[], int[], float[])}, any output. */
  public static void check(
      MultiResolutionSource s, int level, int time, int channel, int[] min, int[] size, int out) {
    if (level < 0 || level >= s.levels()) {
      throw new IllegalArgumentException("level " + level + " outside 0…" + (s.levels() - 1));
    }
    if (time < 0 || time >= s.frames() || channel < 0 || channel >= s.channels()) {
      throw new IllegalArgumentException(
          "time " + time + ", channel " + channel + " outside the source");
    }
    int[] d = s.dims(level);
    for (int a = 0; a < 3; a++) {
      if (min[a] < 0 || size[a] < 1 || min[a] + size[a] > d[a]) {
        throw new IllegalArgumentException(
            "box "
                + Arrays.toString(min)
                + " + "
                + Arrays.toString(size)
                + " outside level "
                + level
                + " "
                + Arrays.toString(d));
      }
    }
    if (out < (long) size[0] * size[1] * size[2]) {
      throw new IllegalArgumentException("output holds " + out + " values, the box more");
    }
  }
}
