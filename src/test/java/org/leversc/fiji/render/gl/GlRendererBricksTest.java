package org.leversc.fiji.render.gl;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.concurrent.ConcurrentHashMap;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;
import org.leversc.fiji.params.ClipMode;
import org.leversc.fiji.params.RenderMode;
import org.leversc.fiji.params.ViewParams;
import org.leversc.fiji.render.BrickPlan;
import org.leversc.fiji.render.BrickSelection;
import org.leversc.fiji.render.Frame;
import org.leversc.fiji.render.Scene;
import org.leversc.fiji.render.TestPyramid;
import org.leversc.fiji.render.TestScenes;
import org.leversc.fiji.volume.multires.Brick;
import org.leversc.fiji.volume.multires.BrickKey;
import org.leversc.fiji.volume.multires.BrickView;

/**
 * The GL raycaster on multiresolution scenes against the CPU reference, within the tolerance of
 * {@link GlRendererMatchesCpuTest}; and its brick pool: bricks uploaded once, evicted least
 * recently used when the budget binds, the frame saying when it could not draw them all.
 */
class GlRendererBricksTest extends GlTestBase {

  private static final Map<Integer, TestPyramid> PYRAMIDS = new ConcurrentHashMap<>();

  /** Level 0 128×128×64 (4×4×2 bricks), levels 1 (2×2×1) and 2 (one brick). */
  static TestPyramid pyramid(int channels) {
    return PYRAMIDS.computeIfAbsent(channels, c -> TestPyramid.smooth(c, 128, 128, 64, 3));
  }

  static final double[] PLANE = {60, 70, 35.5};

  static Scene view(Scene s, int clip, RenderMode mode) {
    return s.withView(
        TestScenes.rotated(s.view(), 1, 0.6, 0.2, 35)
            .withZoom(0.3)
            .withClipMode(ClipMode.ofCode("clip", clip))
            .withRenderMode(mode));
  }

  /** Level-1 bricks, except the first, whose region level 0's eight bricks cover instead. */
  static BrickView mixed(TestPyramid p) {
    List<Brick> b = new ArrayList<>();
    for (int z = 0; z < 2; z++) {
      for (int y = 0; y < 2; y++) {
        for (int x = 0; x < 2; x++) {
          b.add(p.brick(new BrickKey(0, 0, x, y, z)));
        }
      }
    }
    b.add(p.brick(new BrickKey(1, 0, 1, 0, 0)));
    b.add(p.brick(new BrickKey(1, 0, 0, 1, 0)));
    b.add(p.brick(new BrickKey(1, 0, 1, 1, 0)));
    return new BrickView(p.grid, b, 0, true);
  }

  /** Level 0 with every third brick missing, one empty. */
  static BrickView preview(TestPyramid p) {
    List<Brick> all = p.bricks(0);
    List<Brick> b = new ArrayList<>();
    for (int i = 0; i < all.size(); i++) {
      if (i == 4) {
        b.add(new Brick(all.get(i).key(), null, new int[p.coarse.channels()]));
      } else if (i % 3 != 0) {
        b.add(all.get(i));
      }
    }
    return new BrickView(p.grid, b, 0, false);
  }

  static Stream<Arguments> cases() {
    List<Arguments> out = new ArrayList<>();
    String[] views = {"level 0", "level 1", "mixed levels", "preview"};
    for (int channels : new int[] {1, 2, 5}) {
      for (int v = 0; v < views.length; v++) {
        for (int clip = 0; clip <= 2; clip++) {
          for (RenderMode mode : RenderMode.values()) {
            // Every view in every mode with 2 channels; the others with the level-0 view.
            if (channels == 2 || v == 0) {
              out.add(Arguments.of(channels, views[v], v, clip, mode));
            }
          }
        }
      }
    }
    return out.stream();
  }

  static BrickView brickView(TestPyramid p, int v) {
    return switch (v) {
      case 0 -> p.levelView(0);
      case 1 -> p.levelView(1);
      case 2 -> mixed(p);
      default -> preview(p);
    };
  }

