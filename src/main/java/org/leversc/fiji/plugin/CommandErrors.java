package org.leversc.fiji.plugin;

import ij.IJ;
import org.scijava.log.LogService;

/** How the Leversc commands say what went wrong: to the log, and in a dialog where one can show. */
final class CommandErrors {

  private CommandErrors() {}

  /**
   * Logs {@code msg} as an error (where the context has a log) and shows it in ImageJ's error
   * dialog unless the figures are headless or ImageJ has no window.
   */
  static void report(LeverscService leversc, LogService log, String msg) {
    if (log != null) {
      log.error(msg);
    }
    if (!leversc.isHeadless() && IJ.getInstance() != null) {
      IJ.error("Leversc Viewer", msg);
    }
  }
}
