package org.leversc.fiji.params;

import java.util.ArrayList;
import java.util.Collections;
import java.util.EnumMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * The UI parameters of SPEC §5: whether each {@link UiElement} is shown. On the wire each element
 * is a string, as in the original web UI, where {@code "none"} hides it and any other value shows
 * it; the string a client sent is kept, so it reads back as sent.
 */
public final class UiParams {

  /** The elements' wire names, in wire order. */
  public static final List<String> FIELDS;

  static {
    List<String> names = new ArrayList<>();
    for (UiElement e : UiElement.values()) {
      names.add(e.wireName());
    }
    FIELDS = Collections.unmodifiableList(names);
  }

  /** The wire value a shown element reads back as by default. */
  static final String SHOWN = "block";

  /** The wire value that hides an element. */
  static final String HIDDEN = "none";

  private final Map<UiElement, String> values;

  private UiParams(Map<UiElement, String> values) {
    this.values = Collections.unmodifiableMap(new EnumMap<>(values));
  }

  /** Everything shown. */
  public static UiParams defaults() {
    Map<UiElement, String> m = new EnumMap<>(UiElement.class);
    for (UiElement e : UiElement.values()) {
      m.put(e, SHOWN);
    }
    return new UiParams(m);
  }

  /** Whether an element is shown. */
  public boolean isShown(UiElement e) {
    return !HIDDEN.equals(values.get(e));
  }

  /** These parameters with an element shown or hidden. */
  public UiParams withShown(UiElement e, boolean shown) {
    return withWireValue(e, shown ? SHOWN : HIDDEN);
  }

  /** The wire value of an element, as a client sent it. */
  String wireValue(UiElement e) {
    return values.get(e);
  }

  /** These parameters with an element's wire value. */
  UiParams withWireValue(UiElement e, String value) {
    if (value == null) {
      throw new InvalidParameterException("uiParams." + e.wireName(), "must be a string");
    }
    Map<UiElement, String> m = new EnumMap<>(values);
    m.put(e, value);
    return new UiParams(m);
  }

  /** Wire name → wire value in wire order. */
  Map<String, String> asWireMap() {
    Map<String, String> m = new LinkedHashMap<>();
    for (UiElement e : UiElement.values()) {
      m.put(e.wireName(), values.get(e));
    }
    return m;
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
    return "UiParams" + asWireMap();
  }
}
