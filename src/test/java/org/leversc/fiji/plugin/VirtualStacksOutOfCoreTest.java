package org.leversc.fiji.plugin;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertTrue;

import ij.CompositeImage;
import ij.IJ;
import ij.ImagePlus;
import ij.process.LUT;
import java.awt.Color;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Set;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.leversc.fiji.params.ImageLevels;
import org.leversc.fiji.render.RenderLimits;
import org.leversc.fiji.volume.ChannelInfo;
import org.leversc.fiji.volume.Volume;
import org.leversc.fiji.volume.multires.CacheBudgets;
import org.leversc.fiji.volume.multires.MultiResolutionImage;
import org.leversc.fiji.volume.multires.VirtualStackSource;
import org.scijava.Context;
import org.scijava.command.CommandService;

/**
 * ImageJ virtual stacks shown through the command and the service (SPEC §2a): out of core where
 * they are too large to hold whole, read plane by plane as the view needs them, the same image as
 * in core otherwise.
 */
class VirtualStacksOutOfCoreTest {

  /** A RAM cache of 32 MiB: virtual stacks over 16 MiB in core go out of core. */
  private static final CacheBudgets SMALL = new CacheBudgets(64L << 20, 32L << 20);

  /** 80×64×1800 16-bit: 18 MiB in core, over the 16 MiB SMALL allows. */
  private static final int W = 80;

  private static final int H = 64;
  private static final int Z = 1800;

  /** Planes the open may read before the gate holds the rest: its level-0 sample needs 128. */
  private static final int OPEN_READS = 200;

  private Context context;
  private LeverscService lsc;
  private final List<GeneratedVirtualStack> gated = new ArrayList<>();

  @BeforeEach
  void start() {
    SavedSettings.forget();
    System.setProperty(DefaultLeverscService.HEADLESS_PROPERTY, "true");
    context = new Context(CommandService.class, LeverscService.class);
    lsc = context.service(LeverscService.class);
    lsc.setCacheBudgets(SMALL);
  }

  @AfterEach
  void stop() {
    gated.forEach(GeneratedVirtualStack::open); // nothing stays held, whatever failed
    context.dispose();
    System.clearProperty(DefaultLeverscService.HEADLESS_PROPERTY);
    SavedSettings.forget();
  }

  private GeneratedVirtualStack big() {
    GeneratedVirtualStack s = new GeneratedVirtualStack(W, H, Z, false);
    gated.add(s);
    return s;
  }

  private LeverscFigure command(ImagePlus imp) throws Exception {
    var m =
        context.service(CommandService.class).run(LeverscViewerCommand.class, true, "image", imp);
    return ((LeverscViewerCommand) m.get().getDelegateObject()).shown();
  }

  @Test
  void aLargeVirtualStackOpensOutOfCoreBeforeItsPlanesAreRead() throws Exception {
    GeneratedVirtualStack stack = big();
    ImagePlus imp = stack.image("large virtual", 1, Z, 1);
    assertTrue(ImagePlusRoute.inCoreBytes(imp) > MultiResolutionImage.coarseBytes(SMALL));
    stack.holdAfter(OPEN_READS);
    LeverscFigure f = command(imp);
    assertNotNull(f, "the command showed it while the rest of the stack is held");
    assertNotNull(f.figure().multiResolution(), "out of core");
    assertTrue(stack.served() <= OPEN_READS + 3, stack.served() + " planes read at open");
    assertSame(imp, f.source(), "the figure follows the ImagePlus");
    assertArrayEquals(new int[] {W, H, Z}, ImageLevels.of(f.figure().state()).get(0));
    assertTrue(ImageLevels.of(f.figure().state()).size() > 1, "coarser levels are derived");
    Volume v = f.figure().volume();
    assertArrayEquals(new double[] {1, 1, 2}, v.sourceGeometry().voxelSize());
    stack.open();
    assertTrue(f.figure().multiResolution().awaitPreviewFilled(60_000), "the preview fills");
  }

  @Test
  void outOfCorePicksReadTheStacksOwnValuesAsInCore() throws Exception {
    GeneratedVirtualStack stack = big();
    ImagePlus imp = stack.image("signed virtual", 1, Z, 1);
    ImagePlus twin = stack.twin("signed in memory", 1, Z, 1);
    imp.getCalibration().setSigned16BitCalibration();
    twin.getCalibration().setSigned16BitCalibration();
    LeverscFigure out = lsc.show(imp);
    LeverscFigure in = lsc.show(twin);
    assertNotNull(out.figure().multiResolution());
    assertNull(in.figure().multiResolution(), "an image in memory is shown in core");
    int inside = 0;
    for (double[] px : new double[][] {{400, 300}, {397, 296}, {403, 304}, {10, 10}}) {
      Map<String, Object> a = out.pick(px[0], px[1]);
      Map<String, Object> b = in.pick(px[0], px[1]);
      assertArrayEquals((int[]) b.get("voxel"), (int[]) a.get("voxel"), "the same voxel");
      assertArrayEquals((double[]) b.get("raw"), (double[]) a.get("raw"), "the same raw value");
      int[] v = (int[]) a.get("voxel");
      if (v != null && (boolean) a.get("inside")) {
        inside++;
        double expected = stack.value(v[2] + 1, v[0], v[1]) - 32768;
        assertEquals(expected, ((double[]) a.get("raw"))[0], "the calibrated value");
      }
    }
    assertEquals(3, inside, "picks inside the image (the view fits its long z axis)");
    MultiResolutionImage m = out.figure().multiResolution();
    assertEquals(stack.value(1234 + 1, 5, 6) - 32768, m.raw(0, 0, 5, 6, 1234));
    assertTrue(m.volume().channelInfo().get(0).min() < 0, "values as ImageJ shows them");
  }

