package org.leversc.fiji.params;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;

import org.junit.jupiter.api.Test;

/** Clip modes and UI elements are types inside; their wire forms are exactly the old ones. */
class TypedEdgesTest {

  @Test
  void clipModesAreTheWireNumbersAndOthersAreRefusedNamingTheField() {
    ViewParams v = ViewParams.defaults(new double[3]);
    for (ClipMode m : ClipMode.values()) {
      var json = ParamsJson.toJson(v.withClipMode(m));
      assertEquals(m.ordinal(), json.get("clipMode").asInt());
      assertEquals(m, ParamsJson.mergeView(v, json).clipMode());
    }
    assertEquals(ClipMode.OFF, ClipMode.SLICE.next());
    var e =
        assertThrows(
            InvalidParameterException.class,
            () -> ParamsJson.mergeView(v, ParamsJson.parse("{\"clipMode\": 3}")));
    assertEquals("viewParams.clipMode", e.field());
  }

  @Test
  void uiElementsReadBackTheStringsClientsSent() {
    UiParams u = UiParams.defaults();
    for (UiElement e : UiElement.values()) {
      UiParams hidden = u.withShown(e, false);
      assertFalse(hidden.isShown(e));
      assertEquals("none", ParamsJson.toJson(hidden).get(e.wireName()).asText());
      assertEquals("block", ParamsJson.toJson(u).get(e.wireName()).asText());
    }
    UiParams flex = ParamsJson.mergeUi(u, ParamsJson.parse("{\"axes\": \"flex\"}"));
    assertEquals("flex", ParamsJson.toJson(flex).get("axes").asText());
    assertEquals(
        UiParams.FIELDS,
        java.util.List.copyOf(
            ParamsJson.toJson(u).properties().stream().map(java.util.Map.Entry::getKey).toList()));
  }
}
