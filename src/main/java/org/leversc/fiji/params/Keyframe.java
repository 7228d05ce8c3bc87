package org.leversc.fiji.params;

import java.util.ArrayList;
import java.util.List;
import org.leversc.fiji.math.Mat3;
import org.leversc.fiji.math.Quaternion;

/**
 * A movie keyframe (SPEC §7): view and render parameters, and how many seconds the movie takes to
 * go from it to the next keyframe (the last keyframe's duration is not used).
 */
public record Keyframe(ViewParams view, List<ChannelParams> render, double seconds) {

  /** The longest transition, in seconds. */
  public static final double MAX_SECONDS = 3600;

  public Keyframe {
    if (!(seconds > 0 && seconds <= MAX_SECONDS)) {
      throw new InvalidParameterException(
          "keyframe.seconds", "must be in (0, " + (int) MAX_SECONDS + "], got " + seconds);
    }
    render = List.copyOf(render);
  }

  /** The keyframe of a figure's current state. */
  public static Keyframe of(FigureState s, double seconds) {
    return new Keyframe(s.view(), s.render(), seconds);
  }

  public Keyframe withSeconds(double s) {
    return new Keyframe(view, render, s);
  }

  /**
   * The view part way from {@code a} (u = 0) to {@code b} (u = 1): rotation by quaternion slerp;
   * zoom, pan, plane centre, background and sample rate linearly; the discrete fields (clip mode,
   * time, render mode, level) are {@code a}'s until u = 1.
   */
  public static ViewParams interpolate(ViewParams a, ViewParams b, double u) {
    if (u <= 0) {
      return a;
    }
    if (u >= 1) {
      return b;
    }
    Mat3 r =
        Quaternion.slerp(Quaternion.of(a.rotation()), Quaternion.of(b.rotation()), u).toMatrix();
    double[] pan = lerp(a.pan(), b.pan(), u);
    return a.withWorldRot(r.toColumnMajor4x4())
        .withZoom(lerp(a.zoom(), b.zoom(), u))
        .withPan(pan[0], pan[1])
        .withPlaneCenter(lerp(a.planeCenter(), b.planeCenter(), u))
        .withBgColor(lerp(a.bgColor(), b.bgColor(), u))
        .withSampleRate(lerp(a.sampleRate(), b.sampleRate(), u));
  }

  /**
   * Channels part way from {@code a} to {@code b}: opacity, levels and colour linearly; visibility
   * is {@code a}'s until u = 1. Channels only one list has keep that list's values.
   */
  public static List<ChannelParams> interpolate(
      List<ChannelParams> a, List<ChannelParams> b, double u) {
    if (u <= 0) {
      return a;
    }
    if (u >= 1) {
      return b;
    }
    List<ChannelParams> out = new ArrayList<>();
    for (int c = 0; c < Math.max(a.size(), b.size()); c++) {
      if (c >= a.size() || c >= b.size()) {
        out.add(c < a.size() ? a.get(c) : b.get(c));
        continue;
      }
      ChannelParams p = a.get(c);
      ChannelParams q = b.get(c);
      double dark = lerp(p.dark(), q.dark(), u);
      double bright = Math.max(dark, lerp(p.bright(), q.bright(), u));
      out.add(
          p.withAlpha(lerp(p.alpha(), q.alpha(), u))
              .withLevels(dark, lerp(p.medium(), q.medium(), u), bright)
              .withColor(lerp(p.color(), q.color(), u)));
    }
    return out;
  }

  static double lerp(double a, double b, double u) {
    return a + (b - a) * u;
  }

  static double[] lerp(double[] a, double[] b, double u) {
    double[] r = new double[a.length];
    for (int i = 0; i < a.length; i++) {
      r[i] = lerp(a[i], b[i], u);
    }
    return r;
  }
}
