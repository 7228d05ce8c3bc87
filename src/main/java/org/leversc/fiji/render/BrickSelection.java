package org.leversc.fiji.render;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.HashSet;
import java.util.List;
import java.util.PriorityQueue;
import java.util.Set;
import org.leversc.fiji.math.Camera;
import org.leversc.fiji.math.SamplingPlane;
import org.leversc.fiji.math.Vec3;
import org.leversc.fiji.math.VolumeGeometry;
import org.leversc.fiji.params.ClipMode;
import org.leversc.fiji.params.ViewCamera;
import org.leversc.fiji.params.ViewParams;
import org.leversc.fiji.volume.multires.BrickGrid;
import org.leversc.fiji.volume.multires.BrickKey;

/**
 * The bricks one frame of a multiresolution image needs (SPEC §2a), nearest to the camera first,
 * and the frame's sampling level.
 *
 * <p>Found by an octree descent from the coarsest level, nearest brick first: a brick is kept when
 * it is at the fixed level ({@code viewParams.level}) or, for "auto", when its voxels project to at
 * most one pixel at its point nearest the camera (or it is at level 0); otherwise it is replaced by
 * the bricks of the next finer level that overlap it. A brick is dropped where it lies wholly
 * outside the view frustum, wholly in front of the sampling plane (clip mode 1) or wholly on one
 * side of it (clip mode 2). The number of bricks is capped: where refining the nearest brick would
 * exceed the cap, it and every farther one stay at the level they have (coarser than asked), and
 * {@link #coarsened} says so; so the bricks a budget cannot hold are the farthest ones.
 *
 * @param keys the bricks, nearest first (by the distance from the camera to the brick's box)
 * @param samplingLevel the frame's sampling level, the finest level of {@code keys} (the fixed
 *     level itself where one is set; the coarsest level where no brick is selected): the step Δ
 *     follows its voxel size, pass it to the {@link org.leversc.fiji.volume.multires.BrickView}
 * @param coarsened whether the cap kept some bricks coarser than the view asks (a fixed level's
 *     frame then never completes: the budget cannot hold what it needs)
 */
public record BrickSelection(List<BrickKey> keys, int samplingLevel, boolean coarsened) {

  /** The most bricks one selection holds, whatever the budget. */
  public static final int MAX_BRICKS = 20000;

  public BrickSelection {
    keys = List.copyOf(keys);
  }

  /**
   * This selection without the bricks of one level, e.g. the coarsest where the figure's in-core
   * volume holds that level itself (sampling it there is the same); the sampling level stays.
   */
  public BrickSelection without(int level) {
    return new BrickSelection(
        keys.stream().filter(k -> k.level() != level).toList(), samplingLevel, coarsened);
  }

  /**
   * The cap for a GPU brick budget: how many bricks of this many channels it holds (never more than
   * {@link #MAX_BRICKS}, at least 1).
   */
  public static int bricksWithin(long gpuBytes, int channels) {
    return (int) Math.min(MAX_BRICKS, BrickPlan.bricksWithin(gpuBytes, channels));
  }

  /**
   * The bricks a scene's frame needs, at most {@code maxBricks} of them.
   *
   * @param scene the frame: view (level, camera, clip mode, time) and frame size; its volume's
   *     source grid places the camera, as the renderers place it
   * @param grid the image's levels
   * @param maxBricks the cap, ≥ 1
   * @throws IllegalArgumentException where the view's fixed level is not one of the grid's, or the
   *     grid's level 0 is not the volume's source grid
   */
  public static BrickSelection select(Scene scene, BrickGrid grid, int maxBricks) {
    ViewParams v = scene.view();
    int fixed = v.level();
    if (fixed != ViewParams.LEVEL_AUTO && (fixed < 0 || fixed >= grid.levels())) {
      throw new IllegalArgumentException(
          "level "
              + fixed
              + " is not a resolution level of this image (0…"
              + (grid.levels() - 1)
              + ")");
    }
    int[] source = scene.volume().sourceGeometry().dims();
    if (!java.util.Arrays.equals(grid.level(0).dims(), source)) {
      throw new IllegalArgumentException(
          "the grid's level 0 is "
              + java.util.Arrays.toString(grid.level(0).dims())
              + ", the volume's source grid "
              + java.util.Arrays.toString(source));
    }
    if (maxBricks < 1) {
      throw new IllegalArgumentException("brick cap must be ≥ 1, got " + maxBricks);
    }
    return new Descent(scene, grid, fixed, maxBricks).run();
  }

