package org.leversc.fiji.params;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.leversc.fiji.render.TestScenes;
import org.leversc.fiji.volume.LoadOptions;
import org.leversc.fiji.volume.Volume;
import org.leversc.fiji.volume.VolumeLoader;
import org.leversc.fiji.volume.multires.FakePyramid;

/** {@code viewParams.level} on the wire (SPEC §5, §2a) and the levels an image has. */
class ViewLevelTest {

  private static final Volume VOLUME =
      VolumeLoader.load(
          TestScenes.function(10, 7, 4, 1, 2, new double[] {1, 1, 1}, (t, c, x, y, z) -> x / 9.0),
          LoadOptions.DEFAULT);

  private static FigureModel model() {
    return new FigureModel(FigureState.of(VOLUME));
  }

  private static void postView(FigureModel m, String json) {
    JsonNode j = ParamsJson.parse(json);
    m.update(s -> ParamsJson.merge(s, "viewParams", j));
  }

  private static JsonNode level(FigureModel m) {
    return ParamsJson.read(m.state(), "viewParams").get("level");
  }

  @Test
  void levelReadsAutoByDefaultAndAcceptsAutoOrZeroForAnInCoreImage() {
    FigureModel m = model();
    assertEquals("\"auto\"", level(m).toString());
    postView(m, "{\"level\": 0, \"zoom\": 0.2}");
    assertEquals(0, m.state().view().level());
    assertEquals("0", level(m).toString(), "GET writes the integer back");
    postView(m, "{\"zoom\": 0.3}");
    assertEquals(0, m.state().view().level(), "a POST without level keeps it");
    postView(m, "{\"level\": \"auto\"}");
    assertTrue(m.state().view().autoLevel());
    postView(m, "{\"level\": \"AUTO\"}");
    assertTrue(m.state().view().autoLevel(), "as renderMode, the word's case does not matter");
  }

  @Test
  void badLevelsAreRefusedNamingTheFieldAndChangeNothing() {
    FigureModel m = model();
    for (String bad :
        new String[] {"1", "7", "-1", "-2", "0.5", "\"fine\"", "null", "true", "[0]"}) {
      InvalidParameterException e =
          assertThrows(
              InvalidParameterException.class,
              () -> postView(m, "{\"zoom\": 0.4, \"level\": " + bad + "}"),
              bad);
      assertEquals("viewParams.level", e.field(), bad);
      assertTrue(e.getMessage().contains("\"auto\""), e.getMessage());
    }
    assertEquals(0, m.state().view().zoom(), "a refused post changes nothing");
    assertTrue(m.state().view().autoLevel());
    InvalidParameterException e =
        assertThrows(InvalidParameterException.class, () -> postView(m, "{\"level\": 1}"));
    assertTrue(e.getMessage().contains("one resolution level"), e.getMessage());
  }

  @Test
  void aMultiresolutionImageAllowsEachOfItsLevels() {
    FakePyramid p = new FakePyramid("p", 100, 60, 20, 3);
    FigureState s =
        FigureState.of(VOLUME)
            .withImage(VOLUME, new FigureState.ImageLink("p", p), p.resolutionLevels());
    ViewParams v = s.view();
    ImageLevels.requireValid(v.withLevel(2), s);
    ImageLevels.requireValid(v.withLevel(ViewParams.LEVEL_AUTO), s);
    InvalidParameterException e =
        assertThrows(
            InvalidParameterException.class, () -> ImageLevels.requireValid(v.withLevel(3), s));
    assertEquals("viewParams.level", e.field());
    assertTrue(e.getMessage().contains("0 to 2"), e.getMessage());
    FigureState inCore = FigureState.of(VOLUME);
    assertThrows(
        InvalidParameterException.class, () -> ImageLevels.requireValid(v.withLevel(1), inCore));
    assertThrows(InvalidParameterException.class, () -> v.withLevel(-2).validate(1));
  }

  @Test
  void snapshotsCarryTheLevel() {
    FigureModel m = model();
    postView(m, "{\"level\": 0}");
    JsonNode snap = ParamsJson.parse(ParamsJson.snapshot(m.state()).toString());
    assertEquals("0", snap.get("viewParams").get("level").toString());
    FigureModel fresh = model();
    fresh.update(s -> ParamsJson.restore(s, snap));
    assertEquals(0, fresh.state().view().level());
    assertEquals(m.state().view(), fresh.state().view());
  }

  @Test
  void levelsAreTheOriginalGridInCoreAndEachLevelForAMultiresolutionSource() {
    assertEquals(List.of(), ImageLevels.of(FigureState.empty()));
    assertEquals(1, ImageLevels.count(FigureState.empty()));
    List<int[]> inCore = ImageLevels.of(FigureState.of(VOLUME));
    assertEquals(1, inCore.size());
    assertArrayEquals(new int[] {10, 7, 4}, inCore.get(0));
    FakePyramid p = new FakePyramid("p", 100, 60, 20, 3);
    FigureState s =
        FigureState.of(VOLUME)
            .withImage(VOLUME, new FigureState.ImageLink("p", p), p.resolutionLevels());
    List<int[]> levels = ImageLevels.of(s);
    assertEquals(3, levels.size());
    assertArrayEquals(new int[] {100, 60, 20}, levels.get(0));
    assertArrayEquals(new int[] {25, 15, 5}, levels.get(2));
    assertEquals(3, ImageLevels.count(s));
  }
}
