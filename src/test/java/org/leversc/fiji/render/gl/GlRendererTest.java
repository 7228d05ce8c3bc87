package org.leversc.fiji.render.gl;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.jogamp.opengl.GL2ES2;
import java.util.List;
import java.util.stream.IntStream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;
import org.leversc.fiji.params.ChannelParams;
import org.leversc.fiji.params.ClipMode;
import org.leversc.fiji.params.RenderMode;
import org.leversc.fiji.render.Frame;
import org.leversc.fiji.render.RenderLimits;
import org.leversc.fiji.render.Scene;
import org.leversc.fiji.render.TestScenes;
import org.leversc.fiji.volume.LoadOptions;
import org.leversc.fiji.volume.SampleSpheroid;
import org.leversc.fiji.volume.Volume;
import org.leversc.fiji.volume.VolumeLoader;

class GlRendererTest extends GlTestBase {

  @Test
  void theToleranceCatchesSmallParameterErrors() {
    Scene s = TestScenes.scene(TestScenes.spheroid(8), 80, 64);
    s = s.withView(TestScenes.rotated(s.view(), 0, 1, 0, 20));
    Frame out = gl.render(s);
    assertTrue(within(out, cpu.render(s)));
    ChannelParams c0 = s.channels().get(0);
    List<Scene> wrong =
        List.of(
            s.withView(TestScenes.rotated(s.view(), 0, 1, 0, 23)),
            s.withView(s.view().withZoom(0.03)),
            s.withView(s.view().withPan(0.02, 0)),
            s.withChannels(List.of(c0.withAlpha(c0.alpha() * 1.5), s.channels().get(1))),
            s.withChannels(
                List.of(
                    c0.withLevels(c0.dark(), c0.medium() + 0.1, c0.bright()),
                    s.channels().get(1))));
    for (int i = 0; i < wrong.size(); i++) {
      Frame ref = cpu.render(wrong.get(i));
      double[] d = out.difference(ref);
      System.out.printf("perturbation %d: mean %.3f p99 %.0f%n", i, d[0], d[1]);
      assertTrue(
          !within(out, ref),
          "perturbation " + i + " must fail the tolerance: mean " + d[0] + " p99 " + d[1]);
    }
  }

  static IntStream channelCounts() {
    return IntStream.rangeClosed(1, 16);
  }

  /**
   * One case per channel count: each compiles its own four programs (with and without skipping,
   * compositing and projecting), which with a cold shader cache takes seconds each on Mesa, so
   * every case stays well inside the timeout whether the cache is warm or not.
   */
  @ParameterizedTest(name = "{0} channels")
  @MethodSource("channelCounts")
  void everyChannelCountsProgramMatchesTheReferenceWithAndWithoutSkipping(int n) {
    // The raycaster compiles one program per channel count and skipping setting; skipping is
    // forced on here, where it would not pay.
    gl.setSkipMaxOccupied(1);
    try {
      Scene s = TestScenes.scene(TestScenes.blobs(n, 8), 24, 20);
      s = s.withView(TestScenes.rotated(s.view(), 1, 1, 0, 30));
      gl.setEmptySpaceSkipping(true);
      Frame with = gl.render(s);
      gl.setEmptySpaceSkipping(false);
      Frame without = gl.render(s);
      assertEquals(0, with.difference(without)[2], n + " channels: skipping changed the frame");
      assertTrue(within(with, cpu.render(s)), n + " channels against the CPU reference");
      Scene p = s.withView(s.view().withRenderMode(RenderMode.MIP));
      gl.setEmptySpaceSkipping(true);
      Frame projected = gl.render(p);
      gl.setEmptySpaceSkipping(false);
      assertEquals(0, projected.difference(gl.render(p))[2], n + " channels, MIP: skipping");
      assertTrue(within(projected, cpu.render(p)), n + " channels, MIP, against the reference");
    } finally {
      gl.setEmptySpaceSkipping(true);
      gl.setSkipMaxOccupied(GlRaycaster.SKIP_MAX_OCCUPIED);
    }
  }

