package org.leversc.fiji.plugin;

import java.util.Locale;
import java.util.function.Consumer;
import org.leversc.fiji.volume.multires.CacheBudgets;
import org.scijava.prefs.PrefService;

/**
 * The brick caches' budgets as Fiji keeps them between sessions ({@link LeverscPrefs}, as sizes
 * such as {@code 256m}): what Plugins › Leversc Cache Settings… writes and the service reads at
 * start.
 */
final class CacheSettings {

  static final String GPU_KEY = "gpuCache";
  static final String RAM_KEY = "ramCache";

  private CacheSettings() {}

  /** The saved budgets, the defaults for any not saved (or saved unreadably, with a warning). */
  static CacheBudgets load(PrefService prefs, Consumer<String> warn) {
    CacheBudgets b = CacheBudgets.defaults();
    String gpu = LeverscPrefs.get(prefs, GPU_KEY);
    String ram = LeverscPrefs.get(prefs, RAM_KEY);
    try {
      if (gpu != null && !gpu.isEmpty()) {
        b = b.withGpuBytes(CacheBudgets.parseBytes(gpu));
      }
      if (ram != null && !ram.isEmpty()) {
        b = b.withRamBytes(CacheBudgets.parseBytes(ram));
      }
    } catch (IllegalArgumentException e) {
      warn.accept("Leversc cache settings ignored: " + e.getMessage());
    }
    return b;
  }

  /** Keeps the budgets for the next session. */
  static void save(PrefService prefs, CacheBudgets b) {
    LeverscPrefs.put(prefs, GPU_KEY, format(b.gpuBytes()));
    LeverscPrefs.put(prefs, RAM_KEY, format(b.ramBytes()));
  }

  /** A size as {@link CacheBudgets#parseBytes} reads it, in the largest unit that holds it. */
  static String format(long bytes) {
    String[] units = {"t", "g", "m", "k"};
    int[] shifts = {40, 30, 20, 10};
    for (int i = 0; i < units.length; i++) {
      long unit = 1L << shifts[i];
      if (bytes % unit == 0) {
        return (bytes / unit) + units[i];
      }
    }
    return Long.toString(bytes);
  }

  /**
   * Parses a size typed into a field.
   *
   * @throws IllegalArgumentException naming the field
   */
  static long parse(String field, String text) {
    try {
      return CacheBudgets.parseBytes(text.toLowerCase(Locale.ROOT));
    } catch (IllegalArgumentException e) {
      throw new IllegalArgumentException(field + ": " + e.getMessage());
    }
  }
}
