package org.leversc.fiji.params;

import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * The UI parameters of SPEC §5: one string per element, as in the original web UI, where {@code
 * "none"} hides the element and any other value shows it.
 */
public final class UiParams {

  /** The elements, in wire order. */
  public static final List<String> FIELDS =
      List.of(
          "sidebar", "webToolbar", "clockButton", "planeGrid", "coordinates", "scaleBar", "axes");

  /** The value a shown element reads back as by default. */
  public static final String SHOWN = "block";

  public static final String HIDDEN = "none";

  private final Map<String, String> values;

  private UiParams(Map<String, String> values) {
    this.values = Map.copyOf(values);
  }

  /** Everything shown. */
  public static UiParams defaults() {
    Map<String, String> m = new LinkedHashMap<>();
    for (String f : FIELDS) {
      m.put(f, SHOWN);
    }
    return new UiParams(m);
  }

  /** The raw value of a field. */
  public String get(String field) {
    requireField(field);
    return values.get(field);
  }

  public boolean isShown(String field) {
    return !HIDDEN.equals(get(field));
  }

  public UiParams with(String field, String value) {
    requireField(field);
    if (value == null) {
      throw new InvalidParameterException("uiParams." + field, "must be a string");
    }
    Map<String, String> m = new LinkedHashMap<>(values);
    m.put(field, value);
    return new UiParams(m);
  }

  /** Field → value in wire order. */
  public Map<String, String> asMap() {
    Map<String, String> m = new LinkedHashMap<>();
    for (String f : FIELDS) {
      m.put(f, values.get(f));
    }
    return m;
  }

  private static void requireField(String field) {
    if (!FIELDS.contains(field)) {
      throw new IllegalArgumentException("no UI element named " + field);
    }
  }

  @Override
  public boolean equals(Object o) {
    return o instanceof UiParams u && values.equals(u.values);
  }

  @Override
  public int hashCode() {
    return values.hashCode();
  }

  @Override
  public String toString() {
    return "UiParams" + asMap();
  }
}
