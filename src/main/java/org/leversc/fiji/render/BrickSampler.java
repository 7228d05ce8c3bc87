package org.leversc.fiji.render;

import java.util.List;
import org.leversc.fiji.math.Vec3;
import org.leversc.fiji.math.VolumeGeometry;
import org.leversc.fiji.volume.ChannelLayout;
import org.leversc.fiji.volume.multires.Brick;
import org.leversc.fiji.volume.multires.BrickGrid;
import org.leversc.fiji.volume.multires.BrickKey;
import org.leversc.fiji.volume.multires.BrickView;

/**
 * The CPU reference's sampler of a multiresolution frame (SPEC §2a): a sample at world point w, at
 * level-0 voxel coordinate p (level 0's grid places w), reads the brick of the scene's {@link
 * BrickView} that {@link BrickPages} assigns to p, trilinearly within the brick's padded data at
 * its level's coordinate of p (clamped to the level, as SPEC §4 clamps: with the apron this is the
 * trilinear sample of the whole level); an empty brick reads 0, and where no brick lies it reads
 * the in-core volume. The GL shader (raycast.frag, BRICKED) makes the same lookup.
 */
final class BrickSampler extends CpuRenderer.Sampler {

  private final VolumeGeometry level0;
  private final BrickGrid grid;
  private final BrickPages pages;
  private final List<Brick> bricks;
  private final double brickScale;
  private final ChannelLayout layout;

  BrickSampler(Scene scene) {
    super(scene.volume(), scene.view().time());
    BrickView view = scene.bricks();
    grid = view.grid();
    level0 = grid.level(0);
    pages = scene.plan().pages(scene.view().time());
    bricks = view.bricks();
    brickScale = 1.0 / scene.volume().maxRaw();
    layout = scene.volume().layout();
  }

  @Override
  void sample(Vec3 w, Vec3 h, double[] out) {
    Vec3 p = level0.worldToVoxel(w);
    int index = pages.brickAt(p.x(), p.y(), p.z());
    if (index == BrickPages.NONE) {
      super.sample(w, h, out);
      return;
    }
    Brick b = bricks.get(index);
    if (b.data() == null) {
      java.util.Arrays.fill(out, 0);
      return;
    }
    BrickKey k = b.key();
    int level = k.level();
    double x = padded(p.x(), level, 0, k.bx());
    double y = padded(p.y(), level, 1, k.by());
    double z = padded(p.z(), level, 2, k.bz());
    int n = BrickGrid.PADDED;
    int x0 = (int) x;
    int y0 = (int) y;
    int z0 = (int) z;
    int x1 = Math.min(x0 + 1, n - 1);
    int y1 = Math.min(y0 + 1, n - 1);
    int z1 = Math.min(z0 + 1, n - 1);
    double fx = x - x0;
    double fy = y - y0;
    double fz = z - z0;
    int[] corners = {
      x0 + n * (y0 + n * z0),
      x1 + n * (y0 + n * z0),
      x0 + n * (y1 + n * z0),
      x1 + n * (y1 + n * z0),
      x0 + n * (y0 + n * z1),
      x1 + n * (y0 + n * z1),
      x0 + n * (y1 + n * z1),
      x1 + n * (y1 + n * z1)
    };
    short[][] data = b.data();
    for (int c = 0; c < out.length; c++) {
      short[] group = data[ChannelLayout.group(c)];
      int stride = layout.stride(c);
      int off = ChannelLayout.slot(c);
      double v000 = group[off + stride * corners[0]] & 0xffff;
      double v100 = group[off + stride * corners[1]] & 0xffff;
      double v010 = group[off + stride * corners[2]] & 0xffff;
      double v110 = group[off + stride * corners[3]] & 0xffff;
      double v001 = group[off + stride * corners[4]] & 0xffff;
      double v101 = group[off + stride * corners[5]] & 0xffff;
      double v011 = group[off + stride * corners[6]] & 0xffff;
      double v111 = group[off + stride * corners[7]] & 0xffff;
      // The same order of operations as the in-core sampler, so equal inputs give equal values.
      double a = v000 + (v100 - v000) * fx;
      double bb = v010 + (v110 - v010) * fx;
      double cc = v001 + (v101 - v001) * fx;
      double d = v011 + (v111 - v011) * fx;
      double e = a + (bb - a) * fy;
      double f = cc + (d - cc) * fy;
      out[c] = (e + (f - e) * fz) * brickScale;
    }
  }

  /**
   * The padded-brick coordinate (0…PADDED−1) of a level-0 coordinate: the level's coordinate,
   * clamped to its voxel centres, less the brick's first voxel, plus the apron.
   */
  private double padded(double p0, int level, int axis, int brick) {
    double pl = grid.fromLevel0(level, axis, p0);
    double max = grid.level(level).dim(axis) - 1;
    pl = pl < 0 ? 0 : pl > max ? max : pl;
    double q = pl - BrickGrid.SIZE * brick + 1;
    return q < 0 ? 0 : q > BrickGrid.PADDED - 1 ? BrickGrid.PADDED - 1 : q;
  }
}
