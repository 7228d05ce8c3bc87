package org.leversc.fiji.plugin;

import ij.Prefs;
import java.util.Locale;
import java.util.function.Consumer;
import org.leversc.fiji.volume.multires.CacheBudgets;

/**
 * The brick caches' budgets as ImageJ keeps them between sessions (IJ Prefs, as sizes such as
 * {@code 256m}): what Plugins › Leversc Cache Settings… writes and the service reads at start.
 */
final class CacheSettings {

  static final String GPU_KEY = "leversc.gpuCache";
  static final String RAM_KEY = "leversc.ramCache";

  private CacheSettings() {}

  /** The saved budgets, the defaults for any not saved (or saved unreadably, with a warning). */
  static CacheBudgets load(Consumer<String> warn) {
    CacheBudgets b = CacheBudgets.defaults();
    String gpu = Prefs.get(GPU_KEY, "");
    String ram = Prefs.get(RAM_KEY, "");
    try {
      if (!gpu.isEmpty()) {
        b = b.withGpuBytes(CacheBudgets.parseBytes(gpu));
      }
      if (!ram.isEmpty()) {
        b = b.withRamBytes(CacheBudgets.parseBytes(ram));
      }
    } catch (IllegalArgumentException e) {
      warn.accept("Leversc cache settings ignored: " + e.getMessage());
    }
    return b;
  }

  /** Keeps the budgets for the next session. */
  static void save(CacheBudgets b) {
    Prefs.set(GPU_KEY, format(b.gpuBytes()));
    Prefs.set(RAM_KEY, format(b.ramBytes()));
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
