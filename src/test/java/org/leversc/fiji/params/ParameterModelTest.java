package org.leversc.fiji.params;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.leversc.fiji.math.Mat3;
import org.leversc.fiji.volume.ChannelInfo;

class ParameterModelTest {

  private static ParameterModel model() {
    return new ParameterModel(
        List.of(
            new ChannelInfo("a", new double[] {1, 0, 0}, 0.1, 0.9),
            new ChannelInfo("b", new double[] {0, 1, 0}, 0, 1),
            new ChannelInfo("c", new double[] {0, 0, 1}, 0, 1)),
        3,
        new double[] {4.5, 3, 1.5});
  }

  private static JsonNode json(String s) throws Exception {
    return ParamsJson.MAPPER.readTree(s);
  }

  @Test
  void defaultsFollowTheSpec() {
    ParameterModel m = model();
    ViewParams v = m.view();
    assertArrayEquals(Mat3.identity().toColumnMajor4x4(), v.worldRot());
    assertEquals(0, v.zoom());
    assertArrayEquals(new double[] {0, 0}, v.pan());
    assertArrayEquals(new double[] {0, 0, 0}, v.bgColor());
    assertEquals(0, v.clipMode());
    assertArrayEquals(new double[] {4.5, 3, 1.5}, v.planeCenter());
    assertEquals(1, v.sampleRate());
    assertEquals(0, v.time());
    assertEquals(RenderMode.COMPOSITE, v.renderMode());
    ChannelParams c = m.render().get(0);
    assertEquals(1, c.alpha());
    assertEquals(0.1, c.dark());
    assertEquals(0.5, c.medium());
    assertEquals(0.9, c.bright());
    assertArrayEquals(new double[] {1, 0, 0}, c.color());
    assertTrue(c.visible());
    for (String f : UiParams.FIELDS) {
      assertTrue(m.ui().isShown(f));
    }
  }

  @Test
  void partialViewPostsKeepOtherFieldsAndIgnoreUnknownOnes() throws Exception {
    ParameterModel m = model();
    m.postView(json("{\"zoom\": 0.4, \"clipMode\": 1, \"somethingNew\": [1, 2]}"));
    assertEquals(0.4, m.view().zoom());
    assertEquals(1, m.view().clipMode());
    assertArrayEquals(new double[] {4.5, 3, 1.5}, m.view().planeCenter());
  }

  @Test
  void anInvalidFieldChangesNothingAndIsNamed() throws Exception {
    ParameterModel m = model();
    ViewParams before = m.view();
    InvalidParameterException e =
        assertThrows(
            InvalidParameterException.class,
            () -> m.postView(json("{\"zoom\": 0.5, \"time\": 3}")));
    assertEquals("viewParams.time", e.field());
    assertTrue(e.getMessage().contains("between 0 and 2"), e.getMessage());
    assertEquals(before, m.view());
  }

  @Test
  void everyViewFieldIsRangeChecked() throws Exception {
    String[][] cases = {
      {"{\"zoom\": 1}", "viewParams.zoom"},
      {"{\"zoom\": -10.5}", "viewParams.zoom"},
      {"{\"zoom\": \"near\"}", "viewParams.zoom"},
      {"{\"pan\": [1]}", "viewParams.pan"},
      {"{\"bgColor\": [0, 0, 2]}", "viewParams.bgColor"},
      {"{\"clipMode\": 3}", "viewParams.clipMode"},
      {"{\"clipMode\": 1.5}", "viewParams.clipMode"},
      {"{\"planeCenter\": [1, 2]}", "viewParams.planeCenter"},
      {"{\"sampleRate\": 0}", "viewParams.sampleRate"},
      {"{\"sampleRate\": 1000}", "viewParams.sampleRate"},
      {"{\"time\": -1}", "viewParams.time"},
      {"{\"worldRot\": [1, 0, 0]}", "viewParams.worldRot"},
      {"{\"worldRot\": [2,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1]}", "viewParams.worldRot"},
      {"[1, 2]", "viewParams"},
    };
    for (String[] c : cases) {
      ParameterModel m = model();
      ViewParams before = m.view();
      InvalidParameterException e =
          assertThrows(InvalidParameterException.class, () -> m.postView(json(c[0])), c[0]);
      assertTrue(e.field().startsWith(c[1]), c[0] + " → " + e.field());
      assertEquals(before, m.view());
    }
  }