  /** Three small blobs in a large, otherwise empty volume. */
  static Volume sparse() {
    int n = 96;
    int nz = 48;
    byte[] a = new byte[n * n * nz];
    byte[] b = new byte[n * n * nz];
    int[][] centres = {{20, 30, 10}, {70, 60, 30}, {50, 20, 40}};
    for (int z = 0; z < nz; z++) {
      for (int y = 0; y < n; y++) {
        for (int x = 0; x < n; x++) {
          for (int k = 0; k < centres.length; k++) {
            int[] c = centres[k];
            double r2 = Math.pow(x - c[0], 2) + Math.pow(y - c[1], 2) + Math.pow(2 * (z - c[2]), 2);
            int v = (int) Math.max(0, 255 * Math.exp(-r2 / 30) - 10);
            byte[] dst = k == 1 ? b : a;
            int i = x + n * (y + n * z);
            dst[i] = (byte) Math.max(dst[i] & 0xff, v);
          }
        }
      }
    }
    return VolumeLoader.load(
        org.leversc.fiji.volume.RawUint8Source.ofChannels(
            new int[] {n, n, nz}, new double[] {1, 1, 2}, List.of("a", "b"), List.of(a, b)));
  }

  @Test
  void emptySpaceSkippingChangesNothingButTheTime() {
    Scene base = TestScenes.scene(sparse(), 96, 80);
    List<Scene> scenes =
        List.of(
            base,
            base.withView(TestScenes.rotated(base.view(), 1, 1, 0, 40)),
            base.withView(TestScenes.rotated(base.view(), 0, 1, 0.3, 75).withZoom(0.5)),
            base.withView(
                    base.view()
                        .withClipMode(ClipMode.BEHIND_PLANE)
                        .withPlaneCenter(new double[] {48, 48, 20}))
                .withPlaneGrid(true),
            base.withView(base.view().withSampleRate(2.5).withPan(0.1, 0)),
            base.withView(TestScenes.rotated(base.view(), 1, 0, 0, 20).withZoom(0.85)),
            base.withChannels(
                List.of(
                    base.channels().get(0).withLevels(0.4, 0.5, 0.9).withAlpha(0.6),
                    base.channels().get(1).withVisible(false))),
            // One colour twice, opaque: the general shading form (C_s clamped), and a transfer
            // function past the monotone range.
            base.withChannels(
                    List.of(
                        base.channels().get(0).withColor(new double[] {1, 1, 1}).withAlpha(0.9),
                        base.channels()
                            .get(1)
                            .withColor(new double[] {1, 1, 1})
                            .withLevels(0.05, 0.9, 0.8)
                            .withAlpha(0.9)))
                .withView(base.view().withSampleRate(1.4)),
            // Linear transfer functions.
            base.withChannels(
                base.channels().stream().map(p -> p.withLevels(0.05, 0.5, 0.8)).toList()),
            // A label channel (its values as ids: a brick of id 0 only is empty) and a map.
            base.withChannels(
                    List.of(
                        base.channels()
                            .get(0)
                            .withLut(org.leversc.fiji.math.ColorMap.named("magma"))
                            .withAlpha(0.4),
                        base.channels().get(1).withLabels(true).withAlpha(0.7)))
                .withView(TestScenes.rotated(base.view(), 1, 0.5, 0, 30)),
            TestScenes.labelScene(16, 96, 80)
                .withView(
                    TestScenes.rotated(base.view(), 0, 1, 0, 20)
                        .withPlaneCenter(new double[] {20, 16, 9})));
    List<Scene> all = new java.util.ArrayList<>(scenes);
    for (Scene s : scenes) {
      all.add(s.withView(s.view().withRenderMode(RenderMode.MIP)));
    }
    scenes = all;
    gl.setSkipMaxOccupied(1); // whatever the share of occupied bricks
    try {
      for (int i = 0; i < scenes.size(); i++) {
        gl.setEmptySpaceSkipping(false);
        Frame full = gl.render(scenes.get(i));
        gl.setEmptySpaceSkipping(true);
        Frame skipped = gl.render(scenes.get(i));
        assertEquals(0, skipped.difference(full)[2], "scene " + i + ": identical pixels");
        assertTrue(full.countDifferentFrom(full.pixel(0, 0)) > 20, "scene " + i + " shows blobs");
      }
    } finally {
      gl.setSkipMaxOccupied(GlRaycaster.SKIP_MAX_OCCUPIED);
    }
  }

