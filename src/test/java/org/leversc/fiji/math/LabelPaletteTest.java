package org.leversc.fiji.math;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.HashSet;
import java.util.Set;
import org.junit.jupiter.api.Test;

class LabelPaletteTest {

  @Test
  void anIdHasOneColourInEightBitSteps() {
    assertArrayEquals(LabelPalette.color(162), LabelPalette.color(162));
    for (double v : LabelPalette.color(162)) {
      assertEquals(Math.round(v * 255), v * 255, 1e-9);
      assertTrue(v >= 0 && v <= 1);
    }
  }

  @Test
  void neighbouringIdsLookDifferent() {
    Set<String> seen = new HashSet<>();
    int close = 0;
    for (long id = 1; id <= 500; id++) {
      double[] a = LabelPalette.color(id);
      double[] b = LabelPalette.color(id + 1);
      double d = Math.abs(a[0] - b[0]) + Math.abs(a[1] - b[1]) + Math.abs(a[2] - b[2]);
      close += d < 0.1 ? 1 : 0;
      seen.add(java.util.Arrays.toString(a));
    }
    assertTrue(close < 25, close + " of 500 neighbours nearly alike");
    assertTrue(seen.size() > 490, seen.size() + " distinct colours");
  }
}