  @Test
  void channelsCalibrationRangesAndTimePointsAreTheInCoreOnes() throws Exception {
    // 2 channels × 520 slices × 2 time points of 64×64 16-bit: 17 MB in core, over 16 MiB.
    int z = 520;
    GeneratedVirtualStack stack = new GeneratedVirtualStack(64, 64, 2 * z * 2, false);
    ImagePlus imp = composite(stack.image("cells virtual", 2, z, 2));
    ImagePlus twin = composite(stack.twin("cells in memory", 2, z, 2));
    LeverscFigure out = lsc.show(imp);
    LeverscFigure in = lsc.show(twin);
    assertNotNull(out.figure().multiResolution());
    assertNull(in.figure().multiResolution());
    Volume vo = out.figure().volume();
    Volume vi = in.figure().volume();
    assertArrayEquals(vi.sourceGeometry().dims(), vo.sourceGeometry().dims());
    assertArrayEquals(vi.sourceGeometry().voxelSize(), vo.sourceGeometry().voxelSize());
    assertEquals(vi.unit(), vo.unit());
    assertEquals(2, vo.frames());
    for (int c = 0; c < 2; c++) {
      ChannelInfo a = vo.channelInfo().get(c);
      ChannelInfo b = vi.channelInfo().get(c);
      assertEquals(b.name(), a.name());
      assertArrayEquals(b.color(), a.color(), 1e-9);
      assertEquals(b.lut(), a.lut(), "channel " + c + "'s LUT");
      assertEquals(b.labels(), a.labels());
    }
    assertEquals("nuclei", vo.channelInfo().get(0).name());
    assertNotNull(vo.channelInfo().get(1).lut(), "a LUT that is no ramp is a colour map");
    // Channel 1's display range is its own: both start from it, in raw values.
    for (Volume v : List.of(vo, vi)) {
      ChannelInfo ci = v.channelInfo().get(0);
      assertEquals(30500, ci.min() + ci.dark() * (ci.max() - ci.min()), 1e-6 * ci.max());
      assertEquals(33500, ci.min() + ci.bright() * (ci.max() - ci.min()), 1e-6 * ci.max());
    }
    out.setViewParams(Map.of("time", 1));
    in.setViewParams(Map.of("time", 1));
    for (double[] px : new double[][] {{400, 300}, {398, 303}}) {
      Map<String, Object> a = out.pick(px[0], px[1]);
      Map<String, Object> b = in.pick(px[0], px[1]);
      assertEquals(1, a.get("time"));
      assertArrayEquals((int[]) b.get("voxel"), (int[]) a.get("voxel"));
      assertArrayEquals((double[]) b.get("raw"), (double[]) a.get("raw"), "time point 1's values");
      int[] v = (int[]) a.get("voxel");
      double[] raw = (double[]) a.get("raw");
      for (int c = 0; c < 2; c++) {
        int plane = imp.getStackIndex(c + 1, v[2] + 1, 2);
        assertEquals(stack.value(plane, v[0], v[1]), raw[c], "channel " + c + " at time 1");
      }
    }
  }

  /** Channel 1 green with a display range of its own, channel 2 a LUT that is no ramp. */
  private static ImagePlus composite(ImagePlus imp) {
    CompositeImage ci = new CompositeImage(imp, IJ.COMPOSITE);
    LUT green = LUT.createLutFromColor(Color.green);
    green.min = 30500;
    green.max = 33500;
    ci.setChannelLut(green, 1);
    byte[] r = new byte[256];
    byte[] g = new byte[256];
    byte[] b = new byte[256];
    for (int k = 0; k < 256; k++) {
      r[k] = (byte) k;
      g[k] = (byte) Math.min(255, 2 * Math.max(0, k - 128));
      b[k] = (byte) (255 - k);
    }
    LUT map = new LUT(r, g, b);
    map.min = 0;
    map.max = 65535; // ImageJ's default range: the first look chooses the levels
    ci.setChannelLut(map, 2);
    return ci;
  }