  /** A brick under consideration: its world box and distance from the camera. */
  private record Node(BrickKey key, double[] lo, double[] hi, double distance) {}

  private static final class Descent {
    private final BrickGrid grid;
    private final VolumeGeometry level0;
    private final Camera camera;
    private final ClipMode clipMode;
    private final double planeDepth;
    private final int fixed;
    private final int maxBricks;
    private final int time;
    private final double pixelAngle;
    private final double tanX;
    private final double tanY;

    Descent(Scene scene, BrickGrid grid, int fixed, int maxBricks) {
      this.grid = grid;
      this.level0 = grid.level(0);
      ViewParams v = scene.view();
      VolumeGeometry source = scene.volume().sourceGeometry();
      this.camera = ViewCamera.camera(source, v, scene.width(), scene.height());
      SamplingPlane plane = ViewCamera.plane(camera, source, v);
      this.clipMode = v.clipMode();
      this.planeDepth = plane.depth();
      this.fixed = fixed;
      this.maxBricks = maxBricks;
      this.time = v.time();
      this.tanY = Camera.TAN_HALF_FOV;
      this.tanX = tanY * scene.width() / scene.height();
      // World units a pixel spans per unit of distance (square pixels, at the frame's centre).
      this.pixelAngle = 2 * tanY / scene.height();
    }

    BrickSelection run() {
      int coarsest = grid.levels() - 1;
      PriorityQueue<Node> queue = new PriorityQueue<>(Comparator.comparingDouble(Node::distance));
      for (int z = 0; z < grid.bricks(coarsest, 2); z++) {
        for (int y = 0; y < grid.bricks(coarsest, 1); y++) {
          for (int x = 0; x < grid.bricks(coarsest, 0); x++) {
            Node n = node(new BrickKey(coarsest, time, x, y, z));
            if (n != null) {
              queue.add(n);
            }
          }
        }
      }
      List<Node> kept = new ArrayList<>();
      boolean coarsened = false;
      Set<BrickKey> seen = new HashSet<>();
      while (!queue.isEmpty()) {
        Node n = queue.poll();
        if (kept.size() >= maxBricks) {
          coarsened = true; // beyond the cap: left to the in-core volume
          continue;
        }
        if (!wantsFiner(n)) {
          kept.add(n);
          continue;
        }
        List<Node> children = children(n, seen);
        if (kept.size() + queue.size() + children.size() > maxBricks) {
          kept.add(n);
          coarsened = true;
          continue;
        }
        queue.addAll(children);
      }
      kept.sort(Comparator.comparingDouble(Node::distance));
      List<BrickKey> keys = new ArrayList<>(kept.size());
      int finest = fixed != ViewParams.LEVEL_AUTO ? fixed : coarsest;
      for (Node n : kept) {
        keys.add(n.key());
        if (fixed == ViewParams.LEVEL_AUTO) {
          finest = Math.min(finest, n.key().level());
        }
      }
      return new BrickSelection(keys, finest, coarsened);
    }

    private boolean wantsFiner(Node n) {
      int l = n.key().level();
      if (fixed != ViewParams.LEVEL_AUTO) {
        return l > fixed;
      }
      if (l == 0) {
        return false;
      }
      VolumeGeometry g = grid.level(l);
      double voxel =
          Math.max(g.voxelSize(0), Math.max(g.voxelSize(1), g.voxelSize(2)))
              * 2
              / level0.physicalExtent();
      // Pixels one voxel spans at the brick's nearest point; inside the brick, without bound.
      return voxel > n.distance() * pixelAngle;
    }

