package org.leversc.fiji.params;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import org.junit.jupiter.api.Test;
import org.leversc.fiji.math.ColorMap;
import org.leversc.fiji.render.TestScenes;

/** renderParams' lut, gamma, labels, hiddenLabels and soloLabel on the wire (SPEC §5). */
class ChannelMapsAndLabelsJsonTest {

  private static FigureState state() {
    return FigureState.of(TestScenes.blobs(2, 8));
  }

  private static FigureState post(FigureState s, String json) {
    return ParamsJson.merge(s, "renderParams", ParamsJson.parse(json));
  }

  @Test
  void defaultsAreSolidGammaOneAndNoLabels() {
    JsonNode c = ParamsJson.read(state(), "renderParams").get(0);
    assertEquals("solid", c.get("lut").asText());
    assertEquals(1.0, c.get("gamma").asDouble());
    assertFalse(c.get("labels").asBoolean());
    assertEquals(0, c.get("hiddenLabels").size());
    assertTrue(c.get("soloLabel").isNull());
  }

  @Test
  void theFieldsRoundTrip() {
    FigureState s =
        post(
            state(),
            "[{\"lut\": \"Viridis\", \"gamma\": 0.5},"
                + " {\"labels\": true, \"hiddenLabels\": [7, 3, 7], \"soloLabel\": 12}]");
    ChannelParams a = s.render().get(0);
    ChannelParams b = s.render().get(1);
    assertSame(ColorMap.named("viridis"), a.lut());
    assertEquals(0.5, a.gamma());
    assertTrue(b.labels());
    assertArrayEquals(new int[] {3, 7}, b.hiddenLabels());
    assertEquals(12, b.soloLabel());
    FigureState again = post(state(), ParamsJson.read(s, "renderParams").toString());
    assertEquals(s.render(), again.render());
    FigureState cleared = post(s, "[{}, {\"soloLabel\": null, \"hiddenLabels\": []}]");
    assertNull(cleared.render().get(1).soloLabel());
    assertEquals(0, cleared.render().get(1).hiddenLabels().length);
    // MATLAB reads null as [] and sends [] back.
    FigureState fromMatlab = post(s, "[{}, {\"soloLabel\": []}]");
    assertNull(fromMatlab.render().get(1).soloLabel());
  }

  @Test
  void badValuesAreRefusedNamingTheFieldAndNothingChanges() {
    FigureState s = state();
    String[][] cases = {
      {"[{\"lut\": \"rainbowz\"}]", "renderParams[0].lut"},
      {"[{\"lut\": 3}]", "renderParams[0].lut"},
      {"[{}, {\"gamma\": 0}]", "renderParams[1].gamma"},
      {"[{\"gamma\": -1}]", "renderParams[0].gamma"},
      {"[{\"gamma\": \"2\"}]", "renderParams[0].gamma"},
      {"[{\"labels\": \"yes\"}]", "renderParams[0].labels"},
      {"[{\"hiddenLabels\": [1.5]}]", "renderParams[0].hiddenLabels[0]"},
      {"[{\"hiddenLabels\": \"1\"}]", "renderParams[0].hiddenLabels"},
      {"[{\"soloLabel\": \"x\"}]", "renderParams[0].soloLabel"},
    };
    for (String[] c : cases) {
      InvalidParameterException e =
          assertThrows(InvalidParameterException.class, () -> post(s, c[0]), c[0]);
      assertEquals(c[1], e.field(), c[0]);
    }
    InvalidParameterException e =
        assertThrows(
            InvalidParameterException.class, () -> post(s, "[{\"lut\": \"fire\", \"gamma\": 0}]"));
    assertTrue(e.getMessage().contains("gamma"), e.getMessage());
    assertEquals(ColorMap.SOLID_MAP, s.render().get(0).lut());
  }

  @Test
  void aCustomMapReadsBackUnderItsNameAndSendingThatKeepsIt() {
    float[] t = new float[3 * ColorMap.SIZE];
    for (int k = 0; k < ColorMap.SIZE; k++) {
      t[3 * k] = k / 255f;
      t[3 * k + 2] = 1 - k / 255f;
    }
    ColorMap custom = ColorMap.custom("custom", t);
    FigureState s = state().withChannel(0, state().render().get(0).withLut(custom));
    JsonNode read = ParamsJson.read(s, "renderParams");
    assertEquals("custom", read.get(0).get("lut").asText());
    assertSame(custom, post(s, read.toString()).render().get(0).lut());
    assertEquals(ColorMap.named("fire"), post(s, "{\"lut\": \"fire\"}").render().get(0).lut());
  }
}
