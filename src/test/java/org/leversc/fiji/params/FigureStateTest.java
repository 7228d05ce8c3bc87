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
import org.leversc.fiji.render.TestScenes;
import org.leversc.fiji.volume.LoadOptions;
import org.leversc.fiji.volume.Volume;
import org.leversc.fiji.volume.VolumeLoader;
import org.leversc.fiji.volume.VoxelSource;

/** The figure state, its model's atomic updates and the JSON codec (SPEC §5). */
class FigureStateTest {

  /** 3 channels (the first with display range 0.1…0.9), 3 time points, centre (4.5, 3, 1.5). */
  static Volume volume() {
    VoxelSource fn =
        TestScenes.function(10, 7, 4, 3, 3, new double[] {1, 1, 1}, (t, c, x, y, z) -> x / 9.0);
    VoxelSource withRange =
        new VoxelSource() {
          public int sizeX() {
            return fn.sizeX();
          }

          public int sizeY() {
            return fn.sizeY();
          }

          public int sizeZ() {
            return fn.sizeZ();
          }

          public int channels() {
            return fn.channels();
          }

          public int frames() {
            return fn.frames();
          }

          public double[] voxelSize() {
            return fn.voxelSize();
          }

          public void readPlane(int t, int c, int z, float[] dest) {
            fn.readPlane(t, c, z, dest);
          }

          public String channelName(int c) {
            return "abc".substring(c, c + 1);
          }

          public double[] displayRange(int c) {
            return c == 0 ? new double[] {0.1, 0.9} : null;
          }
        };
    return VolumeLoader.load(withRange, LoadOptions.DEFAULT);
  }

  private static final Volume VOLUME = volume();

  /** A model of a figure showing {@link #VOLUME} with its defaults; {@code m.state()} reads. */
  private static FigureModel model() {
    return new FigureModel(FigureState.of(VOLUME));
  }

  private static JsonNode json(String s) {
    return ParamsJson.parse(s);
  }

  private static void postView(FigureModel m, JsonNode j) {
    m.update(s -> ParamsJson.merge(s, "viewParams", j));
  }

  private static void postRender(FigureModel m, JsonNode j) {
    m.update(s -> ParamsJson.merge(s, "renderParams", j));
  }

  private static void postUi(FigureModel m, JsonNode j) {
    m.update(s -> ParamsJson.merge(s, "uiParams", j));
  }

  @Test
  void defaultsFollowTheSpec() {
    FigureModel m = model();
    ViewParams v = m.state().view();
    assertArrayEquals(Mat3.identity().toColumnMajor4x4(), v.worldRot());
    assertEquals(0, v.zoom());
    assertArrayEquals(new double[] {0, 0}, v.pan());
    assertArrayEquals(new double[] {0, 0, 0}, v.bgColor());
    assertEquals(ClipMode.OFF, v.clipMode());
    assertArrayEquals(new double[] {4.5, 3, 1.5}, v.planeCenter());
    assertEquals(1, v.sampleRate());
    assertEquals(0, v.time());
    assertEquals(RenderMode.COMPOSITE, v.renderMode());
    ChannelParams c = m.state().render().get(0);
    assertEquals(1, c.alpha());
    assertEquals(0.1, c.dark());
    assertEquals(0.5, c.medium());
    assertEquals(0.9, c.bright());
    assertArrayEquals(new double[] {1, 0, 0}, c.color());
    assertTrue(c.visible());
    for (UiElement e : UiElement.values()) {
      assertTrue(m.state().ui().isShown(e));
    }
  }

  @Test
  void partialViewPostsKeepOtherFieldsAndIgnoreUnknownOnes() throws Exception {
    FigureModel m = model();
    postView(m, json("{\"zoom\": 0.4, \"clipMode\": 1, \"somethingNew\": [1, 2]}"));
    assertEquals(0.4, m.state().view().zoom());
    assertEquals(ClipMode.BEHIND_PLANE, m.state().view().clipMode());
    assertArrayEquals(new double[] {4.5, 3, 1.5}, m.state().view().planeCenter());
  }

  @Test
  void anInvalidFieldChangesNothingAndIsNamed() throws Exception {
    FigureModel m = model();
    ViewParams before = m.state().view();
    InvalidParameterException e =
        assertThrows(
            InvalidParameterException.class,
            () -> postView(m, json("{\"zoom\": 0.5, \"time\": 3}")));
    assertEquals("viewParams.time", e.field());
    assertTrue(e.getMessage().contains("between 0 and 2"), e.getMessage());
    assertEquals(before, m.state().view());
  }

