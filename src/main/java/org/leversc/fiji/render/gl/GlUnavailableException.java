package org.leversc.fiji.render.gl;

/** No usable OpenGL: no display, no driver, or no 3.3 core profile. */
public final class GlUnavailableException extends RuntimeException {

  public GlUnavailableException(String message, Throwable cause) {
    super(message, cause);
  }
}
