package org.leversc.fiji.render;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.HashSet;
import java.util.List;
import java.util.Set;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.Test;
import org.leversc.fiji.math.ColorMap;
import org.leversc.fiji.math.LabelPalette;
import org.leversc.fiji.math.TransferFunction;
import org.leversc.fiji.params.ChannelParams;
import org.leversc.fiji.params.ClipMode;
import org.leversc.fiji.params.RenderMode;
import org.leversc.fiji.volume.Volume;

/** The CPU reference's colour maps, gamma and label channels against SPEC §4's formulas. */
class CpuRendererMapsAndLabelsTest {

  private static final CpuRenderer CPU = new CpuRenderer(2);

  @AfterAll
  static void close() {
    CPU.close();
  }

  /**
   * One sample of a uniform volume (slice mode): the pixel is clamp(lut(i)·alpha·i) + (1 −
   * alpha·i)·bg with i the transfer function's output raised to gamma, for every map and gammas
   * below, at and above 1.
   */
  @Test
  void aSliceSampleIsTheMapOfTheIntensityRaisedToGamma() {
    Volume v = TestScenes.uniform(8, 8, 8, 140, new double[] {1, 1, 1});
    double[] bg = {0.1, 0.2, 0.3};
    for (String name : ColorMap.names()) {
      for (double gamma : new double[] {0.45, 1, 2.2}) {
        ChannelParams c =
            new ChannelParams(0.7, 0.2, 0.6, 0.8, new double[] {0.2, 0.9, 0.5}, true)
                .withLut(ColorMap.named(name))
                .withGamma(gamma);
        Scene s = TestScenes.scene(v, 9, 9).withChannels(List.of(c));
        s = s.withView(s.view().withClipMode(ClipMode.SLICE).withBgColor(bg));
        int got = CPU.render(s).pixel(4, 4);
        double i = Math.pow(TransferFunction.intensity(140 / 255.0, 0.2, 0.6, 0.8), gamma);
        double[] colour = ColorMap.named(name).color(i, c.color());
        for (int k = 0; k < 3; k++) {
          double expect = Math.min(1, colour[k] * 0.7 * i) + (1 - 0.7 * i) * bg[k];
          int level = (got >> (16 - 8 * k)) & 0xff;
          assertEquals(Math.round(expect * 255), level, 1, name + " gamma " + gamma + " comp " + k);
        }
      }
    }
  }

  /** Colour maps change the frame (a solid green and the green map differ: lut(i)·i vs i). */
  @Test
  void aMapIsNotTheSolidColour() {
    Scene s = TestScenes.scene(TestScenes.blobs(1, 8), 48, 40);
    ChannelParams solid = s.channels().get(0).withColor(new double[] {0, 1, 0}).withAlpha(0.4);
    Frame a = CPU.render(s.withChannels(List.of(solid)));
    Frame b = CPU.render(s.withChannels(List.of(solid.withLut(ColorMap.named("green")))));
    assertTrue(a.difference(b)[0] > 1, "mean difference " + a.difference(b)[0]);
  }

  private static Scene labelsOnly(Scene s) {
    return s.withChannels(List.of(s.channels().get(0).withAlpha(0), s.channels().get(1)));
  }

  private static Set<Long> ids(Volume v, int c) {
    Set<Long> out = new HashSet<>();
    for (int z = 0; z < v.sizeZ(); z++) {
      for (int y = 0; y < v.sizeY(); y++) {
        for (int x = 0; x < v.sizeX(); x++) {
          long id = Math.round(v.sourceValue(0, c, x, y, z));
          if (id != 0) {
            out.add(id);
          }
        }
      }
    }
    return out;
  }

  /** The id whose palette colour, times one factor in [0.3, 1], is the pixel; -1 for none. */
  private static long idOf(int pixel, Set<Long> ids) {
    double[] p = {
      (pixel >> 16 & 0xff) / 255.0, (pixel >> 8 & 0xff) / 255.0, (pixel & 0xff) / 255.0
    };
    for (long id : ids) {
      double[] q = LabelPalette.color(id);
      double k =
          (p[0] * q[0] + p[1] * q[1] + p[2] * q[2]) / (q[0] * q[0] + q[1] * q[1] + q[2] * q[2]);
      if (k < 0.29 || k > 1.01) {
        continue;
      }
      boolean fits = true;
      for (int c = 0; c < 3; c++) {
        fits &= Math.abs(p[c] - k * q[c]) <= 1.5 / 255;
      }
      if (fits) {
        return id;
      }
    }
    return -1;
  }

  /**
   * Opaque labels alone: every pixel is the background or one id's colour times its shading, never
   * a blend of two ids' colours, and many ids show.
   */
  @Test
  void everyPixelIsOneIdsShadedColour() {
    Scene s = labelsOnly(TestScenes.labelScene(16, 80, 64));
    s = s.withView(TestScenes.rotated(s.view(), 1, 1, 0, 30));
    Set<Long> ids = ids(s.volume(), 1);
    assertTrue(ids.size() > 60, ids.size() + " ids");
    assertTrue(ids.stream().mapToLong(Long::longValue).max().getAsLong() > 300);
    Frame f = CPU.render(s);
    Set<Long> seen = new HashSet<>();
    int drawn = 0;
    for (int y = 0; y < f.height(); y++) {
      for (int x = 0; x < f.width(); x++) {
        int p = f.pixel(x, y);
        if (p == 0) {
          continue;
        }
        drawn++;
        long id = idOf(p, ids);
        assertTrue(id > 0, String.format("pixel (%d, %d) %06x is no id's colour", x, y, p));
        seen.add(id);
      }
    }
    assertTrue(drawn > f.width() * f.height() / 5, drawn + " pixels drawn");
    assertTrue(seen.size() > 20, seen.size() + " ids seen");
  }