  @ParameterizedTest(name = "{0} channels, {1}, clip {3}, {4}")
  @MethodSource("cases")
  void glDrawsBricksAsTheCpuReference(int channels, String name, int v, int clip, RenderMode mode) {
    TestPyramid p = pyramid(channels);
    Scene s = view(p.scene(80, 64, PLANE, brickView(p, v)), clip, mode);
    if (mode == RenderMode.MIP) {
      s = s.withChannels(s.channels().stream().map(c -> c.withAlpha(0.5)).toList());
    }
    Frame ref = cpu.render(s);
    Frame out = gl.render(s);
    double[] d = out.difference(ref);
    System.out.printf(
        "bricks %d ch, %-12s clip %d %-9s mean %.3f  p99 %.0f  max %.0f%n",
        channels, name, clip, mode, d[0], d[1], d[2]);
    assertTrue(out.allBricksDrawn());
    assertTrue(
        ref.countDifferentFrom(ref.pixel(0, 0)) > ref.rgb().length / 20,
        "the frame shows something");
    assertTrue(within(out, ref), String.format("mean %.3f, p99 %.0f, max %.0f", d[0], d[1], d[2]));
    if (v < 2) {
      // SPEC §2a: a fixed level's frame is the in-core frame of that level.
      Frame inCore = cpu.render(p.levelScene(v, s));
      assertTrue(within(out, inCore), "GL frame against the level's in-core CPU frame");
      assertTrue(within(gl.render(p.levelScene(v, s)), out), "against its in-core GL frame");
    }
    // The bricks matter: the in-core volume alone is far from this frame.
    if (v != 3) {
      Frame coarse = cpu.render(s.withBricks(null));
      assertFalse(within(coarse, ref), "the coarse frame is not the bricked one");
    }
  }

  @Test
  void anAutoSelectionDrawsAsTheCpuReference() {
    TestPyramid p = pyramid(2);
    // The largest frame (up to 96²) small enough that the far bricks need no level 0.
    Scene s = null;
    BrickSelection sel = null;
    for (int size = 96; size >= 8 && sel == null; size -= 2) {
      Scene t = p.scene(size, size, PLANE, null);
      t = t.withView(TestScenes.rotated(t.view(), 1, 0.3, 0, 25).withZoom(0.6));
      BrickSelection u = BrickSelection.select(t, p.grid, 1000);
      if (u.keys().stream().map(BrickKey::level).distinct().count() > 1) {
        s = t;
        sel = u;
      }
    }
    assertTrue(sel != null, "some frame size selects several levels");
    List<Brick> bricks = sel.keys().stream().map(p::brick).toList();
    Scene bricked = s.withBricks(new BrickView(p.grid, bricks, sel.samplingLevel(), true));
    Frame ref = cpu.render(bricked);
    Frame out = gl.render(bricked);
    double[] d = out.difference(ref);
    System.out.printf(
        "bricks auto %d², %s%n  mean %.3f  p99 %.0f  max %.0f%n",
        s.width(), sel.keys(), d[0], d[1], d[2]);
    assertTrue(within(out, ref), String.format("mean %.3f, p99 %.0f", d[0], d[1]));
  }

