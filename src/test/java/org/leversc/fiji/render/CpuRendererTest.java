package org.leversc.fiji.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.Test;
import org.leversc.fiji.math.Camera;
import org.leversc.fiji.math.Mat3;
import org.leversc.fiji.math.Pick;
import org.leversc.fiji.math.SamplingPlane;
import org.leversc.fiji.math.Vec3;
import org.leversc.fiji.math.VolumeGeometry;
import org.leversc.fiji.params.ChannelParams;
import org.leversc.fiji.params.ClipMode;
import org.leversc.fiji.params.FigureState;
import org.leversc.fiji.params.RenderMode;
import org.leversc.fiji.params.ViewParams;
import org.leversc.fiji.volume.Volume;

class CpuRendererTest {

  private static final CpuRenderer CPU = new CpuRenderer(2);

  @AfterAll
  static void close() {
    CPU.close();
  }

  private static Scene whiteScene(Volume v, double alpha, int size) {
    FigureState m = FigureState.of(v);
    ChannelParams c = new ChannelParams(alpha, 0, 0.5, 1, new double[] {1, 1, 1}, true);
    return new Scene(v, m.view(), List.of(c), false, size, size);
  }

  /** Samples on the centre ray of an odd frame: it runs along +z through the box. */
  private static int centreSamples(Volume v, double sampleRate) {
    VolumeGeometry g = v.geometry();
    double step = g.finestSpacingWorld() / sampleRate;
    return (int) Math.floor(2 * g.halfExtent(2) / step + 0.5);
  }

  @Test
  void aUniformVolumeCompositesToOneMinusTransmittanceToTheN() {
    Volume v = TestScenes.uniform(10, 10, 10, 200, new double[] {1, 1, 1});
    double as = 0.05 * 200 / 255.0;
    int n = centreSamples(v, 1);
    assertEquals(10, n);
    Frame f = CPU.render(whiteScene(v, 0.05, 33));
    long expected = Math.round(255 * (1 - Math.pow(1 - as, n)));
    assertEquals(expected, f.component(16, 16, 0));
    assertEquals(expected, f.component(16, 16, 2));
  }

  @Test
  void anisotropicVoxelsStepByTheFinestSpacing() {
    Volume v = TestScenes.uniform(8, 8, 4, 255, new double[] {1, 1, 3});
    int n = centreSamples(v, 1); // depth 12 physical units over steps of 1
    assertEquals(12, n);
    Frame f = CPU.render(whiteScene(v, 0.03, 21));
    assertEquals(Math.round(255 * (1 - Math.pow(0.97, 12))), f.component(10, 10, 1));
  }

  @Test
  void sampleRateCorrectsOpacitySoTheResultBarelyChanges() {
    Volume v = TestScenes.uniform(10, 10, 10, 255, new double[] {1, 1, 1});
    Scene s = whiteScene(v, 0.1, 33);
    Frame f1 = CPU.render(s);
    Scene s3 = s.withView(s.view().withSampleRate(3));
    Frame f3 = CPU.render(s3);
    int n3 = centreSamples(v, 3);
    assertEquals(30, n3);
    double a3 = 1 - Math.pow(1 - 0.1, 1 / 3.0);
    assertEquals(Math.round(255 * (1 - Math.pow(1 - a3, n3))), f3.component(16, 16, 0));
    assertEquals(f1.component(16, 16, 0), f3.component(16, 16, 0), 1);
  }

  @Test
  void raysStopOnceNinetyNinePercentOpaque() {
    // Two channels: the first is opaque enough to stop the ray early; colour stays its own.
    Volume v = TestScenes.uniform(10, 10, 10, 255, new double[] {1, 1, 1});
    Scene s =
        whiteScene(v, 0.7, 33)
            .withChannels(List.of(new ChannelParams(0.7, 0, 0.5, 1, new double[] {1, 0, 0}, true)));
    Frame f = CPU.render(s);
    // A after k samples: 1 − 0.3^k; ≥ 0.99 from k = 4: C = A = 1 − 0.3^4.
    assertEquals(Math.round(255 * (1 - Math.pow(0.3, 4))), f.component(16, 16, 0));
    s = s.withView(s.view().withBgColor(new double[] {0, 0, 1}));
    f = CPU.render(s);
    assertEquals(Math.round(255 * Math.pow(0.3, 4)), f.component(16, 16, 2));
  }

