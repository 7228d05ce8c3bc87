package org.leversc.fiji.params;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.util.ArrayList;
import java.util.List;
import org.leversc.fiji.math.Mat3;

/**
 * A keyframe movie (SPEC §7) at a frame rate: frame k shows the time k / fps along the keyframes'
 * transitions, interpolated by {@link Keyframe#interpolate}. Pure: the window previews it, the
 * recorder renders it, and its JSON ({@link #toJson}) is what scripts load.
 *
 * <p>JSON: {@code {"fps": 25, "keyframes": [{"seconds": 2, "viewParams": {…}, "renderParams": […]},
 * …]}}, the parameters as the API reads and writes them.
 */
public record Movie(List<Keyframe> keyframes, double fps) {

  public static final double MAX_FPS = 120;

  /** The most frames a movie may have (an hour at 30 fps). */
  public static final int MAX_FRAMES = 108_000;

  public Movie {
    keyframes = List.copyOf(keyframes);
    if (keyframes.isEmpty()) {
      throw new InvalidParameterException("keyframes", "a movie needs at least one keyframe");
    }
    if (!(fps > 0 && fps <= MAX_FPS)) {
      throw new InvalidParameterException(
          "fps", "must be in (0, " + (int) MAX_FPS + "], got " + fps);
    }
    long n = Math.round(seconds(keyframes) * fps) + 1;
    if (n > MAX_FRAMES) {
      throw new InvalidParameterException(
          "keyframes", n + " frames at " + fps + " fps is more than " + MAX_FRAMES);
    }
  }

  private static double seconds(List<Keyframe> k) {
    double s = 0;
    for (int i = 0; i + 1 < k.size(); i++) {
      s += k.get(i).seconds();
    }
    return s;
  }

  /** The movie's length: every transition but the last keyframe's. */
  public double seconds() {
    return seconds(keyframes);
  }

  /** Frames: one per 1/fps of the length, and the last keyframe. */
  public int frames() {
    return (int) Math.round(seconds() * fps) + 1;
  }

  /** The state of frame {@code k} (0 … frames − 1): {@code base} with the interpolated params. */
  public FigureState frame(FigureState base, int k) {
    if (k < 0 || k >= frames()) {
      throw new IndexOutOfBoundsException("frame " + k + " of " + frames());
    }
    int last = frames() - 1;
    double t = k == last ? seconds() : k / fps;
    int i = 0;
    while (i + 1 < keyframes.size() - 1 && t >= keyframes.get(i).seconds()) {
      t -= keyframes.get(i).seconds();
      i++;
    }
    Keyframe a = keyframes.get(i);
    if (keyframes.size() == 1) {
      return apply(base, a.view(), a.render());
    }
    Keyframe b = keyframes.get(i + 1);
    double u = k == last ? 1 : Math.min(1, t / a.seconds());
    return apply(
        base,
        Keyframe.interpolate(a.view(), b.view(), u),
        Keyframe.interpolate(a.render(), b.render(), u));
  }

  private static FigureState apply(FigureState base, ViewParams v, List<ChannelParams> r) {
    FigureState s = base.withView(v);
    return r.size() == s.channels() ? s.withRender(r) : s; // keyframes of another image: view only
  }

  /**
   * A full turn about the screen's vertical axis from {@code from}, in {@code seconds}: three
   * keyframes 120° apart and the start again (slerp takes the short way, so a single 360° step
   * would not turn at all).
   */
  public static Movie turntable(Keyframe from, double seconds, double fps) {
    List<Keyframe> k = new ArrayList<>();
    for (int i = 0; i <= 3; i++) {
      Mat3 turn = Mat3.rotation(0, 1, 0, Math.toRadians(120 * i));
      ViewParams v =
          i == 3
              ? from.view()
              : from.view().withWorldRot(turn.times(from.view().rotation()).toColumnMajor4x4());
      k.add(new Keyframe(v, from.render(), seconds / 3));
    }
    return new Movie(k, fps);
  }

  public ObjectNode toJson() {
    ObjectNode o = ParamsJson.object();
    o.put("fps", fps);
    ArrayNode a = o.putArray("keyframes");
    for (Keyframe k : keyframes) {
      ObjectNode n = a.addObject();
      n.put("seconds", k.seconds());
      n.set("viewParams", ParamsJson.toJson(k.view()));
      n.set("renderParams", ParamsJson.toJson(k.render()));
    }
    return o;
  }

  /**
   * Reads a movie's JSON; parameters a keyframe leaves out are {@code base}'s (as a partial POST
   * keeps them).
   *
   * @throws InvalidParameterException naming the field that is wrong
   */
  public static Movie fromJson(JsonNode node, FigureState base) {
    if (node == null || !node.isObject()) {
      throw new InvalidParameterException("movie", "must be a JSON object");
    }
    JsonNode fps = node.get("fps");
    if (fps == null || !fps.isNumber()) {
      throw new InvalidParameterException("fps", "must be a number");
    }
    JsonNode list = node.get("keyframes");
    if (list == null || !list.isArray()) {
      throw new InvalidParameterException("keyframes", "must be a list");
    }
    List<Keyframe> k = new ArrayList<>();
    for (int i = 0; i < list.size(); i++) {
      JsonNode n = list.get(i);
      String where = "keyframes[" + i + "]";
      if (!n.isObject()) {
        throw new InvalidParameterException(where, "must be an object");
      }
      JsonNode s = n.get("seconds");
      if (s == null || !s.isNumber()) {
        throw new InvalidParameterException(where + ".seconds", "must be a number");
      }
      ViewParams v =
          n.has("viewParams")
              ? ParamsJson.mergeView(base.view(), n.get("viewParams"))
              : base.view();
      List<ChannelParams> r =
          n.has("renderParams")
              ? ParamsJson.mergeRender(base.render(), n.get("renderParams"))
              : base.render();
      try {
        k.add(new Keyframe(v, r, s.asDouble()));
      } catch (InvalidParameterException e) {
        throw new InvalidParameterException(where + ".seconds", e.getMessage());
      }
    }
    return new Movie(k, fps.asDouble());
  }
}