  @Test
  void texturesFilledInSeveralSlabsMatchTheReference() {
    // Over 16 MB a texture is filled slab by slab from the volume's arrays (offsets into the
    // wrapped array): a tall volume whose upper part differs from its lower, viewed from the side.
    int nx = 128;
    int ny = 128;
    int nz = 300;
    org.leversc.fiji.volume.VoxelSource tall =
        TestScenes.function(
            nx,
            ny,
            nz,
            5,
            1,
            new double[] {1, 1, 1},
            (t, c, x, y, z) -> {
              double r = Math.hypot(x - 64, y - 64) / 64;
              return z > 260 + 5 * c ? 1 - r : (z % 40 < 8 + c ? r : 0);
            });
    for (int bits : new int[] {8, 16}) {
      Volume v = VolumeLoader.load(tall, LoadOptions.DEFAULT.withBitDepth(bits));
      Scene s = TestScenes.scene(v, 24, 48);
      s = s.withView(TestScenes.rotated(s.view(), 1, 0, 0, 90));
      Frame g = gl.render(s);
      Frame ref = cpu.render(s);
      double[] d = g.difference(ref);
      assertTrue(within(g, ref), bits + "-bit: mean " + d[0] + " p99 " + d[1]);
      int shown = ref.countDifferentFrom(ref.pixel(0, 0));
      assertTrue(shown > 150, bits + "-bit: the volume covers " + shown + " pixels");
    }
  }

  @Test
  void reportsItsLimitsAndRenderer() {
    RenderLimits lim = gl.limits();
    assertTrue(lim.maxTextureSize() >= 256, "3-D texture limit " + lim.maxTextureSize());
    assertTrue(lim.maxFrameSize() >= 1024);
    assertTrue(gl.description().startsWith("gl: "), gl.description());
  }

  @Test
  void refusesFramesBeyondTheLimitAndVolumesThatWereNotFitted() {
    Scene s = TestScenes.scene(TestScenes.blobs(1, 8), 8, 8);
    int tooWide = gl.limits().maxFrameSize() + 1;
    var e = assertThrows(IllegalArgumentException.class, () -> gl.render(s.withSize(tooWide, 4)));
    assertTrue(e.getMessage().contains("exceeds"), e.getMessage());
    // The renderer keeps working after a refusal.
    assertEquals(8, gl.render(s).width());
  }

  @Test
  void aVolumeLoadedWithTheRendererLimitsIsDownsampledAndStillRenders() {
    // Pretend the GPU holds 16³ textures of 8 KiB: the loader fits the sample into that.
    Volume v =
        VolumeLoader.load(
            new SampleSpheroid(48, 48, 24), LoadOptions.DEFAULT.withLimits(16, 8 << 10));
    assertTrue(v.isDownsampled());
    assertTrue(v.bytesPerFrame() <= 8 << 10);
    Scene s = TestScenes.scene(v, 48, 40);
    assertTrue(within(gl.render(s), cpu.render(s)));
  }

  @Test
  void switchingVolumesAndTimePointsReplacesTheTextures() {
    Scene a = TestScenes.scene(TestScenes.blobs(3, 8), 48, 40);
    Scene b = TestScenes.scene(TestScenes.spheroid(16), 48, 40);
    for (Scene s : List.of(a, b, a.withView(a.view().withTime(1)), a)) {
      assertTrue(within(gl.render(s), cpu.render(s)));
    }
  }

  @Test
  void frameSizesCanChangeBetweenCalls() {
    Scene s = TestScenes.scene(TestScenes.blobs(2, 8), 8, 8);
    for (int[] wh : new int[][] {{17, 9}, {64, 64}, {3, 50}, {17, 9}}) {
      Scene sized = s.withSize(wh[0], wh[1]);
      Frame f = gl.render(sized);
      assertEquals(wh[0], f.width());
      assertEquals(wh[1], f.height());
      assertTrue(within(f, cpu.render(sized)));
    }
  }

  @Test
  void shaderErrorsThrowWithFileLineAndLog() {
    GlRenderer r = GlTestSupport.open();
    try {
      ShaderException e =
          assertThrows(
              ShaderException.class,
              () -> r.compileShader(GL2ES2.GL_FRAGMENT_SHADER, "shaders/test/broken.frag"));
      assertTrue(e.getMessage().contains("shaders/test/broken.frag:5"), e.getMessage());
      assertTrue(e.getMessage().contains("undeclaredVariable"), e.getMessage());
    } finally {
      r.close();
    }
  }

  @Test
  void aClosedRendererRefusesToRender() {
    GlRenderer r = GlTestSupport.open();
    Scene s = TestScenes.scene(TestScenes.blobs(1, 8), 8, 8);
    r.render(s);
    r.close();
    r.close(); // idempotent
    assertThrows(IllegalStateException.class, () -> r.render(s));
  }
}