  @Test
  void raysThatMissShowTheBackground() {
    Volume v = TestScenes.uniform(10, 10, 10, 255, new double[] {1, 1, 1});
    Scene s = whiteScene(v, 1, 33);
    s = s.withView(s.view().withBgColor(new double[] {0.2, 0.4, 0.6}));
    Frame f = CPU.render(s);
    assertEquals(0x336699, f.pixel(0, 0));
  }

  @Test
  void behindPlaneOnlyCountsSamplesBeyondThePlane() {
    Volume v = TestScenes.uniform(10, 10, 10, 255, new double[] {1, 1, 1});
    Scene s = whiteScene(v, 0.05, 33);
    ViewParams view =
        s.view().withClipMode(ClipMode.BEHIND_PLANE).withPlaneCenter(new double[] {4.5, 4.5, 6.5});
    Frame f = CPU.render(s.withView(view));
    // Plane at voxel z = 6.5: world z = (6.5 + 0.5 - 5) · 0.2 = 0.4; samples at world z
    // −1 + (k + 0.5)·0.2 ≥ 0.4 are k = 7, 8, 9.
    assertEquals(Math.round(255 * (1 - Math.pow(0.95, 3))), f.component(16, 16, 0));
  }

  @Test
  void hiddenChannelsContributeNothing() {
    Volume two = TestScenes.blobs(2, 8);
    Scene s = TestScenes.scene(two, 24, 20);
    Scene hidden =
        s.withChannels(List.of(s.channels().get(0), s.channels().get(1).withVisible(false)));
    Scene transparent =
        s.withChannels(List.of(s.channels().get(0), s.channels().get(1).withAlpha(0)));
    Frame a = CPU.render(hidden);
    Frame b = CPU.render(transparent);
    assertEquals(0, a.difference(b)[2]);
    assertTrue(a.difference(CPU.render(s))[2] > 0);
  }

  @Test
  void sliceModeShowsTheInterpolatedValueAtThePickedPoint() {
    Volume v = TestScenes.ramps();
    FigureState m = FigureState.of(v);
    List<ChannelParams> ch = new java.util.ArrayList<>();
    for (ChannelParams c : m.render()) {
      ch.add(c.withLevels(0, 0.5, 1).withAlpha(1)); // linear, opaque, pure R, G, B
    }
    ViewParams view =
        TestScenes.rotated(m.view(), 0.3, 1, 0.2, 35)
            .withClipMode(ClipMode.SLICE)
            .withZoom(0.2)
            .withPlaneCenter(new double[] {20, 9, 7});
    Scene s = new Scene(v, view, ch, false, 64, 48);
    Frame f = CPU.render(s);
    Camera cam = new Camera(v.sourceGeometry(), view.rotation(), view.zoom(), 0, 0, 64, 48);
    SamplingPlane plane = new SamplingPlane(cam, v.sourceGeometry(), Vec3.of(view.planeCenter()));
    int checked = 0;
    for (int j = 0; j < 48; j++) {
      for (int i = 0; i < 64; i++) {
        Pick p = Pick.at(cam, plane, v.sourceGeometry(), i + 0.5, j + 0.5);
        Vec3 q = p.position();
        boolean interior =
            q.x() > 0 && q.x() < 51 && q.y() > 0 && q.y() < 17 && q.z() > 0 && q.z() < 15;
        if (!interior) {
          continue;
        }
        assertEquals(5 * q.x(), f.component(i, j, 0), 0.5 + 1e-9, "x at " + i + "," + j);
        assertEquals(15 * q.y(), f.component(i, j, 1), 0.5 + 1e-9, "y at " + i + "," + j);
        assertEquals(17 * q.z(), f.component(i, j, 2), 0.5 + 1e-9, "z at " + i + "," + j);
        checked++;
      }
    }
    assertTrue(checked > 300, "checked " + checked);
  }

