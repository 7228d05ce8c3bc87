package org.leversc.fiji.render;

/**
 * This machine cannot draw now, for a reason outside the viewer: the display it was started with
 * cannot be reached, or OpenGL is unavailable or was lost. Unlike other failures while drawing it
 * is not a fault of the viewer or of the request; the message names the cause and what to do about
 * it. The HTTP API answers it with 503.
 */
public class DrawingUnavailableException extends IllegalStateException {

  public DrawingUnavailableException(String message, Throwable cause) {
    super(message, cause);
  }
}
