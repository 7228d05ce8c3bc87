package org.leversc.fiji.render.gl;

import com.jogamp.opengl.GL;
import com.jogamp.opengl.GL2ES2;
import com.jogamp.opengl.GL3;
import org.leversc.fiji.math.VolumeGeometry;
import org.leversc.fiji.render.BrickPages;
import org.leversc.fiji.render.RaySetup;
import org.leversc.fiji.volume.multires.BrickGrid;

/** The uniforms and textures of bricked.glsl for one frame. */
final class BrickUniforms {

  /** The shader's MAX_LEVELS (a page entry holds level + 1 in 5 bits). */
  static final int MAX_LEVELS = 31;

  private BrickUniforms() {}

  /**
   * Binds the atlas (units atlasUnit…atlasUnit + 3) and the page table (pagesUnit) and sets the
   * lookup's uniforms on the program in use.
   */
  static void set(
      GL3 gl,
      ShaderProgram program,
      BrickPool pool,
      BrickPages pages,
      RaySetup s,
      int atlasUnit,
      int pagesUnit) {
    BrickGrid grid = s.scene.bricks().grid();
    if (grid.levels() > MAX_LEVELS) {
      throw new IllegalArgumentException(
          "the GL renderer draws at most "
              + MAX_LEVELS
              + " resolution levels, not "
              + grid.levels());
    }
    for (int k = 0; k < 4; k++) {
      gl.glActiveTexture(GL.GL_TEXTURE0 + atlasUnit + k);
      gl.glBindTexture(GL2ES2.GL_TEXTURE_3D, pool.atlas(k));
      gl.glUniform1i(program.uniform(gl, "uAtlas" + k), atlasUnit + k);
    }
    gl.glActiveTexture(GL.GL_TEXTURE0 + pagesUnit);
    gl.glBindTexture(GL2ES2.GL_TEXTURE_3D, pool.pageTexture());
    gl.glUniform1i(program.uniform(gl, "uPages"), pagesUnit);
    // p0 = (tc − 0.5)·h·E0/s0 + N0/2 − 0.5: the level-0 voxel of a texture coordinate of the box.
    VolumeGeometry l0 = grid.level(0);
    float[] scale = new float[3];
    float[] offset = new float[3];
    for (int a = 0; a < 3; a++) {
      double k = s.halfExtents.get(a) * l0.physicalExtent() / l0.voxelSize(a);
      scale[a] = (float) k;
      offset[a] = (float) (-0.5 * k + l0.dim(a) / 2.0 - 0.5);
    }
    gl.glUniform3fv(program.uniform(gl, "uTcToLevel0Scale"), 1, scale, 0);
    gl.glUniform3fv(program.uniform(gl, "uTcToLevel0Offset"), 1, offset, 0);
    int pl = pages.level();
    gl.glUniform3f(
        program.uniform(gl, "uInvPageSpan"),
        (float) (1 / pages.cellSpan(0)),
        (float) (1 / pages.cellSpan(1)),
        (float) (1 / pages.cellSpan(2)));
    gl.glUniform3f(
        program.uniform(gl, "uPageFactor"),
        (float) grid.factor(pl, 0),
        (float) grid.factor(pl, 1),
        (float) grid.factor(pl, 2));
    int[] o = pages.origin();
    int[] d = pages.dims();
    gl.glUniform3i(program.uniform(gl, "uPageOrigin"), o[0], o[1], o[2]);
    gl.glUniform3i(program.uniform(gl, "uPageDims"), d[0], d[1], d[2]);
    gl.glUniform3i(
        program.uniform(gl, "uPageCells"),
        grid.bricks(pl, 0),
        grid.bricks(pl, 1),
        grid.bricks(pl, 2));
    float[] factor = new float[3 * MAX_LEVELS];
    float[] max = new float[3 * MAX_LEVELS];
    for (int l = 0; l < grid.levels(); l++) {
      for (int a = 0; a < 3; a++) {
        factor[3 * l + a] = (float) (1 / grid.factor(l, a));
        max[3 * l + a] = grid.level(l).dim(a) - 1;
      }
    }
    gl.glUniform3fv(program.uniform(gl, "uInvLevelFactor"), MAX_LEVELS, factor, 0);
    gl.glUniform3fv(program.uniform(gl, "uLevelMax"), MAX_LEVELS, max, 0);
    int[] size = pool.atlasSize();
    gl.glUniform3f(
        program.uniform(gl, "uInvAtlasSize"),
        1f / Math.max(1, size[0]),
        1f / Math.max(1, size[1]),
        1f / Math.max(1, size[2]));
    gl.glUniform1f(
        program.uniform(gl, "uBrickScale"), (float) (65535.0 / s.scene.volume().maxRaw()));
  }
}
