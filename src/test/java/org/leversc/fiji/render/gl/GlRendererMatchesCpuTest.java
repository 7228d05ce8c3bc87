package org.leversc.fiji.render.gl;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.function.Supplier;
import java.util.stream.Stream;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;
import org.leversc.fiji.math.ColorMap;
import org.leversc.fiji.params.ChannelParams;
import org.leversc.fiji.params.ClipMode;
import org.leversc.fiji.params.RenderMode;
import org.leversc.fiji.render.Frame;
import org.leversc.fiji.render.RaySetup;
import org.leversc.fiji.render.Scene;
import org.leversc.fiji.render.ShadingForm;
import org.leversc.fiji.render.TestScenes;
import org.leversc.fiji.volume.LoadOptions;
import org.leversc.fiji.volume.Volume;
import org.leversc.fiji.volume.VolumeLoader;

/**
 * The GL raycaster against the CPU reference on the same parameters, pixel by pixel.
 *
 * <p>Tolerance, per colour component in 8-bit levels: mean absolute difference ≤ {@value
 * #MEAN_LEVELS}, 99th percentile ≤ {@value #P99_LEVELS}. The GL differs from the reference by
 * float32 arithmetic and the texture unit's fixed-point filter weights; a wrong formula shifts
 * whole regions and fails both bounds by far (see the sensitivity test).
 */
class GlRendererMatchesCpuTest extends GlTestBase {

  static final double MEAN_LEVELS = 0.35;
  static final double P99_LEVELS = 1;

  private static Arguments c(String name, Supplier<Scene> scene) {
    return Arguments.of(name, scene);
  }

  static Stream<Arguments> scenes() {
    return Stream.of(baseScenes(), colorMapScenes(), labelScenes()).flatMap(x -> x);
  }

  /** One scene per colour map (SPEC §4), each beside a solid channel, and gammas other than 1. */
  static Stream<Arguments> colorMapScenes() {
    List<Arguments> out = new java.util.ArrayList<>();
    int k = 0;
    for (String name : ColorMap.names()) {
      if (name.equals(ColorMap.SOLID)) {
        continue;
      }
      int turn = 20 + 13 * k++;
      out.add(
          c(
              "colour map " + name,
              () -> {
                Scene s = TestScenes.scene(TestScenes.blobs(2, 8), 64, 48);
                List<ChannelParams> ch =
                    List.of(
                        s.channels().get(0).withLut(ColorMap.named(name)).withAlpha(0.3),
                        s.channels().get(1).withAlpha(0.1));
                return s.withChannels(ch).withView(TestScenes.rotated(s.view(), 1, 1, 0, turn));
              }));
    }
    out.add(
        c(
            "gamma 0.5 and 2.2, solid colours, sampleRate 1.5",
            () -> {
              Scene s = TestScenes.scene(TestScenes.blobs(2, 16), 64, 48);
              List<ChannelParams> ch =
                  List.of(
                      s.channels().get(0).withGamma(0.5).withAlpha(0.2),
                      s.channels().get(1).withGamma(2.2).withAlpha(0.5));
              return s.withChannels(ch)
                  .withView(TestScenes.rotated(s.view(), 0, 1, 0, 30).withSampleRate(1.5));
            }));
    out.add(
        c(
            "gamma 1.6 with magma, one channel, slice",
            () -> {
              Scene s = TestScenes.scene(TestScenes.blobs(1, 8), 64, 48);
              List<ChannelParams> ch =
                  s.channels().stream()
                      .map(
                          p ->
                              p.withGamma(1.6)
                                  .withLut(ColorMap.named("magma"))
                                  .withAlpha(0.7)
                                  .withLevels(0, 0.5, 0.9))
                      .toList();
              return s.withChannels(ch).withView(s.view().withClipMode(ClipMode.SLICE));
            }));
    return out.stream();
  }

