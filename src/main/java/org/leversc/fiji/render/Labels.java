package org.leversc.fiji.render;

import org.leversc.fiji.math.Ray;
import org.leversc.fiji.math.Vec3;

/**
 * The CPU reference's label channels along one ray (SPEC §4 "Label channels", docs/SPEC-NOTES.md
 * "Label surfaces"): ids at the nearest voxel, a surface sample where a ray first meets a drawn id
 * (the first sample of the ray's kept range, or the first after a sample of another id or of none),
 * shaded by the normal of the region's boundary. The GL raycaster (raycast.frag, LABELS) computes
 * the same.
 */
final class Labels {

  /** The shading of a surface: ambient plus diffuse times |n·d|, n the normal, d the ray. */
  static final double AMBIENT = 0.3;

  static final double DIFFUSE = 0.7;

  /** How much darker a region's outline is drawn in slice mode. */
  static final double OUTLINE = 0.5;

  private final RaySetup s;
  private final Vec3 dir;
  private final int[] previous; // per channel: the stored value of the region the ray is in, or -1
  private final int[] q = new int[3];
  private final double[] normalScale;

  Labels(RaySetup s, Ray ray) {
    this.s = s;
    this.dir = ray.direction();
    previous = new int[s.channels];
    java.util.Arrays.fill(previous, -1);
    normalScale = s.labelNormalScale;
  }

  /**
   * The label surfaces at a sample, as a layer {C, A} (C premultiplied and clamped), advancing the
   * regions the ray is in.
   */
  void surfaces(CpuRenderer.Sampler sampler, Vec3 world, double[] layer) {
    sampler.nearestVoxel(world, s.halfExtents, q);
    LayerSum.begin(layer);
    for (int c = 0; c < s.channels; c++) {
      if (!s.label(c)) {
        continue;
      }
      int v = sampler.stored(c, q[0], q[1], q[2]);
      LabelColors colors = s.labels[c];
      boolean shown = colors.shown(v);
      boolean surface = shown && v != previous[c];
      previous[c] = shown ? v : -1;
      if (!surface) {
        continue;
      }
      addShaded(layer, colors, v, shade(sampler, c, v), s.alpha[c]);
    }
    LayerSum.end(layer);
  }

  /**
   * AMBIENT + DIFFUSE·|n̂·d| with n the gradient of the region's indicator (1 where a neighbour has
   * value v) by central differences over the six neighbours of q (clamped to the volume), in world
   * units; 1 where the gradient is 0.
   */
  private double shade(CpuRenderer.Sampler sampler, int c, int v) {
    double gx = (same(sampler, c, v, -1, 0, 0) - same(sampler, c, v, 1, 0, 0)) * normalScale[0];
    double gy = (same(sampler, c, v, 0, -1, 0) - same(sampler, c, v, 0, 1, 0)) * normalScale[1];
    double gz = (same(sampler, c, v, 0, 0, -1) - same(sampler, c, v, 0, 0, 1)) * normalScale[2];
    double len = Math.sqrt(gx * gx + gy * gy + gz * gz);
    if (len == 0) {
      return 1;
    }
    double cos = Math.abs(gx * dir.x() + gy * dir.y() + gz * dir.z()) / len;
    return AMBIENT + DIFFUSE * cos;
  }

  private int same(CpuRenderer.Sampler sampler, int c, int v, int dx, int dy, int dz) {
    return sampler.stored(c, q[0] + dx, q[1] + dy, q[2] + dz) == v ? 1 : 0;
  }

  /**
   * Slice mode: the ids' colours at a point of the plane at the channels' opacities, a region's
   * outline (a point whose nearest voxel differs from that of a point one finest voxel spacing away
   * along the plane's x or y) OUTLINE times darker, as a layer {C, A}.
   */
  static void slice(RaySetup s, CpuRenderer.Sampler sampler, Vec3 world, double[] layer) {
    int[] q = new int[3];
    int[] n = new int[3];
    sampler.nearestVoxel(world, s.halfExtents, q);
    Vec3[] offsets = {
      world.minus(s.labelOutlineX),
      world.plus(s.labelOutlineX),
      world.minus(s.labelOutlineY),
      world.plus(s.labelOutlineY)
    };
    LayerSum.begin(layer);
    for (int c = 0; c < s.channels; c++) {
      if (!s.label(c)) {
        continue;
      }
      int v = sampler.stored(c, q[0], q[1], q[2]);
      LabelColors colors = s.labels[c];
      if (!colors.shown(v)) {
        continue;
      }
      boolean edge = false;
      for (Vec3 o : offsets) {
        sampler.nearestVoxel(o, s.halfExtents, n);
        edge |= sampler.stored(c, n[0], n[1], n[2]) != v;
      }
      addShaded(layer, colors, v, edge ? OUTLINE : 1, s.alpha[c]);
    }
    LayerSum.end(layer);
  }

  /** Adds id {@code v}'s colour times {@code shade} at opacity {@code alpha} to the layer. */
  private static void addShaded(
      double[] layer, LabelColors colors, int v, double shade, double alpha) {
    LayerSum.add(
        layer,
        colors.component(v, 0) * shade,
        colors.component(v, 1) * shade,
        colors.component(v, 2) * shade,
        alpha);
  }
}
