package org.leversc.fiji.bench;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.Map;
import org.junit.jupiter.api.Test;

/** Each benchmark script replaces only its own sections of docs/BENCHMARKS.md. */
class BenchmarkSectionsTest {

  private static final String BROWSER_BEGIN =
      "<!-- browser-view benchmark: written by scripts/bench-browser -->";
  private static final String BROWSER_END = "<!-- /browser-view benchmark -->";

  private static String between(String text, String from, String to) {
    int a = text.indexOf(from);
    int b = text.indexOf(to, a);
    assertTrue(a >= 0 && b > a, "the text has " + from);
    return text.substring(a, b + to.length());
  }

  @Test
  void runningOneSectionKeepsTheBrowserSectionAndEveryOtherByte() throws Exception {
    String doc = Files.readString(Path.of("docs", "BENCHMARKS.md"));
    assertTrue(doc.contains(BenchmarkSections.end("napari")), "the file marks its sections");
    String napari = between(doc, "<!-- bench section: napari (", BenchmarkSections.end("napari"));
    String merged =
        BenchmarkSections.merge(
            doc, Map.of("napari", "## Side by side with napari\n\nnew numbers\n\n"), "2027-01-02");
    String block =
        BenchmarkSections.begin("napari", "2027-01-02")
            + "\n## Side by side with napari\n\nnew numbers\n"
            + BenchmarkSections.end("napari");
    assertEquals(doc.replace(napari, block), merged, "only the napari section changed");
    assertEquals(
        between(doc, BROWSER_BEGIN, BROWSER_END), between(merged, BROWSER_BEGIN, BROWSER_END));
    // Running it again replaces the new section, not adds one.
    assertEquals(
        merged,
        BenchmarkSections.merge(
            merged, Map.of("napari", "## Side by side with napari\n\nnew numbers"), "2027-01-02"));
  }

  @Test
  void aSectionTheFileLacksGoesBeforeTheNotesAndTheRestStays() {
    String doc =
        "# Benchmarks\n\nhead\n\n"
            + BROWSER_BEGIN
            + "\n## Browser\nfast\n"
            + BROWSER_END
            + "\n\n## Reading these numbers\n\n- notes\n";
    Map<String, String> sections = new LinkedHashMap<>();
    sections.put("table", "## Table\n\n| a |\n");
    sections.put("drag", "## Drag\n\n10 a second\n");
    String merged = BenchmarkSections.merge(doc, sections, "2027-01-02");
    assertEquals(
        "# Benchmarks\n\nhead\n\n"
            + BROWSER_BEGIN
            + "\n## Browser\nfast\n"
            + BROWSER_END
            + "\n\n"
            + BenchmarkSections.begin("table", "2027-01-02")
            + "\n## Table\n\n| a |\n"
            + BenchmarkSections.end("table")
            + "\n\n"
            + BenchmarkSections.begin("drag", "2027-01-02")
            + "\n## Drag\n\n10 a second\n"
            + BenchmarkSections.end("drag")
            + "\n\n## Reading these numbers\n\n- notes\n",
        merged);
  }

  @Test
  void aFileWithoutNotesGetsTheSectionAtItsEnd() {
    String merged = BenchmarkSections.merge("# Benchmarks\n", Map.of("play", "## Play"), "d");
    assertEquals(
        "# Benchmarks\n\n"
            + BenchmarkSections.begin("play", "d")
            + "\n## Play\n"
            + BenchmarkSections.end("play")
            + "\n",
        merged);
    assertFalse(merged.contains(BROWSER_BEGIN));
  }
}
