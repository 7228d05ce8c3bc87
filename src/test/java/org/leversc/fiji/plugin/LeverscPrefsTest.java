package org.leversc.fiji.plugin;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.leversc.fiji.http.OpenPolicy;
import org.leversc.fiji.volume.multires.CacheBudgets;
import org.scijava.Context;
import org.scijava.prefs.PrefService;

/** Leversc's settings are kept through SciJava's PrefService, with defaults and bad values. */
class LeverscPrefsTest {

  @TempDir Path tmp;

  private final List<Context> contexts = new ArrayList<>();
  private final List<String> warnings = new ArrayList<>();

  @BeforeEach
  void start() {
    SavedSettings.forget();
  }

  @AfterEach
  void stop() {
    contexts.forEach(Context::dispose);
    SavedSettings.forget();
    System.clearProperty(DefaultLeverscService.HEADLESS_PROPERTY);
  }

  /** A PrefService of a context of its own, as a later session would have. */
  private PrefService prefs() {
    Context c = new Context(PrefService.class);
    contexts.add(c);
    return c.service(PrefService.class);
  }

  @Test
  void nothingSavedReadsAsTheDefaults() {
    PrefService p = prefs();
    assertEquals(CacheBudgets.defaults(), CacheSettings.load(p, warnings::add));
    assertEquals(
        new OpenPolicy(OpenSettings.defaultRoots(), false), OpenSettings.load(p, warnings::add));
    assertEquals(List.of(), warnings);
    assertNull(LeverscPrefs.get(p, OpenOmeZarrCommand.LAST_KEY));
  }

  @Test
  void settingsRoundTripThroughThePrefServiceIntoTheNextSession() throws Exception {
    Path a = Files.createDirectories(tmp.resolve("a"));
    CacheBudgets b = new CacheBudgets(256L << 20, 3L << 30);
    OpenPolicy o = new OpenPolicy(List.of(a), true);
    PrefService first = prefs();
    CacheSettings.save(first, b);
    OpenSettings.save(first, o);
    assertEquals("256m", first.get(LeverscPrefs.NODE, CacheSettings.GPU_KEY, null));
    assertEquals("3g", first.get(LeverscPrefs.NODE, CacheSettings.RAM_KEY, null));

    PrefService next = prefs();
    assertEquals(b, CacheSettings.load(next, warnings::add));
    assertEquals(o, OpenSettings.load(next, warnings::add));
    assertEquals(List.of(), warnings);

    System.setProperty(DefaultLeverscService.HEADLESS_PROPERTY, "true");
    Context c = new Context(LeverscService.class);
    contexts.add(c);
    LeverscService lsc = c.service(LeverscService.class);
    assertEquals(b, lsc.cacheBudgets(), "the service starts with what was saved");
    assertEquals(o, lsc.openPolicy());
  }

  @Test
  void badStoredValuesReadAsTheDefaultsWithAWarning() {
    PrefService p = prefs();
    LeverscPrefs.put(p, CacheSettings.GPU_KEY, "lots");
    LeverscPrefs.put(p, OpenSettings.URLS_KEY, "maybe");
    assertEquals(CacheBudgets.defaults(), CacheSettings.load(p, warnings::add));
    assertFalse(OpenSettings.load(p, warnings::add).urls());
    assertEquals(2, warnings.size(), warnings.toString());
    assertTrue(warnings.get(0).contains("lots"), warnings.get(0));
    assertTrue(warnings.get(1).contains("maybe"), warnings.get(1));
  }

  @Test
  void settingsSavedInImageJsOwnPrefsAreReadOnceAndKept() {
    ij.Prefs.set(LeverscPrefs.IJ_PREFIX + CacheSettings.GPU_KEY, "128m");
    ij.Prefs.set(LeverscPrefs.IJ_PREFIX + OpenSettings.URLS_KEY, true);
    PrefService p = prefs();
    assertEquals(128L << 20, CacheSettings.load(p, warnings::add).gpuBytes());
    assertTrue(OpenSettings.load(p, warnings::add).urls());
    ij.Prefs.set(LeverscPrefs.IJ_PREFIX + CacheSettings.GPU_KEY, (String) null);
    ij.Prefs.set(LeverscPrefs.IJ_PREFIX + OpenSettings.URLS_KEY, (String) null);
    assertEquals(128L << 20, CacheSettings.load(prefs(), warnings::add).gpuBytes(), "copied over");
    LeverscPrefs.put(p, CacheSettings.GPU_KEY, "64m");
    ij.Prefs.set(LeverscPrefs.IJ_PREFIX + CacheSettings.GPU_KEY, "1g");
    assertEquals(64L << 20, CacheSettings.load(p, warnings::add).gpuBytes(), "the new ones win");
    assertEquals(List.of(), warnings);
  }

  @Test
  void aRemovedKeyStaysRemovedThoughImageJsOwnPrefsStillHoldIt() {
    ij.Prefs.set(LeverscPrefs.IJ_PREFIX + OpenOmeZarrCommand.LAST_KEY, "/old/place.zarr");
    PrefService p = prefs();
    assertEquals("/old/place.zarr", LeverscPrefs.get(p, OpenOmeZarrCommand.LAST_KEY));
    LeverscPrefs.remove(p, OpenOmeZarrCommand.LAST_KEY);
    assertNull(LeverscPrefs.get(p, OpenOmeZarrCommand.LAST_KEY), "not copied back");
    assertNull(LeverscPrefs.get(prefs(), OpenOmeZarrCommand.LAST_KEY), "nor in the next session");
    assertEquals(
        "/old/place.zarr",
        ij.Prefs.get(LeverscPrefs.IJ_PREFIX + OpenOmeZarrCommand.LAST_KEY, null),
        "IJ Prefs are left as they are");
    LeverscPrefs.put(p, OpenOmeZarrCommand.LAST_KEY, "/new/place.zarr");
    assertEquals("/new/place.zarr", LeverscPrefs.get(prefs(), OpenOmeZarrCommand.LAST_KEY));
  }
}
