package org.leversc.fiji.math;

import java.util.Arrays;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * A channel's colour map (SPEC §4 "Colour maps and gamma"): the colour of a sample as a function of
 * its intensity i in [0, 1] (after gamma). {@code "solid"} is the channel's own colour throughout;
 * every other map is a table of {@value #SIZE} RGB entries, entry k at i = k / 255, read between
 * entries by linear interpolation (the GL raycaster's lookup texture filters the same way). Named
 * maps are built once; {@link #custom} carries a table from elsewhere (an ImageJ LUT). Immutable.
 */
public final class ColorMap {

  /** Entries per table. */
  public static final int SIZE = 256;

  /** The wire name of the default map: the channel's colour throughout. */
  public static final String SOLID = "solid";

  /** The wire name a {@link #custom} map is read back as, unless it is given another. */
  public static final String CUSTOM = "custom";

  public static final ColorMap SOLID_MAP = new ColorMap(SOLID, null);

  private static final Map<String, ColorMap> NAMED = new LinkedHashMap<>();

  static {
    NAMED.put(SOLID, SOLID_MAP);
    ramp("grays", 1, 1, 1);
    ramp("red", 1, 0, 0);
    ramp("green", 0, 1, 0);
    ramp("blue", 0, 0, 1);
    ramp("cyan", 0, 1, 1);
    ramp("magenta", 1, 0, 1);
    ramp("yellow", 1, 1, 0);
    // Black through violet, red, orange and yellow to white, as the microscopist's "fire".
    NAMED.put(
        "fire",
        new ColorMap(
            "fire",
            piecewise(
                new double[][] {
                  {0, 0, 0, 0},
                  {0.12, 0.05, 0, 0.45},
                  {0.25, 0.35, 0, 0.8},
                  {0.4, 0.7, 0, 0.55},
                  {0.5, 0.85, 0.1, 0.2},
                  {0.62, 1, 0.35, 0},
                  {0.8, 1, 0.75, 0},
                  {0.92, 1, 1, 0.35},
                  {1, 1, 1, 1}
                })));
    NAMED.put("viridis", new ColorMap("viridis", hex(ColorMapTables.VIRIDIS)));
    NAMED.put("magma", new ColorMap("magma", hex(ColorMapTables.MAGMA)));
  }

  /** The names {@link #named} knows, in the order a chooser lists them. */
  public static List<String> names() {
    return List.copyOf(NAMED.keySet());
  }

  private final String name;
  private final float[] table; // SIZE × RGB, null for solid

  private ColorMap(String name, float[] table) {
    this.name = name;
    this.table = table;
  }

  /**
   * The named map (case-insensitive).
   *
   * @throws IllegalArgumentException naming the maps there are, where there is none of that name
   */
  public static ColorMap named(String name) {
    ColorMap m = name == null ? null : NAMED.get(name.toLowerCase(java.util.Locale.ROOT));
    if (m == null) {
      throw new IllegalArgumentException(
          "must be one of " + String.join(", ", NAMED.keySet()) + ", got \"" + name + "\"");
    }
    return m;
  }

  /**
   * A map from a table of {@value #SIZE} entries of r, g, b in [0, 1] (e.g. an ImageJ LUT's).
   *
   * @param name what the map reads back as on the wire
   * @param rgb SIZE × 3 values, entry after entry
   */
  public static ColorMap custom(String name, float[] rgb) {
    if (rgb.length != 3 * SIZE) {
      throw new IllegalArgumentException(
          "a colour map has " + SIZE + " RGB entries, got " + rgb.length + " values");
    }
    for (float v : rgb) {
      if (!(v >= 0 && v <= 1)) {
        throw new IllegalArgumentException("colour map values must be in [0, 1], got " + v);
      }
    }
    return new ColorMap(name, rgb.clone());
  }

  public String name() {
    return name;
  }

  /** Whether this is {@code "solid"}: the channel's colour at every intensity. */
  public boolean isSolid() {
    return table == null;
  }

  /** The table, SIZE × RGB (a copy), or null for solid. */
  public float[] table() {
    return table == null ? null : table.clone();
  }

  /**
   * The colour at intensity i: {@code solid} where this is the solid map, else the table read by
   * linear interpolation at i·255 (i clamped to [0, 1]).
   */
  public double[] color(double i, double[] solid) {
    if (table == null) {
      return solid.clone();
    }
    double x = Math.max(0, Math.min(1, i)) * (SIZE - 1);
    int k = Math.min((int) x, SIZE - 2);
    double f = x - k;
    double[] out = new double[3];
    for (int c = 0; c < 3; c++) {
      double a = table[3 * k + c];
      double b = table[3 * (k + 1) + c];
      out[c] = a + (b - a) * f;
    }
    return out;
  }

  /**
   * Whether a 256-entry table (ImageJ LUT bytes, one array per component) is a single ramp from
   * black to one colour (k·colour/255 at entry k, to within one level), which a channel shows as
   * its solid colour.
   */
  public static boolean isRamp(byte[] r, byte[] g, byte[] b) {
    int n = r.length;
    if (n != SIZE || g.length != n || b.length != n) {
      return false;
    }
    int[] top = {r[n - 1] & 0xff, g[n - 1] & 0xff, b[n - 1] & 0xff};
    byte[][] comps = {r, g, b};
    for (int c = 0; c < 3; c++) {
      for (int k = 0; k < n; k++) {
        double expect = top[c] * k / (double) (n - 1);
        if (Math.abs((comps[c][k] & 0xff) - expect) > 1.01) {
          return false;
        }
      }
    }
    return true;
  }

  private static void ramp(String name, double r, double g, double b) {
    NAMED.put(name, new ColorMap(name, piecewise(new double[][] {{0, 0, 0, 0}, {1, r, g, b}})));
  }

  /** A table through control points {at, r, g, b}, linear between them, rounded to 8 bits. */
  private static float[] piecewise(double[][] points) {
    float[] t = new float[3 * SIZE];
    for (int k = 0; k < SIZE; k++) {
      double x = k / (double) (SIZE - 1);
      int p = 0;
      while (p < points.length - 2 && x > points[p + 1][0]) {
        p++;
      }
      double[] a = points[p];
      double[] b = points[p + 1];
      double f = (x - a[0]) / (b[0] - a[0]);
      for (int c = 0; c < 3; c++) {
        double v = a[c + 1] + (b[c + 1] - a[c + 1]) * f;
        t[3 * k + c] = Math.round(v * 255) / 255f;
      }
    }
    return t;
  }

  private static float[] hex(String s) {
    float[] t = new float[3 * SIZE];
    for (int i = 0; i < t.length; i++) {
      t[i] = Integer.parseInt(s.substring(2 * i, 2 * i + 2), 16) / 255f;
    }
    return t;
  }

  @Override
  public boolean equals(Object o) {
    return o instanceof ColorMap m && name.equals(m.name) && Arrays.equals(table, m.table);
  }

  @Override
  public int hashCode() {
    return name.hashCode() * 31 + Arrays.hashCode(table);
  }

  @Override
  public String toString() {
    return name;
  }
}