  @Test
  void everyViewFieldIsRangeChecked() throws Exception {
    String[][] cases = {
      {"{\"zoom\": 1}", "viewParams.zoom"},
      {"{\"zoom\": -10.5}", "viewParams.zoom"},
      {"{\"zoom\": \"near\"}", "viewParams.zoom"},
      {"{\"pan\": [1]}", "viewParams.pan"},
      {"{\"pan\": [1e308, -1e308]}", "viewParams.pan"},
      {"{\"pan\": [0, 1000.5]}", "viewParams.pan"},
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
      FigureModel m = model();
      ViewParams before = m.state().view();
      InvalidParameterException e =
          assertThrows(InvalidParameterException.class, () -> postView(m, json(c[0])), c[0]);
      assertTrue(e.field().startsWith(c[1]), c[0] + " → " + e.field());
      assertEquals(before, m.state().view());
    }
  }

  @Test
  void panIsBoundedButReachesItsBound() throws Exception {
    FigureModel m = model();
    postView(m, json("{\"pan\": [-1000, 1000]}"));
    assertArrayEquals(
        new double[] {-ViewParams.MAX_PAN, ViewParams.MAX_PAN}, m.state().view().pan());
  }

  @Test
  void worldRotIsColumnMajorAndAcceptsAMatlabRowList() throws Exception {
    FigureModel m = model();
    Mat3 r = Mat3.rotation(0, 1, 0, 0.5);
    double[] m16 = r.toColumnMajor4x4();
    StringBuilder sb = new StringBuilder("{\"worldRot\": [");
    for (int i = 0; i < 16; i++) {
      sb.append(i > 0 ? "," : "").append(m16[i]);
    }
    postView(m, json(sb.append("]}").toString()));
    assertEquals(r.get(0, 2), m.state().view().rotation().get(0, 2), 1e-15);
    StringBuilder rows = new StringBuilder("{\"worldRot\": [");
    for (int row = 0; row < 4; row++) {
      rows.append(row > 0 ? "," : "").append("[");
      for (int col = 0; col < 4; col++) {
        rows.append(col > 0 ? "," : "").append(m16[col * 4 + row]);
      }
      rows.append("]");
    }
    FigureModel m2 = model();
    postView(m2, json(rows.append("]}").toString()));
    assertArrayEquals(m16, m2.state().view().worldRot(), 0);
  }

  @Test
  void aLevelMovedPastTheOtherPushesItAlongUnlessBothMoved() throws Exception {
    FigureModel m = model();
    postRender(m, json("{\"dark\": 0.1, \"bright\": 0.3}"));
    // dark alone past bright (also with bright sent back unchanged, as MATLAB does): pushed
    postRender(m, json("{\"dark\": 0.5, \"bright\": 0.3}"));
    assertEquals(0.5, m.state().render().get(0).dark());
    assertEquals(0.5, m.state().render().get(0).bright());
    postRender(m, json("{\"bright\": 0.2}"));
    assertEquals(0.2, m.state().render().get(0).dark());
    assertEquals(0.2, m.state().render().get(0).bright());
    // both moved and crossed: refused, nothing changes
    FigureState before = m.state();
    org.junit.jupiter.api.Assertions.assertThrows(
        InvalidParameterException.class,
        () -> postRender(m, json("{\"dark\": 0.9, \"bright\": 0.4}")));
    assertEquals(before.render(), m.state().render());
  }

  @Test
  void renderListsUpdateTheFirstChannelsAndAnObjectMeansChannelOne() throws Exception {
    FigureModel m = model();
    postRender(m, json("[{\"alpha\": 0.5}, {\"color\": [1, 1, 0], \"visible\": false}]"));
    assertEquals(0.5, m.state().render().get(0).alpha());
    assertArrayEquals(new double[] {1, 1, 0}, m.state().render().get(1).color());
    assertFalse(m.state().render().get(1).visible());
    assertEquals(
        m.state().volume().channelInfo().get(2).alpha(), m.state().render().get(2).alpha());
    postRender(m, json("{\"dark\": 0.2, \"color_\": [0, 1, 1]}"));
    assertEquals(0.2, m.state().render().get(0).dark());
    assertArrayEquals(new double[] {0, 1, 1}, m.state().render().get(0).color());
    assertEquals(0.5, m.state().render().get(0).alpha());
  }

  @Test
  void renderPostsAreRefusedWholeWhenAnyChannelIsBad() throws Exception {
    FigureModel m = model();
    List<ChannelParams> before = m.state().render();
    var e =
        assertThrows(
            InvalidParameterException.class,
            () -> postRender(m, json("[{\"alpha\": 0.3}, {\"dark\": 0.8, \"bright\": 0.2}]")));
    assertEquals("renderParams[1].dark", e.field());
    assertEquals(before, m.state().render());
    e =
        assertThrows(
            InvalidParameterException.class, () -> postRender(m, json("[{}, {}, {}, {}]")));
    assertTrue(e.getMessage().contains("3 channels"), e.getMessage());
    e =
        assertThrows(
            InvalidParameterException.class, () -> postRender(m, json("[{\"visible\": \"yes\"}]")));
    assertEquals("renderParams[0].visible", e.field());
    e =
        assertThrows(
            InvalidParameterException.class, () -> postRender(m, json("[{\"color_\": [1, 0]}]")));
    assertEquals("renderParams[0].color_", e.field());
    assertEquals(before, m.state().render());
  }

