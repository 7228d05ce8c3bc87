package org.leversc.fiji.params;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;

import java.util.List;
import java.util.function.Function;
import org.junit.jupiter.api.Test;
import org.leversc.fiji.math.ColorMap;

/** Each wither of a channel's parameters changes what it names and keeps the rest. */
class ChannelParamsTest {

  private static final ChannelParams C =
      new ChannelParams(
          0.7,
          0.1,
          0.4,
          0.9,
          new double[] {1, 0.5, 0},
          true,
          null,
          2,
          true,
          new int[] {5, 3, 5},
          7);

  /** Every component, arrays as lists, so two channels compare by value. */
  private static List<Object> parts(ChannelParams c) {
    return List.of(
        c.alpha(),
        c.dark(),
        c.medium(),
        c.bright(),
        List.of(c.color()[0], c.color()[1], c.color()[2]),
        c.visible(),
        c.lut(),
        c.gamma(),
        c.labels(),
        java.util.Arrays.stream(c.hiddenLabels()).boxed().toList(),
        c.soloLabel() == null ? "none" : c.soloLabel());
  }

  private static void changesOnly(
      Function<ChannelParams, ChannelParams> wither, int... changedParts) {
    List<Object> before = parts(C);
    List<Object> after = parts(wither.apply(C));
    for (int i = 0; i < before.size(); i++) {
      final int k = i;
      boolean changed = java.util.Arrays.stream(changedParts).anyMatch(p -> p == k);
      if (!changed) {
        assertEquals(before.get(i), after.get(i), "component " + i + " kept");
      }
    }
    assertEquals(parts(C), before, "the original is unchanged");
  }

  @Test
  void theCanonicalConstructorNormalises() {
    assertEquals(ColorMap.SOLID_MAP, C.lut());
    assertArrayEquals(new int[] {3, 5}, C.hiddenLabels());
  }

  @Test
  void eachWitherChangesWhatItNamesAndKeepsTheRest() {
    changesOnly(c -> c.withAlpha(0.2), 0);
    assertEquals(0.2, C.withAlpha(0.2).alpha());
    changesOnly(c -> c.withLevels(0.2, 0.3, 0.4), 1, 2, 3);
    ChannelParams l = C.withLevels(0.2, 0.3, 0.4);
    assertEquals(List.of(0.2, 0.3, 0.4), List.of(l.dark(), l.medium(), l.bright()));
    changesOnly(c -> c.withColor(new double[] {0, 0, 1}), 4);
    assertArrayEquals(new double[] {0, 0, 1}, C.withColor(new double[] {0, 0, 1}).color());
    changesOnly(c -> c.withVisible(false), 5);
    assertEquals(false, C.withVisible(false).visible());
    ColorMap other = ColorMap.named("fire");
    changesOnly(c -> c.withLut(other), 6);
    assertEquals(other, C.withLut(other).lut());
    changesOnly(c -> c.withGamma(0.5), 7);
    assertEquals(0.5, C.withGamma(0.5).gamma());
    changesOnly(c -> c.withLabels(false), 8);
    assertEquals(false, C.withLabels(false).labels());
    changesOnly(c -> c.withHiddenLabels(new int[] {9, 1}), 9);
    assertArrayEquals(new int[] {1, 9}, C.withHiddenLabels(new int[] {9, 1}).hiddenLabels());
    changesOnly(c -> c.withSoloLabel(null), 10);
    assertNull(C.withSoloLabel(null).soloLabel());
  }

  @Test
  void anIntensityChannelHasTheSolidMapGammaOneAndNoLabels() {
    ChannelParams c = new ChannelParams(0.5, 0, 0.5, 1, new double[] {1, 1, 1}, true);
    assertEquals(ColorMap.SOLID_MAP, c.lut());
    assertEquals(1, c.gamma());
    assertEquals(false, c.labels());
    assertEquals(0, c.hiddenLabels().length);
    assertNull(c.soloLabel());
  }
}