  @Test
  void bricksOverAnEightBitVolumeHoldItsUnits() {
    TestPyramid p = pyramid(2);
    // An 8-bit in-core volume over level 0's grid, and bricks of 8-bit stored values.
    org.leversc.fiji.volume.Volume coarse =
        org.leversc.fiji.volume.VolumeLoader.load(
            TestScenes.function(
                128,
                128,
                64,
                2,
                1,
                new double[] {0.5, 0.5, 1},
                (t, c, x, y, z) -> Math.sin(0.1 * x + c) * Math.cos(0.13 * y + 0.2 * z)),
            org.leversc.fiji.volume.LoadOptions.DEFAULT
                .withBitDepth(8)
                .withLimits(2048, 32 * 32 * 32));
    List<Brick> bricks = new ArrayList<>();
    for (Brick b : p.bricks(0)) {
      if (b.key().bx() < 2) {
        short[][] d = new short[b.data().length][];
        for (int g = 0; g < d.length; g++) {
          d[g] = new short[b.data()[g].length];
          for (int i = 0; i < d[g].length; i++) {
            d[g][i] = (short) ((b.data()[g][i] & 0xffff) >> 8);
          }
        }
        bricks.add(new Brick(b.key(), d, new int[] {255, 255}));
      }
    }
    Scene s =
        new Scene(
                coarse,
                p.scene(80, 64, PLANE, null).view(),
                p.scene(80, 64, PLANE, null).channels(),
                false,
                80,
                64)
            .withBricks(new BrickView(p.grid, bricks, 0, false));
    s = view(s, 0, RenderMode.COMPOSITE);
    Frame ref = cpu.render(s);
    Frame out = gl.render(s);
    double[] d = out.difference(ref);
    assertTrue(within(out, ref), String.format("mean %.3f, p99 %.0f", d[0], d[1]));
    assertFalse(within(cpu.render(s.withBricks(null)), ref), "the bricks are drawn");
  }

  @Test
  void bricksAreUploadedOnceAndReusedAcrossFrames() {
    TestPyramid p = pyramid(2);
    Scene s = view(p.scene(48, 40, PLANE, p.levelView(0)), 0, RenderMode.COMPOSITE);
    // A budget of its own: a pool of its own, empty.
    s =
        s.withPlan(
            s.plan().withBudgets(40 * BrickPool.slotBytes(2), BrickPlan.DEFAULT_UPLOAD_BYTES));
    int before = gl.brickCounts()[1];
    gl.render(s);
    int[] first = gl.brickCounts();
    assertEquals(32, first[0]);
    assertEquals(32, first[1] - before);
    assertEquals(32 + 4 + 1, first[3], "sized at once: the image's bricks, fewer than 40");
    Frame again = gl.render(s.withView(TestScenes.rotated(s.view(), 0, 1, 0, 20)));
    assertTrue(again.allBricksDrawn());
    assertEquals(first[1], gl.brickCounts()[1], "the second frame uploads nothing");
  }

  @Test
  void aFrameNeedingMoreUploadsThanOneFrameAllowsCompletesOverSeveralFramesWithNoneLost() {
    TestPyramid p = pyramid(2);
    Scene s = view(p.scene(48, 40, PLANE, p.levelView(0)), 0, RenderMode.COMPOSITE);
    int perFrame = 7;
    // A budget of its own (a pool of its own, empty), seven bricks' uploads a frame.
    BrickPlan plan =
        s.plan().withBudgets(50 * BrickPool.slotBytes(2), perFrame * BrickPool.slotBytes(2));
    Scene bricked = s.withPlan(plan);
    List<Brick> withData = plan.view().bricks().stream().filter(b -> !b.empty()).toList();
    assertTrue(withData.size() > 2 * perFrame, withData.size() + " bricks with data");
    int before = gl.brickCounts()[1];
    Frame first = gl.render(bricked);
    assertFalse(first.allBricksDrawn(), "the first frame cannot upload them all");
    assertEquals(perFrame, gl.brickCounts()[2]);
    assertEquals(withData.size() - perFrame, plan.deferred(), "left for the next frames");
    // It drew the nearest seven over the coarse volume, and every empty brick.
    List<Brick> drawn = new ArrayList<>();
    int taken = 0;
    for (Brick b : plan.view().bricks()) {
      if (b.empty() || taken++ < perFrame) {
        drawn.add(b);
      }
    }
    Frame firstRef = cpu.render(s.withBricks(new BrickView(p.grid, drawn, 0, false)));
    assertTrue(within(first, firstRef), "the rest come from the in-core volume");
    int frames = 1;
    Frame out = first;
    while (!out.allBricksDrawn()) {
      out = gl.render(bricked);
      frames++;
      assertTrue(gl.brickCounts()[2] <= perFrame, "frame " + frames + " stays within its budget");
      assertTrue(frames < 20, "frames make progress");
    }
    assertEquals((withData.size() + perFrame - 1) / perFrame, frames);
    assertEquals(withData.size(), gl.brickCounts()[1] - before, "each uploaded once, none lost");
    assertEquals(0, plan.deferred(), "nothing left");
    Frame ref = cpu.render(bricked);
    double[] d = out.difference(ref);
    assertTrue(within(out, ref), String.format("mean %.3f, p99 %.0f", d[0], d[1]));
  }

