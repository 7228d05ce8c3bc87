package org.leversc.fiji.ui;

import java.util.Locale;

/** How the window writes values a person reads. */
final class ReadoutFormat {

  private ReadoutFormat() {}

  /** A raw value: integers as integers, others with four significant digits. */
  static String raw(double v) {
    if (v == Math.rint(v) && Math.abs(v) < 1e15) {
      return Long.toString((long) v);
    }
    return String.format(Locale.ROOT, "%.4g", v);
  }
}