    /** The visible bricks of the next finer level that overlap a brick. */
    private List<Node> children(Node parent, Set<BrickKey> seen) {
      BrickKey k = parent.key();
      int l = k.level() - 1;
      int[] b = {k.bx(), k.by(), k.bz()};
      int[] from = new int[3];
      int[] to = new int[3];
      for (int a = 0; a < 3; a++) {
        double lo0 = grid.toLevel0(k.level(), a, BrickGrid.SIZE * b[a] - 0.5);
        double hi0 = grid.toLevel0(k.level(), a, BrickGrid.SIZE * (b[a] + 1) - 0.5);
        double lo = grid.fromLevel0(l, a, lo0) + 0.5;
        double hi = grid.fromLevel0(l, a, hi0) + 0.5;
        int last = grid.bricks(l, a) - 1;
        from[a] = Math.max(0, Math.min(last, (int) Math.floor(lo / BrickGrid.SIZE + 1e-9)));
        to[a] = Math.max(0, Math.min(last, (int) Math.ceil(hi / BrickGrid.SIZE - 1e-9) - 1));
      }
      List<Node> out = new ArrayList<>();
      for (int z = from[2]; z <= to[2]; z++) {
        for (int y = from[1]; y <= to[1]; y++) {
          for (int x = from[0]; x <= to[0]; x++) {
            BrickKey c = new BrickKey(l, time, x, y, z);
            if (seen.add(c)) {
              Node n = node(c);
              if (n != null) {
                out.add(n);
              }
            }
          }
        }
      }
      return out;
    }

    /** A brick's node, or null where it is culled. */
    private Node node(BrickKey k) {
      int[] b = {k.bx(), k.by(), k.bz()};
      double[] lo = new double[3];
      double[] hi = new double[3];
      double[] hl = {level0.halfExtent(0), level0.halfExtent(1), level0.halfExtent(2)};
      for (int a = 0; a < 3; a++) {
        int n = grid.level(k.level()).dim(a);
        double v0 = grid.toLevel0(k.level(), a, BrickGrid.SIZE * b[a] - 0.5);
        double v1 = grid.toLevel0(k.level(), a, Math.min(BrickGrid.SIZE * (b[a] + 1), n) - 0.5);
        lo[a] = Math.max(-hl[a], toWorld(v0, a));
        hi[a] = Math.min(hl[a], toWorld(v1, a));
      }
      if (culled(lo, hi)) {
        return null;
      }
      Vec3 c = camera.positionWorld();
      double d2 = 0;
      for (int a = 0; a < 3; a++) {
        double p = c.get(a);
        double q = p < lo[a] ? lo[a] - p : p > hi[a] ? p - hi[a] : 0;
        d2 += q * q;
      }
      return new Node(k, lo, hi, Math.sqrt(d2));
    }

    private double toWorld(double voxel, int axis) {
      return (voxel + 0.5 - level0.dim(axis) / 2.0)
          * level0.voxelSize(axis)
          * 2
          / level0.physicalExtent();
    }

    /** Whether a world box lies wholly outside the frustum or the clip mode's samples. */
    private boolean culled(double[] lo, double[] hi) {
      // For each bounding plane, whether every corner is outside it.
      boolean right = true;
      boolean left = true;
      boolean below = true;
      boolean above = true;
      boolean behind = true;
      boolean beforePlane = true;
      boolean pastPlane = true;
      for (int i = 0; i < 8; i++) {
        Vec3 w =
            new Vec3(
                (i & 1) == 0 ? lo[0] : hi[0],
                (i & 2) == 0 ? lo[1] : hi[1],
                (i & 4) == 0 ? lo[2] : hi[2]);
        Vec3 e = camera.toEye(w);
        right &= e.x() > e.z() * tanX;
        left &= -e.x() > e.z() * tanX;
        below &= e.y() > e.z() * tanY;
        above &= -e.y() > e.z() * tanY;
        behind &= e.z() <= 0;
        beforePlane &= e.z() < planeDepth;
        pastPlane &= e.z() > planeDepth;
      }
      if (right || left || below || above || behind) {
        return true;
      }
      return switch (clipMode) {
        case BEHIND_PLANE -> beforePlane;
        case SLICE -> beforePlane || pastPlane;
        case OFF -> false;
      };
    }
  }
}