  @Test
  void aSmallVirtualStackOpensInCore() throws Exception {
    GeneratedVirtualStack stack = new GeneratedVirtualStack(32, 24, 10, true);
    ImagePlus imp = stack.image("small virtual", 1, 10, 1);
    assertTrue(imp.getStack().isVirtual());
    LeverscFigure f = command(imp);
    assertNull(f.figure().multiResolution(), "10 planes of 32×24 fit in core");
    assertArrayEquals(new int[] {32, 24, 10}, f.figure().volume().geometry().dims(), "whole");
    assertSame(imp, f.source());
    var p = f.pick(400, 300);
    int[] v = (int[]) p.get("voxel");
    assertEquals(stack.value(v[2] + 1, v[0], v[1]), ((double[]) p.get("raw"))[0]);
  }

  @Test
  void theRuleSendsOutOfCoreOnlyVirtualStacksTooLargeOrTooWideInCore() {
    RenderLimits roomy = new RenderLimits(65535, Long.MAX_VALUE, 16384, 256);
    RenderLimits narrow = new RenderLimits(16, Long.MAX_VALUE, 16384, 256);
    ImagePlus small = new GeneratedVirtualStack(32, 24, 10, true).image("v", 1, 10, 1);
    assertFalse(ImagePlusRoute.outOfCore(small, roomy, SMALL));
    assertTrue(ImagePlusRoute.outOfCore(small, narrow, SMALL), "in core it would be downsampled");
    ImagePlus large = new GeneratedVirtualStack(W, H, Z, false).image("v", 1, Z, 1);
    assertTrue(ImagePlusRoute.outOfCore(large, roomy, SMALL));
    assertFalse(
        ImagePlusRoute.outOfCore(large, roomy, new CacheBudgets(64L << 20, 1L << 30)),
        "a larger RAM cache takes it in core");
    VirtualStackSource kept = ImagePlusRoute.source(large, SMALL);
    assertTrue(kept.planeCacheBytes() <= SMALL.ramBytes() / 2, "planes: half the budget at most");
    assertEquals(
        SMALL.ramBytes() - kept.planeCacheBytes(),
        ImagePlusRoute.brickBudgets(SMALL, kept).ramBytes(),
        "bricks: the rest");
    CacheBudgets tiny = new CacheBudgets(1L << 20, 1L << 20);
    ImagePlus wide = new GeneratedVirtualStack(1024, 1024, 4, false).image("w", 1, 4, 1);
    VirtualStackSource one = ImagePlusRoute.source(wide, tiny);
    assertEquals(2L << 20, one.planeCacheBytes(), "one plane is kept whatever the budget");
    assertEquals(512L << 10, ImagePlusRoute.brickBudgets(tiny, one).ramBytes(), "half for bricks");
    ImagePlus inMemory = IJ.createImage("m", "8-bit ramp", 32, 24, 10);
    assertFalse(ImagePlusRoute.outOfCore(inMemory, narrow, SMALL), "in memory: always in core");
  }

  @Test
  void closingTheFigureStopsTheStacksReads() throws Exception {
    GeneratedVirtualStack stack = big();
    ImagePlus imp = stack.image("closed virtual", 1, Z, 1);
    Set<Thread> before = Thread.getAllStackTraces().keySet();
    stack.holdAfter(OPEN_READS);
    LeverscFigure f = lsc.show(imp);
    List<Thread> readers = readers(before, "closed virtual");
    assertFalse(readers.isEmpty(), "the preview fills behind");
    stack.awaitHeld();
    int held = stack.served();
    lsc.close(f.number());
    // Closing interrupts the readers held at the gate: they end without it opening.
    awaitEnd(readers);
    stack.open();
    assertEquals(held, stack.served(), "no plane read after the figure closed");
    assertTrue(held < Z / 2, held + " of " + Z + " planes read");
  }

  @Test
  void replacingTheImageStopsTheStacksReadsAndShowsTheNewOne() throws Exception {
    GeneratedVirtualStack stack = big();
    ImagePlus imp = stack.image("replaced virtual", 1, Z, 1);
    Set<Thread> before = Thread.getAllStackTraces().keySet();
    stack.holdAfter(OPEN_READS);
    LeverscFigure f = lsc.show(imp);
    List<Thread> readers = readers(before, "replaced virtual");
    ImagePlus next = IJ.createImage("next", "8-bit ramp", 16, 12, 4);
    stack.awaitHeld();
    int held = stack.served();
    assertSame(f, lsc.show(next, f.number()));
    awaitEnd(readers);
    stack.open();
    assertEquals(held, stack.served(), "no plane read after the image was replaced");
    assertNull(f.figure().multiResolution(), "the in-memory image is shown in core");
    assertSame(next, f.source());
  }

  /** The threads started since {@code before} that read the image: its fill and brick loaders. */
  private static List<Thread> readers(Set<Thread> before, String title) {
    List<Thread> out = new ArrayList<>();
    for (Thread t : Thread.getAllStackTraces().keySet()) {
      String n = t.getName();
      if (!before.contains(t)
          && (n.startsWith("leversc-preview-" + title) || n.startsWith("leversc-brick-loader-"))) {
        out.add(t);
      }
    }
    return out;
  }

  private static void awaitEnd(List<Thread> threads) throws InterruptedException {
    for (Thread t : threads) {
      t.join(30_000);
      assertFalse(t.isAlive(), t.getName() + " still runs");
    }
  }
}
