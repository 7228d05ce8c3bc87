package org.leversc.fiji.math;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;

class ColorMapTest {

  private static final double LEVEL = 1 / 255.0;

  @Test
  void solidIsTheChannelsColourAtEveryIntensity() {
    double[] c = {0.2, 0.4, 0.9};
    for (double i : new double[] {0, 0.3, 1}) {
      assertArrayEquals(c, ColorMap.SOLID_MAP.color(i, c));
    }
    assertTrue(ColorMap.named("solid").isSolid());
  }

  @Test
  void theRampsRunFromBlackToTheirColour() {
    Object[][] ramps = {
      {"grays", new double[] {1, 1, 1}},
      {"red", new double[] {1, 0, 0}},
      {"green", new double[] {0, 1, 0}},
      {"blue", new double[] {0, 0, 1}},
      {"cyan", new double[] {0, 1, 1}},
      {"magenta", new double[] {1, 0, 1}},
      {"yellow", new double[] {1, 1, 0}},
    };
    for (Object[] r : ramps) {
      ColorMap m = ColorMap.named((String) r[0]);
      double[] top = (double[]) r[1];
      for (double i : new double[] {0, 0.25, 0.5, 0.8, 1}) {
        double[] got = m.color(i, new double[] {0.5, 0.5, 0.5});
        for (int k = 0; k < 3; k++) {
          assertEquals(top[k] * i, got[k], LEVEL, r[0] + " at " + i);
        }
      }
    }
  }

  @Test
  void viridisAndMagmaHoldTheirPublishedEnds() {
    // The first and last entries of the published tables, to 8 bits.
    assertArrayEquals(
        new double[] {0x44 / 255.0, 0x01 / 255.0, 0x54 / 255.0},
        ColorMap.named("viridis").color(0, null),
        1e-6);
    assertArrayEquals(
        new double[] {0xfd / 255.0, 0xe7 / 255.0, 0x25 / 255.0},
        ColorMap.named("viridis").color(1, null),
        1e-6);
    assertArrayEquals(new double[] {0, 0, 0.015686}, ColorMap.named("magma").color(0, null), 1e-3);
    assertArrayEquals(
        new double[] {0xfc / 255.0, 0xfd / 255.0, 0xbf / 255.0},
        ColorMap.named("magma").color(1, null),
        1e-6);
  }

  @Test
  void fireRisesFromBlackToWhiteInBrightness() {
    ColorMap fire = ColorMap.named("fire");
    assertArrayEquals(new double[] {0, 0, 0}, fire.color(0, null), 1e-9);
    assertArrayEquals(new double[] {1, 1, 1}, fire.color(1, null), 1e-9);
    double last = -1;
    for (int k = 0; k <= 20; k++) {
      double[] c = fire.color(k / 20.0, null);
      double luma = 0.3 * c[0] + 0.59 * c[1] + 0.11 * c[2];
      assertTrue(luma >= last - 0.02, "fire's brightness at " + k / 20.0);
      last = luma;
    }
  }

  @Test
  void tablesAreReadByLinearInterpolationBetweenEntries() {
    ColorMap v = ColorMap.named("viridis");
    float[] t = v.table();
    double i = (10 + 0.25) / 255;
    double[] got = v.color(i, null);
    for (int k = 0; k < 3; k++) {
      assertEquals(t[30 + k] + 0.25 * (t[33 + k] - t[30 + k]), got[k], 1e-6);
    }
    assertArrayEquals(v.color(0, null), v.color(-1, null));
    assertArrayEquals(v.color(1, null), v.color(2, null));
  }

  @Test
  void unknownNamesAreRefusedNamingTheKnownOnes() {
    IllegalArgumentException e =
        assertThrows(IllegalArgumentException.class, () -> ColorMap.named("rainbowz"));
    assertTrue(e.getMessage().contains("viridis") && e.getMessage().contains("rainbowz"));
    assertEquals(ColorMap.named("FIRE"), ColorMap.named("fire"));
    assertTrue(
        ColorMap.names()
            .containsAll(
                List.of("solid", "grays", "fire", "viridis", "magma", "green", "magenta", "cyan")));
  }

  @Test
  void customMapsAreCheckedAndCompareByContents() {
    assertThrows(IllegalArgumentException.class, () -> ColorMap.custom("x", new float[3]));
    float[] bad = new float[3 * ColorMap.SIZE];
    bad[5] = 2;
    assertThrows(IllegalArgumentException.class, () -> ColorMap.custom("x", bad));
    float[] t = new float[3 * ColorMap.SIZE];
    t[7] = 0.5f;
    assertEquals(ColorMap.custom("a", t), ColorMap.custom("a", t));
    assertNotEquals(ColorMap.custom("a", t), ColorMap.custom("a", new float[3 * ColorMap.SIZE]));
  }

  @Test
  void aSingleRampIsRecognisedAndAnythingElseIsNot() {
    byte[] r = new byte[256];
    byte[] g = new byte[256];
    byte[] b = new byte[256];
    for (int k = 0; k < 256; k++) {
      r[k] = (byte) k;
      g[k] = (byte) Math.round(k * 128 / 255.0);
    }
    assertTrue(ColorMap.isRamp(r, g, b));
    g[100] = (byte) 200;
    assertFalse(ColorMap.isRamp(r, g, b));
  }
}
