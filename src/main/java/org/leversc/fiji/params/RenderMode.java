package org.leversc.fiji.params;

import java.util.Locale;

/** How a ray's samples make a pixel (SPEC §4 "Render modes", §5 {@code renderMode}). */
public enum RenderMode {
  /** Front-to-back compositing with opacity (the default). */
  COMPOSITE("composite"),
  /** Maximum intensity projection: per channel the largest transfer-function output. */
  MIP("mip");

  private final String wireName;

  RenderMode(String wireName) {
    this.wireName = wireName;
  }

  /** The name used in JSON, the macro functions and snapshots. */
  public String wireName() {
    return wireName;
  }

  /**
   * The mode of a wire name (case-insensitive).
   *
   * @throws InvalidParameterException naming {@code field} for any other value
   */
  public static RenderMode parse(String field, String name) {
    if (name != null) {
      for (RenderMode m : values()) {
        if (m.wireName.equals(name.toLowerCase(Locale.ROOT))) {
          return m;
        }
      }
    }
    throw new InvalidParameterException(
        field,
        "must be \"composite\" or \"mip\", got " + (name == null ? "null" : "\"" + name + "\""));
  }
}