  @Test
  void whenTheBudgetBindsTheFarthestBricksComeFromTheCoarseVolumeAndTheFrameSaysSo() {
    TestPyramid p = pyramid(2);
    long budget = 5 * BrickPool.slotBytes(2) + 100;
    Scene s = p.scene(64, 48, PLANE, null);
    s = s.withView(s.view().withLevel(0).withZoom(0.2));
    BrickSelection sel = BrickSelection.select(s, p.grid, 1000);
    List<Brick> bricks = sel.keys().stream().map(p::brick).toList();
    BrickPlan plan =
        BrickPlan.of(new BrickView(p.grid, bricks, 0, true))
            .withBudgets(budget, BrickPlan.DEFAULT_UPLOAD_BYTES);
    Frame out = gl.render(s.withPlan(plan));
    assertFalse(out.allBricksDrawn());
    assertEquals(0, plan.deferred(), "no slot is no upload left: drawing again would not help");
    // What it drew: the five nearest bricks over the coarse volume.
    Scene drawn = s.withBricks(new BrickView(p.grid, bricks.subList(0, 5), 0, false));
    Frame ref = cpu.render(drawn);
    double[] d = out.difference(ref);
    assertTrue(within(out, ref), String.format("mean %.3f, p99 %.0f", d[0], d[1]));
    assertEquals(5, gl.brickCounts()[0]);
  }

  @Test
  void leastRecentlyDrawnBricksAreEvictedAndFramesStayCorrect() {
    TestPyramid p = pyramid(2);
    long budget = 6 * BrickPool.slotBytes(2);
    List<Brick> all = p.bricks(0);
    Scene base = view(p.scene(64, 48, PLANE, null), 0, RenderMode.COMPOSITE);
    int uploads = gl.brickCounts()[1];
    for (int round = 0; round < 3; round++) {
      // Four bricks a frame, overlapping the previous frame's by two.
      List<Brick> some = all.subList(2 * round, 2 * round + 4);
      Scene s = base.withPlan(sixSlots(new BrickView(p.grid, some, 0, false), budget));
      Frame out = gl.render(s);
      assertTrue(out.allBricksDrawn(), "round " + round);
      Frame ref = cpu.render(s);
      double[] d = out.difference(ref);
      assertTrue(within(out, ref), String.format("round %d: mean %.3f", round, d[0]));
      int[] counts = gl.brickCounts();
      assertTrue(counts[0] <= 6, counts[0] + " resident");
      assertEquals(round == 0 ? 4 : 2, counts[1] - uploads, "new bricks only");
      uploads = counts[1];
    }
    // The first frame's first bricks were evicted: drawing it again uploads them again.
    gl.render(base.withPlan(sixSlots(new BrickView(p.grid, all.subList(0, 4), 0, false), budget)));
    assertTrue(gl.brickCounts()[1] > uploads);
  }

  private static BrickPlan sixSlots(BrickView v, long budget) {
    return BrickPlan.of(v).withBudgets(budget, BrickPlan.DEFAULT_UPLOAD_BYTES);
  }

  @Test
  void anInCoreSceneDrawsAsBeforeBesideBrickedOnes() {
    Scene s = TestScenes.scene(TestScenes.blobs(2, 16), 64, 48);
    Frame before = gl.render(s);
    TestPyramid p = pyramid(2);
    gl.render(view(p.scene(48, 40, PLANE, p.levelView(1)), 0, RenderMode.COMPOSITE));
    assertEquals(0, gl.render(s).difference(before)[2]);
    assertTrue(within(before, cpu.render(s)));
    assertEquals(ViewParams.LEVEL_AUTO, s.view().level());
  }
}