  /** Label channels drawn as surfaces beside an intensity channel (SPEC §4 "Label channels"). */
  static Stream<Arguments> labelScenes() {
    return Stream.of(
        c("labels, 16-bit ids", () -> TestScenes.labelScene(16, 80, 64)),
        c(
            "labels, rotated, translucent, sampleRate 1.5",
            () -> {
              Scene s = TestScenes.labelScene(16, 80, 64);
              List<ChannelParams> ch =
                  List.of(s.channels().get(0), s.channels().get(1).withAlpha(0.5));
              return s.withChannels(ch)
                  .withView(TestScenes.rotated(s.view(), 1, 1, 0, 35).withSampleRate(1.5));
            }),
        c(
            "labels, behind-plane, viridis intensities",
            () -> {
              Scene s = TestScenes.labelScene(16, 80, 64);
              List<ChannelParams> ch =
                  List.of(
                      s.channels().get(0).withLut(ColorMap.named("viridis")).withAlpha(0.3),
                      s.channels().get(1));
              return s.withChannels(ch)
                  .withView(
                      TestScenes.rotated(s.view(), 0.3, 1, 0, 50)
                          .withClipMode(ClipMode.BEHIND_PLANE));
            }),
        c(
            "labels, slice with outlines",
            () -> {
              Scene s = TestScenes.labelScene(16, 80, 64);
              return s.withView(
                  TestScenes.rotated(s.view(), 1, 0.2, 0, 20).withClipMode(ClipMode.SLICE));
            }),
        c(
            "labels, some hidden, 8-bit",
            () -> {
              Scene s = TestScenes.labelScene(8, 80, 64);
              List<ChannelParams> ch =
                  List.of(
                      s.channels().get(0),
                      s.channels()
                          .get(1)
                          .withHiddenLabels(new int[] {1, 4, 7, 10, 13, 16, 19, 22}));
              return s.withChannels(ch).withView(TestScenes.rotated(s.view(), 0, 1, 0, 25));
            }),
        c(
            "labels, one solo id, plane grid",
            () -> {
              Scene s = TestScenes.labelScene(16, 80, 64).withPlaneGrid(true);
              List<ChannelParams> ch =
                  List.of(s.channels().get(0), s.channels().get(1).withSoloLabel(282));
              return s.withChannels(ch).withView(TestScenes.rotated(s.view(), 1, 0, 0, 30));
            }));
  }

