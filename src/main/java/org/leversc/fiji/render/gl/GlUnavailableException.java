package org.leversc.fiji.render.gl;

import org.leversc.fiji.render.DrawingUnavailableException;

/** No usable OpenGL: no display, no driver, no 3.3 core profile, or a context that was lost. */
public final class GlUnavailableException extends DrawingUnavailableException {

  public GlUnavailableException(String message, Throwable cause) {
    super(message, cause);
  }
}
