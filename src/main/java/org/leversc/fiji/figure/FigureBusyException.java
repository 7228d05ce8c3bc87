package org.leversc.fiji.figure;

/** A figure refuses more work than it queues (e.g. too many offscreen captures waiting). */
public final class FigureBusyException extends IllegalStateException {
  private static final long serialVersionUID = 1L;

  public FigureBusyException(String message) {
    super(message);
  }
}
