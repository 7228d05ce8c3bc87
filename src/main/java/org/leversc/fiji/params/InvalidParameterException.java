package org.leversc.fiji.params;

/** A parameter update was refused; the message names the field. Nothing was changed. */
public final class InvalidParameterException extends IllegalArgumentException {

  private final String field;

  public InvalidParameterException(String field, String problem) {
    super(field + ": " + problem);
    this.field = field;
  }

  /** The offending field, e.g. {@code viewParams.zoom} or {@code renderParams[1].dark}. */
  public String field() {
    return field;
  }
}
