package org.leversc.fiji.render.gl;

import com.jogamp.opengl.GL;

/** Turns GL error flags into exceptions, so a failed call is never silently ignored. */
final class GlErrors {

  private GlErrors() {}

  static void check(GL gl, String what) {
    int err = gl.glGetError();
    if (err != GL.GL_NO_ERROR) {
      StringBuilder codes = new StringBuilder(String.format("0x%04X", err));
      for (int i = 0; i < 8 && (err = gl.glGetError()) != GL.GL_NO_ERROR; i++) {
        codes.append(String.format(", 0x%04X", err));
      }
      throw new IllegalStateException("GL error " + codes + " while " + what);
    }
  }
}