  @Test
  void thePlaneGridIsDrawnInYellowOnlyInsideTheVolume() {
    Volume v = TestScenes.uniform(10, 10, 10, 0, new double[] {1, 1, 1});
    Scene s = whiteScene(v, 1, 65).withPlaneGrid(true);
    Frame f = CPU.render(s);
    // The centre pixel sees the plane centre, where two lines cross.
    assertEquals(Math.round(255 * 0.6), f.component(32, 32, 0));
    assertEquals(Math.round(255 * 0.6), f.component(32, 32, 1));
    assertEquals(0, f.component(32, 32, 2));
    assertEquals(0, f.pixel(0, 0));
    assertTrue(f.countDifferentFrom(0) > 100);
    Frame noGrid = CPU.render(s.withPlaneGrid(false));
    assertEquals(0, noGrid.countDifferentFrom(0));
  }

  @Test
  void theStackFacesTheViewerLikeImageJ() {
    // Only voxel column x = 0 is bright: with identity it must appear on the left.
    byte[] b = new byte[8 * 8 * 8];
    for (int i = 0; i < b.length; i += 8) {
      b[i] = (byte) 255;
    }
    Volume v =
        org.leversc.fiji.volume.VolumeLoader.load(
            org.leversc.fiji.volume.RawUint8Source.ofChannels(
                new int[] {8, 8, 8}, new double[] {1, 1, 1}, List.of("c"), List.of(b)));
    Frame f = CPU.render(whiteScene(v, 0.5, 41));
    int left = 0;
    int right = 0;
    for (int j = 0; j < 41; j++) {
      left += f.component(12, j, 0);
      right += f.component(28, j, 0);
    }
    assertTrue(left > 10 * Math.max(1, right), "left " + left + " right " + right);
    Scene turned = whiteScene(v, 0.5, 41);
    turned =
        turned.withView(
            turned.view().withWorldRot(Mat3.rotation(0, 1, 0, Math.PI).toColumnMajor4x4()));
    Frame g = CPU.render(turned);
    int leftTurned = 0;
    for (int j = 0; j < 41; j++) {
      leftTurned += g.component(12, j, 0);
    }
    assertTrue(leftTurned < left / 10, "rotated 180° about y it moves right");
  }

  private static Scene mip(Scene s) {
    return s.withView(s.view().withRenderMode(RenderMode.MIP));
  }

  @Test
  void aUniformVolumeProjectsToOneSampleWhateverTheRayLength() {
    // MIP keeps the largest transfer-function output: alpha·i(v) wherever a ray meets the box,
    // with no opacity accumulated along it and none corrected for sampleRate.
    Volume v = TestScenes.uniform(10, 10, 10, 200, new double[] {1, 1, 1});
    long expected = Math.round(255 * 0.05 * 200 / 255.0);
    for (double rate : new double[] {1, 2.5}) {
      Scene s = mip(whiteScene(v, 0.05, 33));
      Frame f = CPU.render(s.withView(s.view().withSampleRate(rate)));
      assertEquals(expected, f.component(16, 16, 0), "centre, sampleRate " + rate);
      // A ray near the silhouette crosses far less of the volume, and looks the same.
      int edge = 0;
      while (f.component(edge, 16, 0) == 0) {
        edge++;
      }
      assertEquals(expected, f.component(edge, 16, 0), "edge, sampleRate " + rate);
    }
    // Compositing the same volume accumulates: the test tells the two modes apart.
    assertTrue(CPU.render(whiteScene(v, 0.05, 33)).component(16, 16, 0) > 3 * expected);
  }

