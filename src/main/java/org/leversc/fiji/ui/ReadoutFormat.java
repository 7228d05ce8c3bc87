package org.leversc.fiji.ui;

import java.util.Locale;

/** How the window writes values a person reads. */
final class ReadoutFormat {

  private ReadoutFormat() {}

  /** A raw value: integers as integers, others with six significant digits. */
  static String raw(double v) {
    if (v == Math.rint(v) && Math.abs(v) < 1e15) {
      return Long.toString((long) v);
    }
    // Six digits: a float channel's 16-bit step is its range / 65535, finer than four digits
    // show (213.47 would read 213.5).
    if (Math.abs(v) >= 1e-4 && Math.abs(v) < 1e7) {
      return new java.math.BigDecimal(v)
          .round(new java.math.MathContext(6))
          .stripTrailingZeros()
          .toPlainString();
    }
    return String.format(Locale.ROOT, "%.6g", v);
  }
}
