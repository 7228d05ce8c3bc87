package org.leversc.fiji.ui;

import java.awt.FontMetrics;
import java.util.ArrayList;
import java.util.List;

/**
 * Lays the readout's text out to fit the render area: its items (separated by two spaces) are
 * wrapped onto as many lines as the width needs, never cut off.
 */
final class ReadoutText {

  private ReadoutText() {}

  /**
   * The readout as label text: the plain text where it fits on one line, else HTML lines of whole
   * items, each at most {@code width} pixels wide where one item alone fits.
   */
  static String wrap(String text, FontMetrics metrics, int width) {
    if (text.isEmpty() || width <= 0 || metrics.stringWidth(text) <= width) {
      return text;
    }
    List<String> lines = lines(text, s -> metrics.stringWidth(s), width);
    StringBuilder html = new StringBuilder("<html>");
    for (int i = 0; i < lines.size(); i++) {
      if (i > 0) {
        html.append("<br>");
      }
      html.append(escape(lines.get(i)).replace(" ", "&nbsp;"));
    }
    return html.append("</html>").toString();
  }

  /** Whole items per line, greedily, each line's measured width at most {@code width}. */
  static List<String> lines(
      String text, java.util.function.ToIntFunction<String> measure, int width) {
    String[] items = text.strip().split(" {2,}");
    List<String> lines = new ArrayList<>();
    StringBuilder line = new StringBuilder();
    for (String item : items) {
      String candidate = line.length() == 0 ? " " + item + " " : line + " " + item + " ";
      if (line.length() > 0 && measure.applyAsInt(candidate) > width) {
        lines.add(line.toString());
        line = new StringBuilder(" " + item + " ");
      } else {
        line = new StringBuilder(candidate);
      }
    }
    if (line.length() > 0) {
      lines.add(line.toString());
    }
    return lines;
  }

  private static String escape(String s) {
    return s.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;");
  }
}
