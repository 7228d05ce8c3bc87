package org.leversc.fiji.render.gl;

import com.jogamp.opengl.GL;
import com.jogamp.opengl.GL3;

/** An RGBA8 color texture behind a framebuffer object, resized on demand, of one context. */
final class Framebuffer {

  private int fbo;
  private int color;
  private int width;
  private int height;

  /** The framebuffer object id, of at least the given size (recreated where it differs). */
  int ensure(GL3 gl, int w, int h) {
    if (fbo != 0 && width == w && height == h) {
      return fbo;
    }
    dispose(gl);
    int[] id = new int[1];
    gl.glGenTextures(1, id, 0);
    color = id[0];
    gl.glBindTexture(GL.GL_TEXTURE_2D, color);
    gl.glTexImage2D(
        GL.GL_TEXTURE_2D, 0, GL.GL_RGBA8, w, h, 0, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, null);
    gl.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_LINEAR);
    gl.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MAG_FILTER, GL.GL_LINEAR);
    gl.glBindTexture(GL.GL_TEXTURE_2D, 0);
    gl.glGenFramebuffers(1, id, 0);
    fbo = id[0];
    int previous = boundDrawFramebuffer(gl);
    gl.glBindFramebuffer(GL.GL_FRAMEBUFFER, fbo);
    gl.glFramebufferTexture2D(
        GL.GL_FRAMEBUFFER, GL.GL_COLOR_ATTACHMENT0, GL.GL_TEXTURE_2D, color, 0);
    int status = gl.glCheckFramebufferStatus(GL.GL_FRAMEBUFFER);
    gl.glBindFramebuffer(GL.GL_FRAMEBUFFER, previous);
    if (status != GL.GL_FRAMEBUFFER_COMPLETE) {
      dispose(gl);
      throw new IllegalStateException(
          String.format("framebuffer %d×%d incomplete (0x%04X)", w, h, status));
    }
    width = w;
    height = h;
    GlErrors.check(gl, "creating a " + w + "×" + h + " framebuffer");
    return fbo;
  }

  static int boundDrawFramebuffer(GL3 gl) {
    int[] v = new int[1];
    gl.glGetIntegerv(GL3.GL_DRAW_FRAMEBUFFER_BINDING, v, 0);
    return v[0];
  }

  void dispose(GL3 gl) {
    if (fbo != 0) {
      gl.glDeleteFramebuffers(1, new int[] {fbo}, 0);
      gl.glDeleteTextures(1, new int[] {color}, 0);
      fbo = 0;
      color = 0;
    }
  }
}
