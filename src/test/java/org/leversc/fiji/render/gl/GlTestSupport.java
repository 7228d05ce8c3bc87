package org.leversc.fiji.render.gl;

import static org.junit.jupiter.api.Assertions.fail;

import org.junit.jupiter.api.Assumptions;

/**
 * Opens the GL renderer for tests. Where no GL can be had the GL tests are skipped, unless the
 * system property {@code leversc.requireGL} is true (the project's test command sets it, so that CI
 * fails rather than silently skipping them).
 */
final class GlTestSupport {

  private GlTestSupport() {}

  static boolean required() {
    return Boolean.getBoolean("leversc.requireGL");
  }

  static GlRenderer open() {
    try {
      return new GlRenderer();
    } catch (GlUnavailableException e) {
      if (required()) {
        fail("GL required but unavailable: " + e.getMessage(), e);
      }
      Assumptions.abort("no GL here: " + e.getMessage());
      return null;
    }
  }
}
