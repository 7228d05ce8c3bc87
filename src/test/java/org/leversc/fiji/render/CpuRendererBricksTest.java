package org.leversc.fiji.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;
import org.leversc.fiji.params.ClipMode;
import org.leversc.fiji.params.RenderMode;
import org.leversc.fiji.volume.multires.Brick;
import org.leversc.fiji.volume.multires.BrickView;

/**
 * The CPU reference on a multiresolution scene: a fixed level's frame, drawn from that level's
 * bricks over the figure's coarse volume, is the in-core frame of that level (SPEC §2a).
 */
class CpuRendererBricksTest {

  static TestPyramid pyramid;
  static CpuRenderer cpu;

  @BeforeAll
  static void build() {
    pyramid = TestPyramid.smooth(2, 64, 64, 32, 3);
    cpu = new CpuRenderer(2);
  }

  @AfterAll
  static void close() {
    cpu.close();
  }

  static Stream<Arguments> cases() {
    List<Arguments> out = new ArrayList<>();
    for (int level = 0; level <= 1; level++) {
      for (int clip = 0; clip <= 2; clip++) {
        for (RenderMode mode : RenderMode.values()) {
          out.add(Arguments.of(level, clip, mode));
        }
      }
    }
    return out.stream();
  }

  static Scene view(Scene s, int clip, RenderMode mode) {
    return s.withView(
        TestScenes.rotated(s.view(), 1, 0.6, 0.2, 35)
            .withZoom(0.25)
            .withClipMode(ClipMode.ofCode("clip", clip))
            .withRenderMode(mode));
  }

  @ParameterizedTest(name = "level {0}, clip {1}, {2}")
  @MethodSource("cases")
  void aFixedLevelsBricksDrawThatLevelsInCoreFrame(int level, int clip, RenderMode mode) {
    double[] plane = {30, 34, 17.5};
    Scene bricked = view(pyramid.scene(72, 56, plane, pyramid.levelView(level)), clip, mode);
    Scene inCore = pyramid.levelScene(level, bricked);
    Frame a = cpu.render(bricked);
    Frame b = cpu.render(inCore);
    double[] d = a.difference(b);
    assertTrue(
        b.countDifferentFrom(b.pixel(0, 0)) > b.rgb().length / 10, "the frame shows something");
    // Exact up to the last bit of the coordinate arithmetic: at most one 8-bit level anywhere.
    assertTrue(d[2] <= 1, "max difference " + d[2]);
    assertTrue(d[0] < 0.01, "mean difference " + d[0]);
    // The coarse volume alone differs: the bricks were drawn.
    Frame coarse = cpu.render(bricked.withBricks(null));
    assertTrue(coarse.difference(b)[2] > 2, "the coarse frame is not the level's");
  }

  @Test
  void bricksOfAnotherImageAreRefused() {
    Scene s = TestScenes.scene(TestScenes.blobs(2, 16), 32, 24);
    IllegalArgumentException e =
        org.junit.jupiter.api.Assertions.assertThrows(
            IllegalArgumentException.class, () -> cpu.render(s.withBricks(pyramid.levelView(1))));
    assertTrue(e.getMessage().contains("level 0"), e.getMessage());
  }

  @Test
  void aViewWithoutBricksIsTheCoarseFrame() {
    Scene s = view(pyramid.scene(48, 40, new double[] {30, 30, 15}, null), 0, RenderMode.COMPOSITE);
    Frame plain = cpu.render(s);
    BrickView none = new BrickView(pyramid.grid, List.of(), 2, false);
    // Sampling level 2 = the coarse volume's own level: the same step, the same samples.
    assertEquals(0, cpu.render(s.withBricks(none)).difference(plain)[2]);
  }

  @Test
  void emptyBricksSampleAsZeroAndMissingOnesAsTheCoarseVolume() {
    List<Brick> all = pyramid.bricks(1);
    List<Brick> some = new ArrayList<>();
    for (Brick b : all) {
      if (b.key().bx() == 0) {
        some.add(new Brick(b.key(), null, new int[2])); // empty
      } else if (b.key().by() == 0) {
        some.add(b);
      } // the rest missing
    }
    Scene s = view(pyramid.scene(64, 48, new double[] {30, 30, 15}, null), 0, RenderMode.COMPOSITE);
    Scene withSome = s.withBricks(new BrickView(pyramid.grid, some, 1, false));
    Frame f = cpu.render(withSome);
    Frame full = cpu.render(s.withBricks(pyramid.levelView(1)));
    Frame coarse = cpu.render(s.withBricks(new BrickView(pyramid.grid, List.of(), 1, false)));
    assertTrue(f.difference(full)[2] > 3, "empty bricks are not the level's data");
    assertTrue(f.difference(coarse)[2] > 3, "present bricks are drawn");
  }
}
