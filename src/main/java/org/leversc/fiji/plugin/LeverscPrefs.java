package org.leversc.fiji.plugin;

import org.scijava.prefs.PrefService;

/**
 * Where Leversc keeps its settings between sessions: SciJava's {@link PrefService} (the context's,
 * so Fiji keeps them with its other preferences), under one node for every Leversc key. Earlier
 * versions kept them in ImageJ's own preferences (IJ Prefs, {@code leversc.} + key): a key the
 * PrefService does not hold yet is read from there once and copied over, so saved settings survive
 * the move; a key removed here is not copied over again.
 */
final class LeverscPrefs {

  /** The node the keys are kept under. */
  static final Class<?> NODE = LeverscService.class;

  /** IJ Prefs keys of earlier versions: this prefix and the key. */
  static final String IJ_PREFIX = "leversc.";

  /**
   * Under {@link #NODE}, this prefix and a key mark that key's IJ Prefs value as read (or the key
   * as removed): it is never copied over again, so a removed key stays removed.
   */
  static final String IJ_READ_PREFIX = "ij-prefs-read.";

  private LeverscPrefs() {}

  /** The saved value of a key, or null where none was saved (here or in IJ Prefs). */
  static String get(PrefService prefs, String key) {
    String v = prefs.get(NODE, key, null);
    if (v == null && prefs.get(NODE, IJ_READ_PREFIX + key, null) == null) {
      String old = ij.Prefs.get(IJ_PREFIX + key, null);
      if (old != null) {
        prefs.put(NODE, key, old);
        prefs.put(NODE, IJ_READ_PREFIX + key, "true");
        v = old;
      }
    }
    return v;
  }

  /** Keeps a value for the next session. */
  static void put(PrefService prefs, String key, String value) {
    prefs.put(NODE, key, value);
  }

  /**
   * Forgets a key: it reads as never saved from now on, also in later sessions. IJ Prefs are left
   * as they are (earlier versions may still read them), but their value is not copied over again.
   */
  static void remove(PrefService prefs, String key) {
    prefs.remove(NODE, key);
    prefs.put(NODE, IJ_READ_PREFIX + key, "true");
  }
}
