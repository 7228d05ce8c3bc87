package org.leversc.fiji.figure;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import org.leversc.fiji.params.ChannelParams;
import org.leversc.fiji.params.FigureModel;
import org.leversc.fiji.params.FigureState;
import org.leversc.fiji.render.RenderLimits;
import org.leversc.fiji.volume.ChannelInfo;
import org.leversc.fiji.volume.Volume;
import org.leversc.fiji.volume.VolumeLoader;
import org.leversc.fiji.volume.VoxelSource;

/** What replacing one time point of a figure's image checks and changes. */
final class TimePoints {

  private TimePoints() {}

  /** How one time point disagrees with the image shown, or null where it fits. */
  static String mismatch(Volume v, VoxelSource one, int frames) {
    int[] dims = v.sourceGeometry().dims();
    int[] got = {one.sizeX(), one.sizeY(), one.sizeZ()};
    if (!Arrays.equals(dims, got)) {
      return String.format(
          "its Dimensions are %d×%d×%d, this one's %d×%d×%d",
          dims[0], dims[1], dims[2], got[0], got[1], got[2]);
    }
    if (v.channels() != one.channels()) {
      return "it has " + v.channels() + " channels, this one " + one.channels();
    }
    if (v.frames() != frames) {
      return "it has " + v.frames() + " time points, this header's NumberOfFrames is " + frames;
    }
    boolean wide = one.bitsPerValue() > 8;
    if (wide != (v.sourceBits() > 8)) {
      return "it is "
          + (v.sourceBits() > 8 ? "uint16" : "uint8")
          + ", this one "
          + (wide ? "uint16" : "uint8");
    }
    if (wide) {
      for (int c = 0; c < v.channels(); c++) {
        // A header that fixes another range (ValueRange, in the image's own units since
        // RawScale) belongs to another series: replacing into this one would mix the ranges.
        double[] fixed = one.fixedRange(c);
        ChannelInfo ci = v.channelInfo().get(c);
        if (fixed != null && (!ci.rangeFixed() || fixed[0] != ci.min() || fixed[1] != ci.max())) {
          return "its channel "
              + (c + 1)
              + " range is "
              + ci.min()
              + "…"
              + ci.max()
              + ", this header's ValueRange "
              + fixed[0]
              + "…"
              + fixed[1];
        }
      }
    }
    return null;
  }

  /**
   * The render parameters with each channel's dark and bright re-expressed where its range changed,
   * so they keep their raw values; null where no range changed.
   */
  static List<ChannelParams> relevel(List<ChannelParams> current, Volume before, Volume after) {
    List<ChannelParams> out = new ArrayList<>();
    boolean changed = false;
    for (int c = 0; c < current.size(); c++) {
      ChannelParams p = current.get(c);
      ChannelInfo a = before.channelInfo().get(c);
      ChannelInfo b = after.channelInfo().get(c);
      if (a.min() == b.min() && a.max() == b.max()) {
        out.add(p);
        continue;
      }
      changed = true;
      double dark = VolumeLoader.relevel(p.dark(), a.min(), a.max(), b.min(), b.max());
      double bright = VolumeLoader.relevel(p.bright(), a.min(), a.max(), b.min(), b.max());
      out.add(p.withLevels(dark, p.medium(), Math.max(dark, bright)));
    }
    return changed ? out : null;
  }

  /** {@link Figure#showTimePoint}, on the figure's model (the caller serializes the calls). */
  static Volume show(FigureModel model, RenderLimits lim, VoxelSource one, int t, int frames) {
    if (t < 0 || t >= frames) {
      throw new IllegalArgumentException(
          "time "
              + t
              + " is outside the header's NumberOfFrames "
              + frames
              + " (0…"
              + (frames - 1)
              + ")");
    }
    Volume cur = model.state().volume();
    String differs = cur == null ? "no image is shown" : mismatch(cur, one, frames);
    if (differs != null) {
      if (t != 0) {
        throw new IllegalArgumentException(
            "time="
                + t
                + " replaces a time point of the image shown, but "
                + differs
                + "; time=0 starts a new image");
      }
      Volume v = lim.loadFirstOf(one, frames);
      model.update(s -> s.withImage(v, FigureState.ImageLink.NONE));
      return v;
    }
    // Built on the image shown, committed only if it still is: a point sent at the same moment as
    // another (of the same series) is refused rather than rebuilt, since building adopts (and may
    // rewrite) the upload's arrays.
    Volume base = cur;
    Volume v = VolumeLoader.replaceFrame(base, one, t);
    model.update(
        s -> {
          if (s.volume() != base) {
            throw new IllegalArgumentException(
                "time=" + t + " arrived while another upload changed the image; send it again");
          }
          List<ChannelParams> levels = relevel(s.render(), base, v);
          FigureState next = s.withVolumeData(v);
          return levels != null ? next.withRender(levels) : next;
        });
    return v;
  }
}