  @Test
  void worldRotIsColumnMajorAndAcceptsAMatlabRowList() throws Exception {
    ParameterModel m = model();
    Mat3 r = Mat3.rotation(0, 1, 0, 0.5);
    double[] m16 = r.toColumnMajor4x4();
    StringBuilder sb = new StringBuilder("{\"worldRot\": [");
    for (int i = 0; i < 16; i++) {
      sb.append(i > 0 ? "," : "").append(m16[i]);
    }
    m.postView(json(sb.append("]}").toString()));
    assertEquals(r.get(0, 2), m.view().rotation().get(0, 2), 1e-15);
    StringBuilder rows = new StringBuilder("{\"worldRot\": [");
    for (int row = 0; row < 4; row++) {
      rows.append(row > 0 ? "," : "").append("[");
      for (int col = 0; col < 4; col++) {
        rows.append(col > 0 ? "," : "").append(m16[col * 4 + row]);
      }
      rows.append("]");
    }
    ParameterModel m2 = model();
    m2.postView(json(rows.append("]}").toString()));
    assertArrayEquals(m16, m2.view().worldRot(), 0);
  }

  @Test
  void renderListsUpdateTheFirstChannelsAndAnObjectMeansChannelOne() throws Exception {
    ParameterModel m = model();
    m.postRender(json("[{\"alpha\": 0.5}, {\"color\": [1, 1, 0], \"visible\": false}]"));
    assertEquals(0.5, m.render().get(0).alpha());
    assertArrayEquals(new double[] {1, 1, 0}, m.render().get(1).color());
    assertFalse(m.render().get(1).visible());
    assertEquals(1, m.render().get(2).alpha());
    m.postRender(json("{\"dark\": 0.2, \"color_\": [0, 1, 1]}"));
    assertEquals(0.2, m.render().get(0).dark());
    assertArrayEquals(new double[] {0, 1, 1}, m.render().get(0).color());
    assertEquals(0.5, m.render().get(0).alpha());
  }

  @Test
  void renderPostsAreRefusedWholeWhenAnyChannelIsBad() throws Exception {
    ParameterModel m = model();
    List<ChannelParams> before = m.render();
    var e =
        assertThrows(
            InvalidParameterException.class,
            () -> m.postRender(json("[{\"alpha\": 0.3}, {\"dark\": 0.8, \"bright\": 0.2}]")));
    assertEquals("renderParams[1].dark", e.field());
    assertEquals(before, m.render());
    e = assertThrows(InvalidParameterException.class, () -> m.postRender(json("[{}, {}, {}, {}]")));
    assertTrue(e.getMessage().contains("3 channels"), e.getMessage());
    e =
        assertThrows(
            InvalidParameterException.class, () -> m.postRender(json("[{\"visible\": \"yes\"}]")));
    assertEquals("renderParams[0].visible", e.field());
    e =
        assertThrows(
            InvalidParameterException.class, () -> m.postRender(json("[{\"color_\": [1, 0]}]")));
    assertEquals("renderParams[0].color_", e.field());
    assertEquals(before, m.render());
  }

  @Test
  void uiValuesAreStringsWhereNoneHides() throws Exception {
    ParameterModel m = model();
    m.postUi(json("{\"sidebar\": \"none\", \"planeGrid\": \"\", \"other\": 1}"));
    assertFalse(m.ui().isShown("sidebar"));
    assertTrue(m.ui().isShown("planeGrid"));
    assertEquals("", m.ui().get("planeGrid"));
    var e =
        assertThrows(
            InvalidParameterException.class,
            () -> m.postUi(json("{\"coordinates\": 3, \"sidebar\": \"block\"}")));
    assertEquals("uiParams.coordinates", e.field());
    assertFalse(m.ui().isShown("sidebar"));
  }

