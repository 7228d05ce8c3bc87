package org.leversc.fiji.render.gl;

import com.jogamp.common.nio.Buffers;
import com.jogamp.opengl.GL;
import java.nio.ByteBuffer;
import org.leversc.fiji.render.Frame;

/** Reads the bound read framebuffer back into a {@link Frame}. */
final class GlFrames {

  private GlFrames() {}

  static Frame read(GL gl, int w, int h) {
    ByteBuffer buf = Buffers.newDirectByteBuffer(w * h * 4);
    gl.glPixelStorei(GL.GL_PACK_ALIGNMENT, 4);
    gl.glReadPixels(0, 0, w, h, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, buf);
    GlErrors.check(gl, "reading the frame back");
    int[] pixels = new int[w * h];
    // GL rows run bottom-up; frames top-down.
    for (int y = 0; y < h; y++) {
      int row = (h - 1 - y) * w * 4;
      for (int x = 0; x < w; x++) {
        int p = row + 4 * x;
        pixels[x + w * y] =
            (buf.get(p) & 0xff) << 16 | (buf.get(p + 1) & 0xff) << 8 | buf.get(p + 2) & 0xff;
      }
    }
    return new Frame(w, h, pixels);
  }
}
