package org.leversc.fiji.plugin;

import org.scijava.prefs.PrefService;

/**
 * Where Leversc keeps its settings between sessions: SciJava's {@link PrefService} (the context's,
 * so Fiji keeps them with its other preferences), under one node for every Leversc key. Earlier
 * versions kept them in ImageJ's own preferences (IJ Prefs, {@code leversc.} + key): a key the
 * PrefService does not hold yet is read from there once and copied over, so saved settings survive
 * the move.
 */
final class LeverscPrefs {

  /** The node the keys are kept under. */
  static final Class<?> NODE = LeverscService.class;

  /** IJ Prefs keys of earlier versions: this prefix and the key. */
  static final String IJ_PREFIX = "leversc.";

  private LeverscPrefs() {}

  /** The saved value of a key, or null where none was saved (here or in IJ Prefs). */
  static String get(PrefService prefs, String key) {
    String v = prefs.get(NODE, key, null);
    if (v == null) {
      String old = ij.Prefs.get(IJ_PREFIX + key, null);
      if (old != null) {
        prefs.put(NODE, key, old);
        v = old;
      }
    }
    return v;
  }

  /** Keeps a value for the next session. */
  static void put(PrefService prefs, String key, String value) {
    prefs.put(NODE, key, value);
  }

  /** Forgets a key (as if it was never saved; IJ Prefs are left as they are). */
  static void remove(PrefService prefs, String key) {
    prefs.remove(NODE, key);
  }
}