  @Test
  void whatIsReadCanBePostedBackUnchanged() throws Exception {
    ParameterModel m = model();
    m.postView(json("{\"zoom\": 0.3, \"pan\": [0.1, -0.2], \"bgColor\": [0.5, 0.5, 1]}"));
    m.postRender(json("[{\"medium\": 0.7}]"));
    ParameterModel fresh = model();
    fresh.postView(ParamsJson.toJson(m.view()));
    fresh.postRender(ParamsJson.toJson(m.render()));
    fresh.postUi(ParamsJson.toJson(m.ui()));
    assertEquals(m.view(), fresh.view());
    assertEquals(m.render(), fresh.render());
    assertEquals(m.ui(), fresh.ui());
    assertEquals(ParamsJson.toJson(m.view()), ParamsJson.toJson(fresh.view()));
  }

  @Test
  void listenersHearAcceptedChangesOnly() throws Exception {
    ParameterModel m = model();
    List<ParameterModel.Change> heard = new ArrayList<>();
    m.addListener(heard::add);
    m.postView(json("{\"zoom\": 0.2}"));
    assertThrows(InvalidParameterException.class, () -> m.postView(json("{\"zoom\": 2}")));
    m.postRender(json("{\"alpha\": 0.2}"));
    m.postUi(json("{\"sidebar\": \"none\"}"));
    assertEquals(
        List.of(ParameterModel.Change.VIEW, ParameterModel.Change.RENDER, ParameterModel.Change.UI),
        heard);
  }

  @Test
  void resetViewRestoresTheDefaultCameraAndPlane() throws Exception {
    ParameterModel m = model();
    m.postView(json("{\"zoom\": 0.5, \"planeCenter\": [0, 0, 0], \"bgColor\": [1, 1, 1]}"));
    m.resetView();
    assertEquals(0, m.view().zoom());
    assertArrayEquals(new double[] {4.5, 3, 1.5}, m.view().planeCenter());
    assertArrayEquals(new double[] {1, 1, 1}, m.view().bgColor());
  }

  @Test
  void renderModeIsCompositeOrMipAndRoundTrips() throws Exception {
    ParameterModel m = model();
    assertEquals("composite", ParamsJson.read(m, "viewParams").get("renderMode").asText());
    m.postView(json("{\"renderMode\": \"mip\", \"zoom\": 0.2}"));
    assertEquals(RenderMode.MIP, m.view().renderMode());
    assertEquals("mip", ParamsJson.toJson(m.view()).get("renderMode").asText());
    m.postView(json("{\"zoom\": 0.3}"));
    assertEquals(RenderMode.MIP, m.view().renderMode(), "a partial post keeps the mode");
    m.resetView();
    assertEquals(RenderMode.MIP, m.view().renderMode(), "resetting the camera keeps the mode");
    for (String bad : new String[] {"\"max\"", "1", "null", "true", "[\"mip\"]"}) {
      InvalidParameterException e =
          assertThrows(
              InvalidParameterException.class,
              () -> m.postView(json("{\"zoom\": 0.1, \"renderMode\": " + bad + "}")));
      assertEquals("viewParams.renderMode", e.field(), bad);
      assertTrue(e.getMessage().contains("\"composite\" or \"mip\""), e.getMessage());
    }
    assertEquals(0, m.view().zoom(), "a refused post changes nothing");
    assertEquals(RenderMode.MIP, m.view().renderMode());
    m.postView(json("{\"renderMode\": \"COMPOSITE\"}"));
    assertEquals(RenderMode.COMPOSITE, m.view().renderMode());
    // A snapshot carries it: restored into a fresh model, the view is the same.
    m.postView(json("{\"renderMode\": \"mip\"}"));
    ParameterModel fresh = model();
    ParamsJson.restore(fresh, json(ParamsJson.snapshot(m).toString()));
    assertEquals(m.view(), fresh.view());
  }
}
