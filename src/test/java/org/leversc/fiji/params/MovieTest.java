package org.leversc.fiji.params;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.leversc.fiji.math.Mat3;
import org.leversc.fiji.volume.SampleSpheroid;
import org.leversc.fiji.volume.VolumeLoader;

/** Keyframe interpolation and the movie's frames, timing and JSON. */
class MovieTest {

  private final FigureState base = FigureState.of(VolumeLoader.load(new SampleSpheroid(16, 16, 8)));

  private Keyframe key(double deg, double zoom, double dark, double seconds) {
    ViewParams v =
        base.view()
            .withWorldRot(Mat3.rotation(0, 1, 0, Math.toRadians(deg)).toColumnMajor4x4())
            .withZoom(zoom);
    List<ChannelParams> r =
        List.of(base.render().get(0).withLevels(dark, 0.5, 1), base.render().get(1));
    return new Keyframe(v, r, seconds);
  }

  private static double angleY(ViewParams v) {
    Mat3 r = v.rotation();
    return Math.toDegrees(Math.atan2(-r.get(2, 0), r.get(0, 0)));
  }

  @Test
  void framesInterpolateRotationBySlerpAndTheRestLinearly() {
    Movie m = new Movie(List.of(key(0, 0, 0, 2), key(90, 0.4, 0.2, 1), key(90, 0.4, 0.2, 1)), 10);
    assertEquals(31, m.frames(), "3 s at 10 fps, and the last keyframe");
    FigureState f5 = m.frame(base, 5); // 0.5 s: a quarter of the first transition
    assertEquals(22.5, angleY(f5.view()), 1e-9);
    assertEquals(0.1, f5.view().zoom(), 1e-12);
    assertEquals(0.05, f5.render().get(0).dark(), 1e-12);
    assertEquals(90, angleY(m.frame(base, 20).view()), 1e-9);
    assertEquals(
        m.keyframes().get(2).view(),
        m.frame(base, 30).view(),
        "the last frame is the last keyframe");
    assertEquals(m.keyframes().get(0).view(), m.frame(base, 0).view());
    assertThrows(IndexOutOfBoundsException.class, () -> m.frame(base, 31));
  }

  @Test
  void discreteFieldsSwitchAtTheNextKeyframe() {
    ViewParams a = base.view();
    ViewParams b = a.withClipMode(ClipMode.SLICE).withPlaneCenter(new double[] {0, 0, 0});
    assertEquals(ClipMode.OFF, Keyframe.interpolate(a, b, 0.99).clipMode());
    assertEquals(ClipMode.SLICE, Keyframe.interpolate(a, b, 1).clipMode());
    assertArrayEquals(
        new double[] {a.planeCenter()[0] / 2, a.planeCenter()[1] / 2, a.planeCenter()[2] / 2},
        Keyframe.interpolate(a, b, 0.5).planeCenter(),
        1e-12);
  }

  @Test
  void aTurntableTurnsOnceAboutTheScreensVerticalAxis() {
    Keyframe from = key(20, 0.1, 0, 1);
    Movie m = Movie.turntable(from, 6, 10);
    assertEquals(61, m.frames());
    assertEquals(20 + 90, angleY(m.frame(base, 15).view()), 1e-9);
    assertEquals(20 - 90, angleY(m.frame(base, 45).view()), 1e-9);
    assertArrayEquals(from.view().worldRot(), m.frame(base, 60).view().worldRot(), 1e-12);
  }

  @Test
  void jsonRoundTripsAndBadFieldsAreNamed() {
    Movie m = new Movie(List.of(key(0, 0, 0, 2), key(45, 0.3, 0.1, 1.5)), 24);
    Movie back = Movie.fromJson(ParamsJson.parse(new String(ParamsJson.bytes(m.toJson()))), base);
    assertEquals(m.fps(), back.fps());
    assertEquals(m.keyframes(), back.keyframes());
    var e =
        assertThrows(
            InvalidParameterException.class,
            () ->
                Movie.fromJson(
                    ParamsJson.parse("{\"fps\": 25, \"keyframes\": [{\"seconds\": -1}]}"), base));
    assertEquals("keyframes[0].seconds", e.field());
    var partial =
        Movie.fromJson(
            ParamsJson.parse(
                "{\"fps\": 5, \"keyframes\": [{\"seconds\": 1, \"viewParams\": {\"zoom\": 0.5}}]}"),
            base);
    assertEquals(0.5, partial.keyframes().get(0).view().zoom());
    assertEquals(
        base.render(),
        partial.keyframes().get(0).render(),
        "what a keyframe leaves out is the base's");
    assertThrows(InvalidParameterException.class, () -> new Movie(List.of(), 25));
    assertThrows(InvalidParameterException.class, () -> new Movie(m.keyframes(), 0));
  }
}
