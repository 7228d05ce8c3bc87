package org.leversc.fiji.render.gl;

import com.jogamp.common.nio.Buffers;
import com.jogamp.opengl.GL;
import com.jogamp.opengl.GL2ES2;
import com.jogamp.opengl.GL2ES3;
import com.jogamp.opengl.GL2GL3;
import com.jogamp.opengl.GL3;
import java.nio.ByteBuffer;
import java.nio.ShortBuffer;
import org.leversc.fiji.volume.Volume;

/**
 * The 3-D textures holding one time point of a volume in one context: channels packed four to an
 * R/RG/RGB/RGBA texture of 8- or 16-bit normalized integers, linear filtering, clamped at the
 * border (which is trilinear interpolation between voxel centres, clamped, as SPEC §4).
 */
final class VolumeTextures {

  /** Textures are filled in slabs of about this many bytes to bound the staging memory. */
  private static final int SLAB_BYTES = 16 << 20;

  private static final int[] FORMATS = {GL2ES2.GL_RED, GL2ES2.GL_RG, GL.GL_RGB, GL.GL_RGBA};
  private static final int[] INTERNAL_8 = {GL2ES2.GL_R8, GL2ES2.GL_RG8, GL.GL_RGB8, GL.GL_RGBA8};
  private static final int[] INTERNAL_16 = {
    GL2GL3.GL_R16, GL2GL3.GL_RG16, GL2GL3.GL_RGB16, GL2GL3.GL_RGBA16
  };

  /** At most four textures of four channels each. */
  static final int MAX_CHANNELS = 16;

  private final Volume volume;
  private final int time;
  private final int[] ids;

  private VolumeTextures(Volume volume, int time, int[] ids) {
    this.volume = volume;
    this.time = time;
    this.ids = ids;
  }

  /** Uploads time point {@code t} of a volume; the context must be current. */
  static VolumeTextures upload(GL3 gl, Volume volume, int t) {
    int channels = volume.channels();
    if (channels > MAX_CHANNELS) {
      throw new IllegalArgumentException(
          "the GL renderer shows at most "
              + MAX_CHANNELS
              + " channels, the volume has "
              + channels);
    }
    int count = (channels + 3) / 4;
    int[] ids = new int[count];
    gl.glGenTextures(count, ids, 0);
    gl.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1);
    int nx = volume.sizeX();
    int ny = volume.sizeY();
    int nz = volume.sizeZ();
    boolean wide = volume.bitDepth() == 16;
    int type = wide ? GL.GL_UNSIGNED_SHORT : GL.GL_UNSIGNED_BYTE;
    int bytesPerValue = wide ? 2 : 1;
    for (int k = 0; k < count; k++) {
      int comps = Math.min(4, channels - 4 * k);
      gl.glBindTexture(GL2ES2.GL_TEXTURE_3D, ids[k]);
      gl.glTexParameteri(GL2ES2.GL_TEXTURE_3D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_LINEAR);
      gl.glTexParameteri(GL2ES2.GL_TEXTURE_3D, GL.GL_TEXTURE_MAG_FILTER, GL.GL_LINEAR);
      gl.glTexParameteri(GL2ES2.GL_TEXTURE_3D, GL.GL_TEXTURE_WRAP_S, GL.GL_CLAMP_TO_EDGE);
      gl.glTexParameteri(GL2ES2.GL_TEXTURE_3D, GL.GL_TEXTURE_WRAP_T, GL.GL_CLAMP_TO_EDGE);
      gl.glTexParameteri(GL2ES2.GL_TEXTURE_3D, GL2ES2.GL_TEXTURE_WRAP_R, GL.GL_CLAMP_TO_EDGE);
      gl.glTexParameteri(GL2ES2.GL_TEXTURE_3D, GL2ES3.GL_TEXTURE_MAX_LEVEL, 0);
      int internal = (wide ? INTERNAL_16 : INTERNAL_8)[comps - 1];
      int format = FORMATS[comps - 1];
      gl.glTexImage3D(GL2ES2.GL_TEXTURE_3D, 0, internal, nx, ny, nz, 0, format, type, null);
      long planeBytes = (long) nx * ny * comps * bytesPerValue;
      int slab = (int) Math.max(1, Math.min(nz, SLAB_BYTES / planeBytes));
      ByteBuffer staging = Buffers.newDirectByteBuffer((int) (planeBytes * slab));
      for (int z0 = 0; z0 < nz; z0 += slab) {
        int dz = Math.min(slab, nz - z0);
        staging.clear();
        fill(staging, volume, t, 4 * k, comps, nx * ny * z0, nx * ny * dz);
        staging.flip();
        gl.glTexSubImage3D(GL2ES2.GL_TEXTURE_3D, 0, 0, 0, z0, nx, ny, dz, format, type, staging);
      }
      GlErrors.check(gl, "uploading volume texture " + k);
    }
    gl.glBindTexture(GL2ES2.GL_TEXTURE_3D, 0);
    return new VolumeTextures(volume, t, ids);
  }

  /** Interleaves {@code comps} channels from {@code first} over voxels [start, start+n). */
  private static void fill(
      ByteBuffer out, Volume v, int t, int first, int comps, int start, int n) {
    if (v.bitDepth() == 8) {
      if (comps == 1) {
        out.put(v.bytes(t, first), start, n);
        return;
      }
      byte[][] src = new byte[comps][];
      for (int c = 0; c < comps; c++) {
        src[c] = v.bytes(t, first + c);
      }
      for (int i = start; i < start + n; i++) {
        for (int c = 0; c < comps; c++) {
          out.put(src[c][i]);
        }
      }
    } else {
      ShortBuffer s = out.order(java.nio.ByteOrder.nativeOrder()).asShortBuffer();
      short[][] src = new short[comps][];
      for (int c = 0; c < comps; c++) {
        src[c] = v.shorts(t, first + c);
      }
      if (comps == 1) {
        s.put(src[0], start, n);
      } else {
        for (int i = start; i < start + n; i++) {
          for (int c = 0; c < comps; c++) {
            s.put(src[c][i]);
          }
        }
      }
      out.position(out.position() + 2 * s.position());
    }
  }

  boolean holds(Volume v, int t) {
    return v == volume && t == time;
  }

  int count() {
    return ids.length;
  }

  int id(int k) {
    return ids[k];
  }

  void dispose(GL3 gl) {
    gl.glDeleteTextures(ids.length, ids, 0);
  }
}