  @Test
  void projectionCombinesEachChannelsMaximumAsSpecified() {
    // Channel 0 is bright in the near half (z < 5), channel 1 in the far half: each keeps its own
    // maximum along the centre ray, then C = Σ colour·alpha·m_c and A = 1 − Π(1 − alpha·m_c).
    int n = 10;
    byte[] a = new byte[n * n * n];
    byte[] b = new byte[n * n * n];
    for (int i = 0; i < a.length; i++) {
      boolean near = i / (n * n) < 5;
      a[i] = (byte) (near ? 240 : 30);
      b[i] = (byte) (near ? 20 : 160);
    }
    Volume v =
        org.leversc.fiji.volume.VolumeLoader.load(
            org.leversc.fiji.volume.RawUint8Source.ofChannels(
                new int[] {n, n, n}, new double[] {1, 1, 1}, List.of("a", "b"), List.of(a, b)));
    FigureState m = FigureState.of(v);
    List<ChannelParams> ch =
        List.of(
            new ChannelParams(0.5, 0, 0.5, 1, new double[] {1, 0, 0}, true),
            new ChannelParams(0.8, 0, 0.5, 1, new double[] {0.5, 1, 0}, true));
    Scene s = new Scene(v, m.view().withRenderMode(RenderMode.MIP), ch, false, 33, 33);
    s = s.withView(s.view().withBgColor(new double[] {0, 0, 1}));
    Frame f = CPU.render(s);
    double m0 = 0.5 * 240 / 255.0;
    double m1 = 0.8 * 160 / 255.0;
    double alpha = 1 - (1 - m0) * (1 - m1);
    assertEquals(Math.round(255 * Math.min(1, m0 + 0.5 * m1)), f.component(16, 16, 0));
    assertEquals(Math.round(255 * m1), f.component(16, 16, 1));
    assertEquals(Math.round(255 * (1 - alpha)), f.component(16, 16, 2));
    // Seen from behind, compositing would change (the near half now lies behind); MIP does not.
    Scene back = s.withView(TestScenes.rotated(s.view(), 0, 1, 0, 180));
    assertEquals(f.pixel(16, 16), CPU.render(back).pixel(16, 16));
    Scene composite = s.withView(s.view().withRenderMode(RenderMode.COMPOSITE));
    assertTrue(
        CPU.render(composite).pixel(16, 16)
            != CPU.render(composite.withView(TestScenes.rotated(composite.view(), 0, 1, 0, 180)))
                .pixel(16, 16));
  }

  @Test
  void projectionTakesOnlyTheSamplesTheClipModeKeeps() {
    // Bright near half, dim far half. Behind-plane clip at the middle leaves only the dim part;
    // slice mode the one sample on the plane, as in compositing.
    int n = 10;
    byte[] a = new byte[n * n * n];
    for (int i = 0; i < a.length; i++) {
      a[i] = (byte) (i / (n * n) < 5 ? 250 : 100);
    }
    Volume v =
        org.leversc.fiji.volume.VolumeLoader.load(
            org.leversc.fiji.volume.RawUint8Source.ofChannels(
                new int[] {n, n, n}, new double[] {1, 1, 1}, List.of("a"), List.of(a)));
    Scene s = mip(whiteScene(v, 1, 33));
    assertEquals(250, CPU.render(s).component(16, 16, 0));
    Scene behind =
        s.withView(
            s.view()
                .withClipMode(ClipMode.BEHIND_PLANE)
                .withPlaneCenter(new double[] {4.5, 4.5, 6}));
    assertEquals(100, CPU.render(behind).component(16, 16, 0));
    Scene slice = behind.withView(behind.view().withClipMode(ClipMode.SLICE));
    Scene sliceComposite = slice.withView(slice.view().withRenderMode(RenderMode.COMPOSITE));
    assertEquals(100, CPU.render(slice).component(16, 16, 0));
    assertTrue(
        java.util.Arrays.equals(CPU.render(slice).rgb(), CPU.render(sliceComposite).rgb()),
        "slice mode: the one sample, either way");
  }

  @Test
  void aFrameStopsBetweenRowsWhenItsControlSaysSoAndIsTheSameWhereItDoesNot() {
    Scene s = TestScenes.scene(TestScenes.spheroid(8), 40, 30);
    java.util.concurrent.atomic.AtomicInteger asked =
        new java.util.concurrent.atomic.AtomicInteger();
    Frame whole = CPU.render(s, done -> asked.incrementAndGet() < 0);
    assertEquals(30, asked.get(), "asked once before each row");
    assertTrue(java.util.Arrays.equals(CPU.render(s).rgb(), whole.rgb()), "the same pixels");
    java.util.concurrent.atomic.AtomicInteger drawn =
        new java.util.concurrent.atomic.AtomicInteger();
    RenderCancelledException e =
        org.junit.jupiter.api.Assertions.assertThrows(
            RenderCancelledException.class,
            () -> CPU.render(s, done -> drawn.incrementAndGet() > 5));
    assertTrue(e.done() < 0.5, "stopped early on: " + e.getMessage());
    assertTrue(drawn.get() <= 5 + 2, "no row starts once it said stop (2 threads): " + drawn);
  }
}
