package org.leversc.fiji.bench;

import java.util.Map;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

/**
 * docs/BENCHMARKS.md is written by several scripts and partly by hand: {@code scripts/bench}'s
 * sections, the browser view's ({@code scripts/bench-browser}), the out-of-core run spliced in from
 * its own file. Each script replaces only the sections it measured, each between its own markers,
 * and keeps every other byte of the file, so that running one never drops another's results.
 */
final class BenchmarkSections {

  /** The heading before which a section the file does not have yet goes. */
  static final String NOTES_HEADING = "## Reading these numbers";

  private BenchmarkSections() {}

  /** The opening marker of a section, with the date it was measured. */
  static String begin(String name, String date) {
    return "<!-- bench section: " + name + " (scripts/bench, " + date + ") -->";
  }

  /** The closing marker of a section. */
  static String end(String name) {
    return "<!-- /bench section: " + name + " -->";
  }

  /**
   * The file's text with each of {@code sections} (name → Markdown, in the order given) put in
   * place of its marked predecessor, or, where the file has none, before {@link #NOTES_HEADING} (at
   * the end where there is no such heading). Everything outside the sections named stays as it was.
   */
  static String merge(String text, Map<String, String> sections, String date) {
    String out = text;
    for (Map.Entry<String, String> e : sections.entrySet()) {
      String name = e.getKey();
      if (!name.matches("[a-z0-9-]+")) {
        throw new IllegalArgumentException("a section name is lower-case letters, got " + name);
      }
      String block = begin(name, date) + "\n" + e.getValue().strip() + "\n" + end(name);
      Matcher m =
          Pattern.compile(
                  Pattern.quote("<!-- bench section: " + name + " (")
                      + "[^\\n]*? -->.*?"
                      + Pattern.quote(end(name)),
                  Pattern.DOTALL)
              .matcher(out);
      if (m.find()) {
        out = out.substring(0, m.start()) + block + out.substring(m.end());
        if (m.find()) {
          throw new IllegalStateException("the file has section " + name + " twice");
        }
      } else {
        int at = out.indexOf("\n" + NOTES_HEADING);
        if (at >= 0) {
          out = out.substring(0, at + 1) + block + "\n\n" + out.substring(at + 1);
        } else {
          out =
              (out.isEmpty() || out.endsWith("\n\n") ? out : out.stripTrailing() + "\n\n") + block;
          out += "\n";
        }
      }
    }
    return out;
  }
}
