package org.leversc.fiji.render.gl;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;

class ShaderSourceTest {

  @Test
  void addsTheVersionAndInlinesIncludesWithLineDirectives() {
    ShaderSource s = ShaderSource.load("shaders/test/includes.frag");
    String[] lines = s.text().split("\n");
    assertEquals(ShaderSource.VERSION, lines[0]);
    assertEquals("#line 1 0", lines[1]);
    assertEquals("// line 1", lines[2]);
    assertEquals("#line 1 1", lines[3]);
    assertEquals("float fromPart = 1.0;", lines[4]);
    // back in the main file at its line 3
    int back = List.of(lines).indexOf("float afterInclude = 2.0;");
    assertEquals("#line 3 0", lines[back - 1]);
    assertEquals(List.of("shaders/test/includes.frag", "shaders/test/parts/part.glsl"), s.files());
  }

  @Test
  void mapsCompilerLogLocationsToFiles() {
    ShaderSource s = ShaderSource.load("shaders/test/includes.frag");
    assertEquals(
        "shaders/test/parts/part.glsl:1(7): error: boom", s.describeLog("1:1(7): error: boom"));
    assertEquals(
        "shaders/test/includes.frag:3 : error C1008: bad",
        s.describeLog("0(3) : error C1008: bad"));
    assertEquals(
        "ERROR: shaders/test/includes.frag:3: 'x' : undeclared",
        s.describeLog("ERROR: 0:3: 'x' : undeclared"));
  }

  @Test
  void refusesCyclesMissingFilesAndOwnVersionLines() {
    ShaderException cycle =
        assertThrows(ShaderException.class, () -> ShaderSource.load("shaders/test/cycle_a.glsl"));
    assertTrue(cycle.getMessage().contains("cycle"), cycle.getMessage());
    ShaderException missing =
        assertThrows(ShaderException.class, () -> ShaderSource.load("shaders/test/missing.frag"));
    assertTrue(missing.getMessage().contains("shaders/test/missing.frag:1"), missing.getMessage());
    assertTrue(missing.getMessage().contains("not_there.glsl"), missing.getMessage());
    ShaderException version =
        assertThrows(ShaderException.class, () -> ShaderSource.load("shaders/test/versioned.frag"));
    assertTrue(version.getMessage().contains("versioned.frag:1"), version.getMessage());
  }

  @Test
  void theProductShadersLoad() {
    assertTrue(
        ShaderSource.load(GlRaycaster.FRAGMENT).files().contains("shaders/common/transfer.glsl"));
    ShaderSource.load(GlRaycaster.VERTEX);
  }
}
