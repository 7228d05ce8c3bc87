package org.leversc.fiji.params;

/**
 * What of the volume a frame draws relative to the sampling plane (SPEC §4, {@code
 * viewParams.clipMode}); on the wire the number {@link #code()}.
 */
public enum ClipMode {
  /** Everything. */
  OFF,
  /** Only what lies behind the sampling plane, as seen from the camera. */
  BEHIND_PLANE,
  /** Only the slice where the plane cuts the volume. */
  SLICE;

  /** The number of this mode on the wire (0, 1, 2) and in the shader's {@code uClipMode}. */
  public int code() {
    return ordinal();
  }

  /** The mode after this one, cycling (the window's C key). */
  public ClipMode next() {
    return values()[(ordinal() + 1) % values().length];
  }

  /**
   * The mode of a wire number.
   *
   * @throws InvalidParameterException naming {@code field} for any number but 0, 1 or 2
   */
  public static ClipMode ofCode(String field, int code) {
    if (code < 0 || code >= values().length) {
      throw new InvalidParameterException(field, "must be 0, 1 or 2, got " + code);
    }
    return values()[code];
  }
}
