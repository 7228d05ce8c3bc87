package org.leversc.fiji.launcher;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.leversc.fiji.http.OpenPolicy;
import org.leversc.fiji.volume.multires.CacheBudgets;

/** {@code leverjs}'s options for multiresolution images (SPEC §2a, §8). */
class LeverjsOptionsTest {

  @TempDir Path tmp;

  @Test
  void withoutTheFlagsNothingMayBeOpenedAndTheBudgetsAreTheDefaults() {
    Leverjs.Options o = Leverjs.Options.parse(new String[] {"--port=3005"});
    assertEquals(OpenPolicy.NONE, o.openPolicy());
    assertFalse(o.openPolicy().allowsAny());
    assertEquals(CacheBudgets.defaults(), o.budgets());
  }

  @Test
  void theWindowIsAskedForAndHeadlessWins() {
    assertFalse(Leverjs.Options.parse(new String[] {"--port=3001", "--title=figure 1"}).window());
    assertTrue(Leverjs.Options.parse(new String[] {"--window"}).window());
    assertFalse(Leverjs.Options.parse(new String[] {"--window", "--headless"}).window());
  }

  @Test
  void rootsUrlsAndBudgetsAreParsed() throws Exception {
    Path a = Files.createDirectories(tmp.resolve("a"));
    Path b = Files.createDirectories(tmp.resolve("b"));
    Leverjs.Options o =
        Leverjs.Options.parse(
            new String[] {
              "--open-roots=" + a + "," + b, "--open-urls", "--gpu-cache=256m", "--ram-cache=2G"
            });
    assertEquals(List.of(a, b), o.openPolicy().roots());
    assertTrue(o.openPolicy().urls());
    assertEquals(256L << 20, o.budgets().gpuBytes());
    assertEquals(2L << 30, o.budgets().ramBytes());
    Leverjs.Options one = Leverjs.Options.parse(new String[] {"--ram-cache=512k"});
    assertEquals(CacheBudgets.DEFAULT_GPU_BYTES, one.budgets().gpuBytes(), "the other default");
    assertEquals(512L << 10, one.budgets().ramBytes());
    assertEquals(OpenPolicy.DEFAULT_URL_OPEN_BYTES, o.openPolicy().urlOpenBytes(), "the default");
    Leverjs.Options bytes =
        Leverjs.Options.parse(new String[] {"--open-urls", "--open-url-bytes=64m"});
    assertEquals(64L << 20, bytes.openPolicy().urlOpenBytes());
  }

  @Test
  void badValuesNameTheFlag() throws Exception {
    Path file = Files.writeString(tmp.resolve("f"), "x");
    String[][] bad = {
      {"--gpu-cache=lots", "--gpu-cache"},
      {"--gpu-cache=0", "--gpu-cache"},
      {"--ram-cache=-1g", "--ram-cache"},
      {"--ram-cache", "--ram-cache"},
      {"--open-url-bytes=0", "--open-url-bytes"},
      {"--open-url-bytes=much", "--open-url-bytes"},
      {"--open-roots=" + tmp.resolve("missing"), "--open-roots"},
      {"--open-roots=" + file, "--open-roots"},
      {"--open-roots=", "--open-roots"},
      {"--open-urls=ftp://example.org/", "--open-urls"},
      {"--open-urls=a.org,,b.org", "--open-urls"},
      {"--open-urls=https://example.org/?q", "--open-urls"},
    };
    for (String[] c : bad) {
      IllegalArgumentException e =
          assertThrows(
              IllegalArgumentException.class, () -> Leverjs.Options.parse(new String[] {c[0]}));
      assertTrue(e.getMessage().startsWith(c[1]), c[0] + ": " + e.getMessage());
    }
  }
}
