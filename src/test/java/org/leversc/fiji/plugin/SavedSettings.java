package org.leversc.fiji.plugin;

import org.scijava.Context;
import org.scijava.prefs.PrefService;

/**
 * Leversc's saved settings for tests: the build keeps SciJava's preferences in its own folder (the
 * {@code java.util.prefs.userRoot} surefire sets), and tests start and end with none saved.
 */
final class SavedSettings {

  private static final String[] KEYS = {
    CacheSettings.GPU_KEY,
    CacheSettings.RAM_KEY,
    OpenSettings.ROOTS_KEY,
    OpenSettings.URLS_KEY,
    OpenOmeZarrCommand.LAST_KEY
  };

  private SavedSettings() {}

  /** As if nothing was ever saved, here or in IJ Prefs (kept in memory until ImageJ quits). */
  static void forget() {
    Context c = new Context(PrefService.class);
    try {
      c.service(PrefService.class).clear(LeverscPrefs.NODE);
    } finally {
      c.dispose();
    }
    for (String k : KEYS) {
      ij.Prefs.set(LeverscPrefs.IJ_PREFIX + k, (String) null); // null removes the key
    }
  }
}