  static Stream<Arguments> baseScenes() {
    return Stream.of(
        c("1 channel, identity", () -> TestScenes.scene(TestScenes.blobs(1, 8), 80, 64)),
        c(
            "2 channels, rotated",
            () -> {
              Scene s = TestScenes.scene(TestScenes.spheroid(8), 80, 64);
              return s.withView(TestScenes.rotated(s.view(), 1, 1, 0, 30));
            }),
        c(
            "5 channels, zoomed and panned",
            () -> {
              Scene s = TestScenes.scene(TestScenes.blobs(5, 8), 80, 64);
              return s.withView(s.view().withZoom(0.3).withPan(0.1, -0.05));
            }),
        c(
            "16 channels in 4 textures",
            () -> {
              Scene s = TestScenes.scene(TestScenes.blobs(16, 8), 64, 48);
              return s.withView(TestScenes.rotated(s.view(), 0, 1, 0, 20));
            }),
        c(
            "anisotropic voxels, seen from the side",
            () -> {
              Scene s = TestScenes.scene(TestScenes.blobs(2, 8), 80, 64);
              return s.withView(TestScenes.rotated(s.view(), 1, 0, 0, 75));
            }),
        c(
            "behind-plane clip",
            () -> {
              Scene s = TestScenes.scene(TestScenes.spheroid(8), 80, 64);
              return s.withView(
                  TestScenes.rotated(s.view(), 0.2, 1, 0, 40)
                      .withClipMode(ClipMode.BEHIND_PLANE)
                      .withPlaneCenter(new double[] {20, 18, 12}));
            }),
        c(
            "slice clip",
            () -> {
              Scene s = TestScenes.scene(TestScenes.spheroid(8), 80, 64);
              return s.withView(
                  TestScenes.rotated(s.view(), 1, 0.5, 0, 50)
                      .withClipMode(ClipMode.SLICE)
                      .withZoom(0.3));
            }),
        c(
            "slice clip, opaque channels",
            () -> {
              Scene s = TestScenes.scene(TestScenes.blobs(3, 8), 80, 64);
              List<ChannelParams> opaque = s.channels().stream().map(p -> p.withAlpha(1)).toList();
              return s.withChannels(opaque).withView(s.view().withClipMode(ClipMode.SLICE));
            }),
        c(
            "sampleRate 2.5",
            () -> {
              Scene s = TestScenes.scene(TestScenes.blobs(2, 8), 80, 64);
              return s.withView(TestScenes.rotated(s.view(), 0, 0, 1, 15).withSampleRate(2.5));
            }),
        c(
            "sampleRate 0.4",
            () -> {
              Scene s = TestScenes.scene(TestScenes.spheroid(8), 80, 64);
              return s.withView(s.view().withSampleRate(0.4));
            }),
        c(
            "16-bit textures",
            () -> {
              Scene s = TestScenes.scene(TestScenes.spheroid(16), 80, 64);
              return s.withView(TestScenes.rotated(s.view(), 1, -1, 0.5, 70));
            }),
        c("16-bit, 5 channels", () -> TestScenes.scene(TestScenes.blobs(5, 16), 72, 56)),
        c(
            "second time point",
            () -> {
              Scene s = TestScenes.scene(TestScenes.blobs(3, 8), 80, 64);
              return s.withView(s.view().withTime(1));
            }),
        c(
            "camera inside the volume",
            () -> {
              Scene s = TestScenes.scene(TestScenes.spheroid(8), 80, 64);
              return s.withView(s.view().withZoom(0.95));
            }),
        c(
            "narrow frame",
            () -> {
              Scene s = TestScenes.scene(TestScenes.blobs(2, 8), 40, 90);
              return s.withView(TestScenes.rotated(s.view(), 0, 1, 0, 60));
            }),
        c(
            "background, hidden channel, curved transfer",
            () -> {
              Scene s = TestScenes.scene(TestScenes.blobs(3, 8), 80, 64);
              List<ChannelParams> ch =
                  List.of(
                      s.channels().get(0).withLevels(0.2, 0.85, 0.7),
                      s.channels().get(1).withVisible(false),
                      s.channels().get(2).withLevels(0.3, 0.1, 0.3).withAlpha(0.3));
              return s.withChannels(ch)
                  .withView(s.view().withBgColor(new double[] {0.2, 0.3, 0.5}));
            }),
        c(
            "early termination",
            () -> {
              Scene s = TestScenes.scene(TestScenes.spheroid(8), 80, 64);
              return s.withChannels(s.channels().stream().map(p -> p.withAlpha(1)).toList());
            }),
        c(
            "plane grid, behind-plane",
            () -> {
              Scene s = TestScenes.scene(TestScenes.spheroid(8), 80, 64).withPlaneGrid(true);
              return s.withView(
                  TestScenes.rotated(s.view(), 0, 1, 0, 25).withClipMode(ClipMode.BEHIND_PLANE));
            }),
        c(
            "plane grid, slice",
            () -> {
              Scene s = TestScenes.scene(TestScenes.spheroid(8), 80, 64).withPlaneGrid(true);
              return s.withView(s.view().withClipMode(ClipMode.SLICE));
            }),
        c(
            "plane grid, no clip",
            () -> {
              Scene s = TestScenes.scene(TestScenes.blobs(2, 8), 80, 64).withPlaneGrid(true);
              return s.withView(TestScenes.rotated(s.view(), 1, 0, 0, 35));
            }),
        // The shading forms (render.ShadingForm) with the parameters that choose each, opaque
        // enough for rays to stop early and with the opacity correction where sampleRate ≠ 1.
        c(
            "one visible channel of three, opaque, sampleRate 2.5",
            () -> {
              Scene s = TestScenes.scene(TestScenes.blobs(3, 8), 80, 64);
              List<ChannelParams> ch =
                  List.of(
                      s.channels().get(0).withVisible(false),
                      s.channels().get(1).withAlpha(1).withLevels(0.1, 0.5, 0.9),
                      s.channels().get(2).withAlpha(0));
              return s.withChannels(ch)
                  .withView(TestScenes.rotated(s.view(), 1, 1, 0, 30).withSampleRate(2.5));
            }),
        c(
            "1 channel, opaque, sampleRate 0.4, behind-plane with the grid",
            () -> {
              Scene s = TestScenes.scene(TestScenes.blobs(1, 8), 80, 64).withPlaneGrid(true);
              return s.withChannels(List.of(s.channels().get(0).withAlpha(0.9)))
                  .withView(
                      TestScenes.rotated(s.view(), 0, 1, 0, 25)
                          .withClipMode(ClipMode.BEHIND_PLANE)
                          .withSampleRate(0.4));
            }),
        c(
            "1 channel, nearly opaque, sampleRate 30",
            () -> {
              // Past ShadingForm.MAX_ONE_COLOUR_RATE: a product of transparencies would underflow.
              Scene s = TestScenes.scene(TestScenes.blobs(1, 8), 48, 40);
              return s.withChannels(List.of(s.channels().get(0).withAlpha(0.9)))
                  .withView(TestScenes.rotated(s.view(), 0, 1, 0, 30).withSampleRate(30));
            }),
        c(
            "1 channel, medium 0.95, sampleRate 1.7",
            () -> {
              Scene s = TestScenes.scene(TestScenes.blobs(1, 8), 80, 64);
              return s.withChannels(
                      List.of(s.channels().get(0).withLevels(0.05, 0.95, 0.6).withAlpha(0.5)))
                  .withView(TestScenes.rotated(s.view(), 1, 0, 0, 40).withSampleRate(1.7));
            }),
        c(
            "two channels of one colour, C_s clamped behind a translucent layer, sampleRate 1.6",
            () -> {
              // Both channels at 1 in a slab in the middle (their colours sum past 1 there), one
              // at 0.5 in a layer on either side: where the clamp acts, light already passed the
              // layer, so the pixel shows it.
              Volume v =
                  VolumeLoader.load(
                      TestScenes.function(
                          24,
                          20,
                          20,
                          2,
                          1,
                          new double[] {1, 1, 1},
                          (t, c, x, y, z) ->
                              z >= 8 && z < 12 && x > 4 && x < 20
                                  ? 1
                                  : c == 0 && (z % 16 >= 2 && z % 16 < 5) ? 0.5 : 0),
                      LoadOptions.DEFAULT.withBitDepth(8));
              Scene s = TestScenes.scene(v, 80, 64);
              double[] colour = {0.9, 0.7, 0.2};
              List<ChannelParams> ch =
                  List.of(
                      s.channels().get(0).withColor(colour).withAlpha(0.6).withLevels(0, 0.5, 1),
                      s.channels().get(1).withColor(colour).withAlpha(0.6).withLevels(0, 0.8, 1));
              return s.withChannels(ch)
                  .withView(TestScenes.rotated(s.view(), 0, 1, 0.2, 20).withSampleRate(1.6));
            }),
        c(
            "2 channels, linear transfer functions, sampleRate 1.25",
            () -> {
              Scene s = TestScenes.scene(TestScenes.spheroid(8), 80, 64);
              return s.withChannels(
                      s.channels().stream().map(p -> p.withLevels(0.05, 0.5, 0.7)).toList())
                  .withView(TestScenes.rotated(s.view(), 1, 0, 1, 30).withSampleRate(1.25));
            }),
        c(
            "5 channels, linear transfer functions, sampleRate 1.5",
            () -> {
              Scene s = TestScenes.scene(TestScenes.blobs(5, 8), 80, 64);
              return s.withChannels(
                      s.channels().stream()
                          .map(p -> p.withLevels(0.2, 0.5, 0.8).withAlpha(0.1))
                          .toList())
                  .withView(TestScenes.rotated(s.view(), 0, 1, 0, 40).withSampleRate(1.5));
            }),
        c(
            "red and green, opaque, sampleRate 1.5",
            () -> {
              // Samples up to opacity 0.99: the correction keeps the power.
              Scene s = TestScenes.scene(TestScenes.blobs(2, 8), 80, 64);
              List<ChannelParams> ch =
                  List.of(
                      s.channels().get(0).withColor(new double[] {1, 0, 0}).withAlpha(0.9),
                      s.channels().get(1).withColor(new double[] {0, 1, 0}).withAlpha(0.9));
              return s.withChannels(ch)
                  .withView(TestScenes.rotated(s.view(), 1, 1, 1, 30).withSampleRate(1.5));
            }),
        c(
            "transfer functions past the monotone range, sampleRate 1.3",
            () -> {
              Scene s = TestScenes.scene(TestScenes.blobs(2, 8), 80, 64);
              List<ChannelParams> ch =
                  List.of(
                      s.channels().get(0).withLevels(0.1, 0.9, 0.5).withAlpha(0.4),
                      s.channels().get(1).withLevels(0.2, 0.1, 0.7).withAlpha(0.6));
              return s.withChannels(ch)
                  .withView(TestScenes.rotated(s.view(), 1, 0.3, 0, 50).withSampleRate(1.3));
            }));
  }

