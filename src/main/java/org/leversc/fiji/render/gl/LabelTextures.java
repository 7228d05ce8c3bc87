package org.leversc.fiji.render.gl;

import com.jogamp.opengl.GL;
import com.jogamp.opengl.GL2ES2;
import com.jogamp.opengl.GL3;
import java.nio.ByteBuffer;
import java.nio.ShortBuffer;
import java.util.ArrayList;
import java.util.List;
import org.leversc.fiji.render.LabelColors;
import org.leversc.fiji.render.RaySetup;
import org.leversc.fiji.volume.ChannelLayout;
import org.leversc.fiji.volume.Volume;

/**
 * The textures of a frame's label channels (raycast.frag, LABELS): their stored values, one channel
 * per component, as an unsigned-integer 3-D texture read at the nearest voxel (exact ids, never
 * filtered), and their id colours ({@link LabelColors}) as an 8-bit 2-D texture of 256 columns.
 * Each is uploaded again only where what it holds changed.
 */
final class LabelTextures {

  /** At most this many label channels are drawn in one frame (one component each). */
  static final int MAX_LABEL_CHANNELS = 4;

  private int values;
  private Object valuesKey;
  private int colors;
  private String colorsKey;

  /** The label channels with any opacity, in channel order. */
  static List<Integer> slots(RaySetup s) {
    List<Integer> out = new ArrayList<>();
    for (int c = 0; c < s.channels; c++) {
      if (s.label(c)) {
        out.add(c);
      }
    }
    if (out.size() > MAX_LABEL_CHANNELS) {
      throw new IllegalArgumentException(
          "the GL renderer draws at most "
              + MAX_LABEL_CHANNELS
              + " label channels at once, the frame shows "
              + out.size());
    }
    return out;
  }

  /** Rows of 256 stored values per slot in the colour texture. */
  static int rows(RaySetup s) {
    return (s.maxStored + 1 + 255) / 256;
  }

  /** Uploads what changed and binds the two textures to the given units. */
  void bind(GL3 gl, RaySetup s, List<Integer> slots, int valuesUnit, int colorsUnit) {
    Volume v = s.scene.volume();
    int t = s.scene.view().time();
    List<Object> key = List.of(v.frameIdentity(t), slots, v.sizeX(), v.sizeY(), v.sizeZ());
    if (values == 0) {
      int[] id = new int[2];
      gl.glGenTextures(2, id, 0);
      values = id[0];
      colors = id[1];
    }
    gl.glActiveTexture(GL.GL_TEXTURE0 + valuesUnit);
    gl.glBindTexture(GL2ES2.GL_TEXTURE_3D, values);
    if (!key.equals(valuesKey)) {
      uploadValues(gl, v, t, slots);
      valuesKey = key;
    }
    gl.glActiveTexture(GL.GL_TEXTURE0 + colorsUnit);
    gl.glBindTexture(GL.GL_TEXTURE_2D, colors);
    StringBuilder ck = new StringBuilder();
    for (int c : slots) {
      ck.append(s.labels[c].key()).append('|');
    }
    if (!ck.toString().equals(colorsKey)) {
      uploadColors(gl, s, slots);
      colorsKey = ck.toString();
    }
    GlErrors.check(gl, "uploading the label channels");
  }

  private static void uploadValues(GL3 gl, Volume v, int t, List<Integer> slots) {
    int n = slots.size();
    int voxels = v.sizeX() * v.sizeY() * v.sizeZ();
    ShortBuffer buf = ShortBuffer.allocate(voxels * n);
    ChannelLayout layout = v.layout();
    for (int k = 0; k < n; k++) {
      int c = slots.get(k);
      int g = ChannelLayout.group(c);
      int stride = layout.stride(c);
      int offset = layout.index(c, 0);
      if (v.bitDepth() == 8) {
        byte[] a = v.groupBytes(t, g);
        for (int i = 0; i < voxels; i++) {
          buf.put(i * n + k, (short) (a[offset + stride * i] & 0xff));
        }
      } else {
        short[] a = v.groupShorts(t, g);
        for (int i = 0; i < voxels; i++) {
          buf.put(i * n + k, a[offset + stride * i]);
        }
      }
    }
    int[][] formats = {
      {GL3.GL_R16UI, GL3.GL_RED_INTEGER},
      {GL3.GL_RG16UI, GL3.GL_RG_INTEGER},
      {GL3.GL_RGB16UI, GL3.GL_RGB_INTEGER},
      {GL3.GL_RGBA16UI, GL3.GL_RGBA_INTEGER}
    };
    gl.glTexParameteri(GL2ES2.GL_TEXTURE_3D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_NEAREST);
    gl.glTexParameteri(GL2ES2.GL_TEXTURE_3D, GL.GL_TEXTURE_MAG_FILTER, GL.GL_NEAREST);
    gl.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 2);
    gl.glTexImage3D(
        GL2ES2.GL_TEXTURE_3D,
        0,
        formats[n - 1][0],
        v.sizeX(),
        v.sizeY(),
        v.sizeZ(),
        0,
        formats[n - 1][1],
        GL.GL_UNSIGNED_SHORT,
        buf.rewind());
  }

  private static void uploadColors(GL3 gl, RaySetup s, List<Integer> slots) {
    int rows = rows(s);
    ByteBuffer buf = ByteBuffer.allocate(256 * 4 * rows * slots.size());
    for (int k = 0; k < slots.size(); k++) {
      byte[] rgba = s.labels[slots.get(k)].rgba();
      buf.position(256 * 4 * rows * k);
      buf.put(rgba);
    }
    buf.rewind();
    gl.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_NEAREST);
    gl.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MAG_FILTER, GL.GL_NEAREST);
    gl.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1);
    gl.glTexImage2D(
        GL.GL_TEXTURE_2D,
        0,
        GL.GL_RGBA8,
        256,
        rows * slots.size(),
        0,
        GL.GL_RGBA,
        GL.GL_UNSIGNED_BYTE,
        buf);
  }

  void dispose(GL3 gl) {
    if (values != 0) {
      gl.glDeleteTextures(2, new int[] {values, colors}, 0);
      values = 0;
      colors = 0;
    }
    valuesKey = null;
    colorsKey = null;
  }
}