  /** Slice mode: each pixel is the colour of the id at its point of the plane, or its outline. */
  @Test
  void theSliceShowsTheIdAtEachPointOfThePlane() {
    Scene s = labelsOnly(TestScenes.labelScene(16, 80, 64));
    s = s.withView(s.view().withClipMode(ClipMode.SLICE));
    RaySetup setup = new RaySetup(s);
    CpuRenderer.Sampler sampler = new CpuRenderer.Sampler(s.volume(), 0);
    Frame f = CPU.render(s);
    int[] q = new int[3];
    int outlines = 0;
    int inside = 0;
    for (int y = 0; y < f.height(); y++) {
      for (int x = 0; x < f.width(); x++) {
        org.leversc.fiji.math.Ray ray = setup.camera.pixelRay(x, y);
        double t = setup.plane.intersect(ray);
        double[] span = ray.clipToBox(setup.halfExtents);
        if (Double.isNaN(t) || span == null || t < span[0] || t > span[1]) {
          continue;
        }
        sampler.nearestVoxel(ray.at(t), setup.halfExtents, q);
        long id = Math.round(s.volume().sourceValue(0, 1, q[0], q[1], q[2]));
        int p = f.pixel(x, y);
        if (id == 0) {
          assertEquals(0, p);
          continue;
        }
        double[] c = LabelPalette.color(id);
        int full = pack(c, 1);
        int half = pack(c, 0.5);
        assertTrue(p == full || p == half, String.format("(%d, %d): %06x for id %d", x, y, p, id));
        outlines += p == half ? 1 : 0;
        inside += p == full ? 1 : 0;
      }
    }
    assertTrue(outlines > 50 && inside > 200, outlines + " outline, " + inside + " inside pixels");
  }

  private static int pack(double[] c, double k) {
    int out = 0;
    for (int i = 0; i < 3; i++) {
      out = out << 8 | (int) Math.round(c[i] * k * 255);
    }
    return out;
  }

  /** Solo draws only that id; hiding it draws everything else but it. */
  @Test
  void soloAndHiddenIdsChooseWhatIsDrawn() {
    Scene s = labelsOnly(TestScenes.labelScene(16, 80, 64));
    Set<Long> ids = ids(s.volume(), 1);
    long solo = 282;
    assertTrue(ids.contains(solo));
    Scene one =
        s.withChannels(List.of(s.channels().get(0), s.channels().get(1).withSoloLabel((int) solo)));
    Frame f = CPU.render(one);
    int drawn = 0;
    for (int p : f.rgb()) {
      if (p != 0) {
        drawn++;
        assertEquals(solo, idOf(p, Set.of(solo)));
      }
    }
    assertTrue(drawn > 10, drawn + " pixels of the solo id");
    Scene hidden =
        s.withChannels(
            List.of(
                s.channels().get(0), s.channels().get(1).withHiddenLabels(new int[] {(int) solo})));
    for (int p : CPU.render(hidden).rgb()) {
      if (p != 0) {
        long id = idOf(p, ids);
        assertTrue(id != solo && id > 0);
      }
    }
  }

  /**
   * Ids are never interpolated: the same ids stored exactly at 16 bits and quantized at 8 (ids up
   * to 210 over 0…255) draw the same frame.
   */
  @Test
  void labelsDrawTheSameFromEitherStorage() {
    Volume ids8 = TestScenes.labelled(8, true);
    assertTrue(!ids8.isExact(1), "8-bit storage of ids up to 210 is not exact");
    Volume ids16 = TestScenes.labelled(16, true);
    Scene a = TestScenes.scene(ids8, 64, 48);
    Scene b = TestScenes.scene(ids16, 64, 48);
    a =
        a.withChannels(
            List.of(
                a.channels().get(0).withAlpha(0),
                a.channels().get(1).withLabels(true).withAlpha(1)));
    b =
        b.withChannels(
            List.of(
                b.channels().get(0).withAlpha(0),
                b.channels().get(1).withLabels(true).withAlpha(1)));
    a = labelsOnly(a).withView(TestScenes.rotated(a.view(), 0, 1, 1, 40));
    b = labelsOnly(b).withView(TestScenes.rotated(b.view(), 0, 1, 1, 40));
    assertArrayEquals(CPU.render(a).rgb(), CPU.render(b).rgb());
  }

  /** In a projection, the labels lie over it: where no label is, the pixel is the projection's. */
  @Test
  void labelsLieOverAProjection() {
    Scene s = TestScenes.labelScene(16, 64, 48);
    s = s.withView(s.view().withRenderMode(RenderMode.MIP));
    Frame with = CPU.render(s);
    Frame without =
        CPU.render(s.withChannels(List.of(s.channels().get(0), s.channels().get(1).withAlpha(0))));
    Set<Long> ids = ids(s.volume(), 1);
    int same = 0;
    int covered = 0;
    for (int i = 0; i < with.rgb().length; i++) {
      if (with.rgb()[i] == without.rgb()[i]) {
        same++;
      } else {
        covered++;
        assertTrue(idOf(with.rgb()[i], ids) > 0, "an opaque label's colour");
      }
    }
    assertTrue(same > 100 && covered > 100, same + " same, " + covered + " covered");
  }
}