  @Test
  void uiValuesAreStringsWhereNoneHides() throws Exception {
    FigureModel m = model();
    postUi(m, json("{\"sidebar\": \"none\", \"planeGrid\": \"\", \"other\": 1}"));
    assertFalse(m.state().ui().isShown(UiElement.SIDEBAR));
    assertTrue(m.state().ui().isShown(UiElement.PLANE_GRID));
    assertEquals("", m.state().ui().wireValue(UiElement.PLANE_GRID));
    var e =
        assertThrows(
            InvalidParameterException.class,
            () -> postUi(m, json("{\"coordinates\": 3, \"sidebar\": \"block\"}")));
    assertEquals("uiParams.coordinates", e.field());
    assertFalse(m.state().ui().isShown(UiElement.SIDEBAR));
  }

  @Test
  void whatIsReadCanBePostedBackUnchanged() throws Exception {
    FigureModel m = model();
    postView(m, json("{\"zoom\": 0.3, \"pan\": [0.1, -0.2], \"bgColor\": [0.5, 0.5, 1]}"));
    postRender(m, json("[{\"medium\": 0.7}]"));
    FigureModel fresh = model();
    postView(fresh, ParamsJson.toJson(m.state().view()));
    postRender(fresh, ParamsJson.toJson(m.state().render()));
    postUi(fresh, ParamsJson.toJson(m.state().ui()));
    assertEquals(m.state().view(), fresh.state().view());
    assertEquals(m.state().render(), fresh.state().render());
    assertEquals(m.state().ui(), fresh.state().ui());
    assertEquals(ParamsJson.toJson(m.state().view()), ParamsJson.toJson(fresh.state().view()));
  }

  @Test
  void listenersHearAcceptedChangesOnly() throws Exception {
    FigureModel m = model();
    List<FigureModel.Change> heard = new ArrayList<>();
    m.addListener((before, now, changes) -> heard.addAll(changes));
    postView(m, json("{\"zoom\": 0.2}"));
    assertThrows(InvalidParameterException.class, () -> postView(m, json("{\"zoom\": 2}")));
    postRender(m, json("{\"alpha\": 0.2}"));
    postUi(m, json("{\"sidebar\": \"none\"}"));
    assertEquals(
        List.of(FigureModel.Change.VIEW, FigureModel.Change.RENDER, FigureModel.Change.UI), heard);
  }

  @Test
  void resetViewRestoresTheDefaultCameraAndPlane() throws Exception {
    FigureModel m = model();
    postView(m, json("{\"zoom\": 0.5, \"planeCenter\": [0, 0, 0], \"bgColor\": [1, 1, 1]}"));
    m.update(FigureState::withViewReset);
    assertEquals(0, m.state().view().zoom());
    assertArrayEquals(new double[] {4.5, 3, 1.5}, m.state().view().planeCenter());
    assertArrayEquals(new double[] {1, 1, 1}, m.state().view().bgColor());
  }

  @Test
  void renderModeIsCompositeOrMipAndRoundTrips() throws Exception {
    FigureModel m = model();
    assertEquals("composite", ParamsJson.read(m.state(), "viewParams").get("renderMode").asText());
    postView(m, json("{\"renderMode\": \"mip\", \"zoom\": 0.2}"));
    assertEquals(RenderMode.MIP, m.state().view().renderMode());
    assertEquals("mip", ParamsJson.toJson(m.state().view()).get("renderMode").asText());
    postView(m, json("{\"zoom\": 0.3}"));
    assertEquals(RenderMode.MIP, m.state().view().renderMode(), "a partial post keeps the mode");
    m.update(FigureState::withViewReset);
    assertEquals(RenderMode.MIP, m.state().view().renderMode(), "a view reset keeps the mode");
    for (String bad : new String[] {"\"max\"", "1", "null", "true", "[\"mip\"]"}) {
      InvalidParameterException e =
          assertThrows(
              InvalidParameterException.class,
              () -> postView(m, json("{\"zoom\": 0.1, \"renderMode\": " + bad + "}")));
      assertEquals("viewParams.renderMode", e.field(), bad);
      assertTrue(e.getMessage().contains("\"composite\" or \"mip\""), e.getMessage());
    }
    assertEquals(0, m.state().view().zoom(), "a refused post changes nothing");
    assertEquals(RenderMode.MIP, m.state().view().renderMode());
    postView(m, json("{\"renderMode\": \"COMPOSITE\"}"));
    assertEquals(RenderMode.COMPOSITE, m.state().view().renderMode());
    // A snapshot carries it: restored into a fresh model, the view is the same.
    postView(m, json("{\"renderMode\": \"mip\"}"));
    FigureModel fresh = model();
    JsonNode snap = json(ParamsJson.snapshot(m.state()).toString());
    fresh.update(s -> ParamsJson.restore(s, snap));
    assertEquals(m.state().view(), fresh.state().view());
  }
}
