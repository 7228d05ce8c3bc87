package org.leversc.fiji.render.gl;

import com.jogamp.opengl.GL;

/** Texture names made on first use, for the textures a renderer keeps from frame to frame. */
final class GlTextures {

  private GlTextures() {}

  /** {@code texture} where it is a name already, else a new one (0 means none yet). */
  static int orNew(GL gl, int texture) {
    if (texture != 0) {
      return texture;
    }
    int[] id = new int[1];
    gl.glGenTextures(1, id, 0);
    return id[0];
  }
}
