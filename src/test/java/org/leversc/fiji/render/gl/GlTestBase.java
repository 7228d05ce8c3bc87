package org.leversc.fiji.render.gl;

import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.leversc.fiji.render.CpuRenderer;
import org.leversc.fiji.render.Frame;

/** One GL renderer and one CPU reference per test class, and the shared tolerance check. */
abstract class GlTestBase {

  static GlRenderer gl;
  static CpuRenderer cpu;

  @BeforeAll
  static void openRenderers() {
    gl = GlTestSupport.open();
    cpu = new CpuRenderer();
  }

  @AfterAll
  static void closeRenderers() {
    if (gl != null) {
      gl.close();
    }
    if (cpu != null) {
      cpu.close();
    }
  }

  /** Whether two frames agree within the tolerance of {@link GlRendererMatchesCpuTest}. */
  static boolean within(Frame a, Frame b) {
    double[] d = a.difference(b);
    return d[0] <= GlRendererMatchesCpuTest.MEAN_LEVELS
        && d[1] <= GlRendererMatchesCpuTest.P99_LEVELS;
  }
}
