package org.leversc.fiji.render;

import java.util.Arrays;
import java.util.LinkedHashMap;
import java.util.Map;
import org.leversc.fiji.math.LabelPalette;
import org.leversc.fiji.params.ChannelParams;
import org.leversc.fiji.volume.ChannelInfo;

/**
 * A label channel's colour per stored value (SPEC §4 "Label channels"): entry s is the palette
 * colour of the id that stored value s stands for ({@link ChannelInfo#rawOf}, rounded), with
 * opacity 1 where the channel draws that id and 0 where it does not (id 0, a hidden id, or not the
 * solo id). Both renderers read the same table: the CPU reference directly, the GL raycaster as an
 * 8-bit texture (the palette's components are multiples of 1/255, so it holds them exactly). Tables
 * are kept for the last few channels asked for, since every frame asks again.
 */
public final class LabelColors {

  private static final int KEPT = 8;

  private static final Map<String, LabelColors> RECENT =
      new LinkedHashMap<>(16, 0.75f, true) {
        @Override
        protected boolean removeEldestEntry(Map.Entry<String, LabelColors> e) {
          return size() > KEPT;
        }
      };

  private final byte[] rgba; // per stored value: r, g, b, shown (0 or 255)
  private final String key;

  private LabelColors(byte[] rgba, String key) {
    this.rgba = rgba;
    this.key = key;
  }

  /** The table of a channel whose stored values run 0…maxStored. */
  public static LabelColors of(ChannelInfo info, int maxStored, ChannelParams p) {
    String key =
        info.min()
            + "/"
            + info.max()
            + "/"
            + info.full()
            + "/"
            + info.exact()
            + "/"
            + maxStored
            + "/"
            + Arrays.toString(p.hiddenLabels())
            + "/"
            + p.soloLabel();
    synchronized (RECENT) {
      LabelColors c = RECENT.get(key);
      if (c != null) {
        return c;
      }
    }
    byte[] rgba = new byte[4 * (maxStored + 1)];
    for (int s = 0; s <= maxStored; s++) {
      long id = id(info, s);
      if (!p.showsLabel(id)) {
        continue;
      }
      double[] rgb = LabelPalette.color(id);
      for (int k = 0; k < 3; k++) {
        rgba[4 * s + k] = (byte) Math.round(rgb[k] * 255);
      }
      rgba[4 * s + 3] = (byte) 255;
    }
    LabelColors c = new LabelColors(rgba, key);
    synchronized (RECENT) {
      RECENT.put(key, c);
    }
    return c;
  }

  /** The id stored value s stands for. */
  public static long id(ChannelInfo info, int s) {
    return Math.round(info.rawOf(s));
  }

  /** Whether the channel draws the id of stored value s. */
  public boolean shown(int s) {
    return rgba[4 * s + 3] != 0;
  }

  /** Component k (0–2) of stored value s's colour, in [0, 1]. */
  public double component(int s, int k) {
    return (rgba[4 * s + k] & 0xff) / 255.0;
  }

  /** Stored values in the table. */
  public int size() {
    return rgba.length / 4;
  }

  /** The table as bytes r, g, b, shown per stored value (a copy). */
  public byte[] rgba() {
    return rgba.clone();
  }

  /** Identifies the table's contents (for caching an upload). */
  public String key() {
    return key;
  }
}
