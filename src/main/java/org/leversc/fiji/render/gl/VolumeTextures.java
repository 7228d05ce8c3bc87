package org.leversc.fiji.render.gl;

import com.jogamp.opengl.GL;
import com.jogamp.opengl.GL2ES2;
import com.jogamp.opengl.GL2ES3;
import com.jogamp.opengl.GL2GL3;
import com.jogamp.opengl.GL3;
import java.nio.Buffer;
import java.nio.ByteBuffer;
import java.nio.ShortBuffer;
import org.leversc.fiji.volume.Volume;

/**
 * The 3-D textures holding one time point of a volume in one context: channels packed four to an
 * R/RG/RGB/RGBA texture of 8- or 16-bit normalized integers, linear filtering, clamped at the
 * border (which is trilinear interpolation between voxel centres, clamped, as SPEC §4).
 */
final class VolumeTextures {

  /** Textures are filled in slabs of about this many bytes. */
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
    int count = volume.groups();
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
      int comps = volume.groupChannels(k);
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
      // The volume stores each texture's channels interleaved as the texture takes them: the
      // arrays go to the GL as they are, in slabs so no single call pins a huge array for long.
      int planeValues = nx * ny * comps;
      int slab = (int) Math.max(1, Math.min(nz, SLAB_BYTES / ((long) planeValues * bytesPerValue)));
      for (int z0 = 0; z0 < nz; z0 += slab) {
        int dz = Math.min(slab, nz - z0);
        Buffer pixels =
            wide
                ? ShortBuffer.wrap(volume.groupShorts(t, k), planeValues * z0, planeValues * dz)
                : ByteBuffer.wrap(volume.groupBytes(t, k), planeValues * z0, planeValues * dz);
        gl.glTexSubImage3D(GL2ES2.GL_TEXTURE_3D, 0, 0, 0, z0, nx, ny, dz, format, type, pixels);
      }
      GlErrors.check(gl, "uploading volume texture " + k);
    }
    gl.glBindTexture(GL2ES2.GL_TEXTURE_3D, 0);
    return new VolumeTextures(volume, t, ids);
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
