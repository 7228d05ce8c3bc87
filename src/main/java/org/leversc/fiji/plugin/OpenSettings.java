package org.leversc.fiji.plugin;

import java.nio.file.Files;
import java.nio.file.InvalidPathException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.function.Consumer;
import org.leversc.fiji.http.OpenPolicy;
import org.scijava.prefs.PrefService;

/**
 * What a Fiji figure's {@code POST /open} may open (SPEC §2a), as ImageJ keeps it between sessions
 * ({@link LeverscPrefs}, beside {@link CacheSettings}): directories, by default the user's home,
 * and whether http(s) URLs may be opened, by default not. Fiji has no command line for {@code
 * leverjs}'s {@code --open-roots} and {@code --open-urls}; Plugins › Leversc Open Settings… writes
 * these instead.
 */
final class OpenSettings {

  static final String ROOTS_KEY = "openRoots";
  static final String URLS_KEY = "openUrls";

  private OpenSettings() {}

  /** The directories opened when nothing was saved: the user's home. */
  static List<Path> defaultRoots() {
    return List.of(Path.of(System.getProperty("user.home")));
  }

  /**
   * The saved policy, the defaults where nothing was saved. A saved directory that is gone (or not
   * a directory) is left out, and a saved URL switch that is neither true nor false reads as false,
   * each with a warning.
   */
  static OpenPolicy load(PrefService prefs, Consumer<String> warn) {
    String saved = LeverscPrefs.get(prefs, ROOTS_KEY);
    List<Path> roots = saved == null ? defaultRoots() : existing(saved, warn);
    String urls = LeverscPrefs.get(prefs, URLS_KEY);
    boolean u = "true".equals(urls);
    if (urls != null && !u && !"false".equals(urls)) {
      warn.accept("Leversc open settings: URLs saved as \"" + urls + "\", not true or false: off");
    }
    return new OpenPolicy(roots, u);
  }

  private static List<Path> existing(String commaSeparated, Consumer<String> warn) {
    List<Path> out = new ArrayList<>();
    for (String part : commaSeparated.split(",")) {
      String p = part.trim();
      if (p.isEmpty()) {
        continue;
      }
      try {
        Path dir = Path.of(p);
        if (Files.isDirectory(dir)) {
          out.add(dir);
          continue;
        }
      } catch (InvalidPathException e) {
        // reported below
      }
      warn.accept("Leversc open settings: " + p + " is not a directory (any more): left out");
    }
    return out;
  }

  /** Keeps the policy for the next session (and for figures opened from now on). */
  static void save(PrefService prefs, OpenPolicy p) {
    LeverscPrefs.put(prefs, ROOTS_KEY, format(p.roots()));
    LeverscPrefs.put(prefs, URLS_KEY, Boolean.toString(p.urls()));
  }

  /** Roots as the settings and {@code --open-roots} write them: comma-separated. */
  static String format(List<Path> roots) {
    return String.join(",", roots.stream().map(Path::toString).toList());
  }

  /**
   * Roots typed into a field: comma-separated existing directories, or nothing (no paths).
   *
   * @throws IllegalArgumentException naming one that is not a directory
   */
  static List<Path> parse(String text) {
    if (text.isBlank()) {
      return List.of();
    }
    try {
      return OpenPolicy.parseRoots(text.trim());
    } catch (IllegalArgumentException e) {
      throw new IllegalArgumentException(e.getMessage().replace("--open-roots", "open roots"), e);
    }
  }
}