  /**
   * The scenes above draw every shading form the raycaster compiles: each way of compositing with
   * and without the opacity correction, and with each way of evaluating the transfer function.
   */
  @org.junit.jupiter.api.Test
  void theScenesCoverEveryShadingForm() {
    java.util.Set<String> seen = new java.util.TreeSet<>();
    scenes()
        .forEach(
            a -> {
              Scene scene = (Scene) ((Supplier<?>) a.get()[1]).get();
              RaySetup setup = new RaySetup(scene);
              ShadingForm f = ShadingForm.of(setup);
              if (f.mapped()) {
                seen.add("colour maps" + (setup.sampleRate != 1 ? " corrected" : " plain"));
              }
              if (f.labels() > 0) {
                seen.add("labels" + (setup.clipMode != ClipMode.OFF ? " clipped" : " unclipped"));
              }
              if (setup.clipMode != ClipMode.SLICE) {
                seen.add(f.compositing() + (setup.sampleRate != 1 ? " corrected" : " plain"));
                seen.add(f.compositing() + " " + f.transfer());
                if (setup.sampleRate != 1
                    && f.compositing() != ShadingForm.Compositing.ONE_COLOUR) {
                  seen.add(f.compositing() + (f.correctionDegree() > 0 ? " fitted" : " power"));
                }
              }
              System.out.println(
                  a.get()[0]
                      + ": "
                      + f.compositing()
                      + " "
                      + f.transfer()
                      + " "
                      + f.correctionDegree());
            });
    java.util.Set<String> all =
        new java.util.TreeSet<>(
            List.of(
                "colour maps corrected",
                "colour maps plain",
                "labels clipped",
                "labels unclipped"));
    for (ShadingForm.Compositing c : ShadingForm.Compositing.values()) {
      all.add(c + " corrected");
      all.add(c + " plain");
      for (ShadingForm.Transfer t : ShadingForm.Transfer.values()) {
        all.add(c + " " + t);
      }
      if (c != ShadingForm.Compositing.ONE_COLOUR) {
        all.add(c + " fitted");
        all.add(c + " power");
      }
    }
    assertEquals(all, seen);
  }

