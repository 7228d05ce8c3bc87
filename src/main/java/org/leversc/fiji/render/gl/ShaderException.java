package org.leversc.fiji.render.gl;

/** A shader failed to load, compile or link; the message names file, line and the GL log. */
public final class ShaderException extends RuntimeException {

  public ShaderException(String message) {
    super(message);
  }
}