  @ParameterizedTest(name = "{0}")
  @MethodSource("scenes")
  void glMatchesTheCpuReference(String name, Supplier<Scene> make) {
    Scene scene = make.get();
    assertGlMatches(name, scene, "");
  }

  /**
   * Renders the scene both ways and holds GL to the CPU reference within the tolerance, after
   * checking that the reference shows something; returns the reference.
   */
  private Frame assertGlMatches(String name, Scene scene, String label) {
    Frame ref = cpu.render(scene);
    Frame out = gl.render(scene);
    double[] d = out.difference(ref);
    System.out.printf("%-45s mean %.3f  p99 %.0f  max %.0f%n", label + name, d[0], d[1], d[2]);
    assertTrue(
        ref.countDifferentFrom(ref.pixel(0, 0)) > ref.rgb().length / 20,
        "the reference shows something: " + name);
    assertTrue(
        d[0] <= MEAN_LEVELS && d[1] <= P99_LEVELS,
        String.format(
            "%s: mean %.3f (≤ %.1f), p99 %.0f (≤ %.0f), max %.0f",
            name, d[0], MEAN_LEVELS, d[1], P99_LEVELS, d[2]));
    return ref;
  }

  /** MIP scenes: every clip mode with 1, 2 and 5 channels, and the other specializations. */
  static Stream<Arguments> projections() {
    List<Arguments> out = new java.util.ArrayList<>();
    String[] clips = {"no clip", "behind-plane", "slice"};
    for (int channels : new int[] {1, 2, 5}) {
      for (int clip = 0; clip <= 2; clip++) {
        int n = channels;
        ClipMode mode = ClipMode.ofCode("clip", clip);
        out.add(
            c(
                n + " channels, " + clips[clip],
                () -> {
                  Scene s = TestScenes.scene(TestScenes.blobs(n, 8), 80, 64);
                  List<ChannelParams> ch =
                      s.channels().stream().map(p -> p.withAlpha(0.7)).toList();
                  return s.withChannels(ch)
                      .withView(
                          TestScenes.rotated(s.view(), 1, 0.4, 0, 35)
                              .withClipMode(mode)
                              .withPlaneCenter(new double[] {17, 14, 8}));
                }));
      }
    }
    out.add(c("labels over the projection", () -> TestScenes.labelScene(16, 80, 64)));
    out.add(
        c(
            "labels, behind-plane, magma",
            () -> {
              Scene s = TestScenes.labelScene(16, 80, 64);
              List<ChannelParams> ch =
                  List.of(
                      s.channels().get(0).withLut(ColorMap.named("magma")).withAlpha(0.8),
                      s.channels().get(1).withAlpha(0.6));
              return s.withChannels(ch)
                  .withView(
                      TestScenes.rotated(s.view(), 1, 0, 0, 40)
                          .withClipMode(ClipMode.BEHIND_PLANE));
            }));
    out.add(
        c(
            "gamma 0.4, grays",
            () -> {
              Scene s = TestScenes.scene(TestScenes.blobs(2, 8), 64, 48);
              return s.withChannels(
                  s.channels().stream()
                      .map(p -> p.withGamma(0.4).withLut(ColorMap.named("grays")).withAlpha(0.7))
                      .toList());
            }));
    out.add(
        c(
            "sample spheroid, sampleRate 2.5",
            () -> {
              Scene s = TestScenes.scene(TestScenes.spheroid(8), 80, 64);
              return s.withView(TestScenes.rotated(s.view(), 0, 1, 0, 30).withSampleRate(2.5));
            }));
    out.add(
        c(
            "16 channels, 16-bit, zoomed",
            () -> {
              Scene s = TestScenes.scene(TestScenes.blobs(16, 16), 64, 48);
              // Faint enough that sixteen channels do not saturate every pixel.
              return s.withChannels(s.channels().stream().map(p -> p.withAlpha(0.12)).toList())
                  .withView(s.view().withZoom(0.3));
            }));
    out.add(
        c(
            "hidden channel, curved transfer, background",
            () -> {
              Scene s = TestScenes.scene(TestScenes.blobs(3, 8), 80, 64);
              List<ChannelParams> ch =
                  List.of(
                      s.channels().get(0).withLevels(0.2, 0.85, 0.7).withAlpha(0.9),
                      s.channels().get(1).withVisible(false),
                      s.channels().get(2).withLevels(0.3, 0.1, 0.3).withAlpha(0.5));
              return s.withChannels(ch)
                  .withView(s.view().withBgColor(new double[] {0.2, 0.3, 0.5}));
            }));
    out.add(
        c(
            "plane grid, behind-plane",
            () -> {
              Scene s = TestScenes.scene(TestScenes.spheroid(8), 80, 64).withPlaneGrid(true);
              return s.withView(
                  TestScenes.rotated(s.view(), 0, 1, 0, 25).withClipMode(ClipMode.BEHIND_PLANE));
            }));
    out.add(
        c(
            "plane grid, no clip, camera inside",
            () -> {
              Scene s = TestScenes.scene(TestScenes.blobs(2, 8), 80, 64).withPlaneGrid(true);
              return s.withView(TestScenes.rotated(s.view(), 1, 0, 0, 35).withZoom(0.9));
            }));
    return out.stream();
  }

  @ParameterizedTest(name = "MIP: {0}")
  @MethodSource("projections")
  void glProjectsAsTheCpuReference(String name, Supplier<Scene> make) {
    Scene composite = make.get();
    if (composite.channels().stream().allMatch(p -> p.alpha() < 0.1)) {
      // The shared scenes are faint (alpha 0.08), which suits compositing, not a projection.
      composite =
          composite.withChannels(composite.channels().stream().map(p -> p.withAlpha(0.6)).toList());
    }
    Scene scene = composite.withView(composite.view().withRenderMode(RenderMode.MIP));
    Frame ref = assertGlMatches(name, scene, "MIP ");
    if (scene.view().clipMode() != ClipMode.SLICE) {
      // A projection that composited instead would fail: the two are far apart here.
      double[] modes = cpu.render(composite).difference(ref);
      assertTrue(
          modes[0] > 2 * MEAN_LEVELS || modes[1] > 4 * P99_LEVELS,
          name + ": compositing differs from MIP by mean " + modes[0] + ", p99 " + modes[1]);
    }
  }
}
