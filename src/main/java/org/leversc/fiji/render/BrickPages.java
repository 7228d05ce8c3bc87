package org.leversc.fiji.render;

import java.util.List;
import org.leversc.fiji.volume.multires.Brick;
import org.leversc.fiji.volume.multires.BrickGrid;
import org.leversc.fiji.volume.multires.BrickKey;
import org.leversc.fiji.volume.multires.BrickView;

/**
 * The page table of a {@link BrickView}: which of its bricks a sample at a level-0 voxel coordinate
 * reads, the one lookup both renderers make (the CPU in {@link BrickSampler}, the GL in its shader
 * from a texture of these entries), so they pick the same brick for every sample.
 *
 * <p>Cells are the bricks of the page level (the view's sampling level, or its finest brick where
 * that is finer), over the bounding box of the cells the view's bricks cover. Cell c along an axis
 * spans level-0 coordinates [32·f_S·c − 0.5, 32·f_S·(c + 1) − 0.5) (f_S the page level's factor),
 * and a brick b of level L owns the cells whose centre lies in its own span, which is {@code b =
 * floor((c + 0.5)·f_S / f_L)}: with the power-of-two factors of a pyramid a coarser brick is
 * exactly the union of its cells. A cell no brick owns samples the in-core volume.
 */
public final class BrickPages {

  /** Most cells a page table may have (64 MiB of entries). */
  public static final long MAX_CELLS = 1L << 24;

  /** Entry of a cell no brick owns: sample the in-core volume. */
  public static final int NONE = -1;

  private final BrickGrid grid;
  private final int level;
  private final int[] origin = new int[3];
  private final int[] dims = new int[3];
  private final double[] cellSpan = new double[3];
  private final int[] cells; // brick index into the view's list, or NONE

  /**
   * Builds the page table of a view of time point {@code time}.
   *
   * @throws IllegalArgumentException where a brick is not of the view's grid or of that time point,
   *     or the table would exceed {@link #MAX_CELLS}
   */
  public BrickPages(BrickView view, int time) {
    this.grid = view.grid();
    List<Brick> bricks = view.bricks();
    int finest = view.samplingLevel();
    for (Brick b : bricks) {
      if (!grid.contains(b.key())) {
        throw new IllegalArgumentException("brick " + b.key() + " is not in the image's grid");
      }
      if (b.key().time() != time) {
        throw new IllegalArgumentException(
            "brick " + b.key() + " is not of time point " + time + ", the frame's");
      }
      finest = Math.min(finest, b.key().level());
    }
    this.level = finest;
    for (int a = 0; a < 3; a++) {
      cellSpan[a] = BrickGrid.SIZE * grid.factor(level, a);
    }
    int[] lo = {Integer.MAX_VALUE, Integer.MAX_VALUE, Integer.MAX_VALUE};
    int[] hi = {-1, -1, -1};
    int[][] range = new int[bricks.size()][];
    for (int i = 0; i < bricks.size(); i++) {
      range[i] = cellRange(bricks.get(i).key());
      if (range[i][0] == range[i][3] || range[i][1] == range[i][4] || range[i][2] == range[i][5]) {
        continue; // owns no cell (a level finer than the page level cannot occur)
      }
      for (int a = 0; a < 3; a++) {
        lo[a] = Math.min(lo[a], range[i][a]);
        hi[a] = Math.max(hi[a], range[i][3 + a]);
      }
    }
    long n = 1;
    for (int a = 0; a < 3; a++) {
      boolean none = hi[a] < 0;
      origin[a] = none ? 0 : lo[a];
      dims[a] = none ? 1 : hi[a] - lo[a];
      n *= dims[a];
    }
    if (n > MAX_CELLS) {
      throw new IllegalArgumentException(
          "the bricks of this view span "
              + dims[0]
              + "×"
              + dims[1]
              + "×"
              + dims[2]
              + " cells of level "
              + level
              + ", more than a page table holds ("
              + MAX_CELLS
              + ")");
    }
    cells = new int[(int) n];
    java.util.Arrays.fill(cells, NONE);
    for (int i = 0; i < bricks.size(); i++) {
      BrickKey k = bricks.get(i).key();
      int[] r = range[i];
      for (int z = r[2]; z < r[5]; z++) {
        for (int y = r[1]; y < r[4]; y++) {
          for (int x = r[0]; x < r[3]; x++) {
            cells[(x - origin[0]) + dims[0] * ((y - origin[1]) + dims[1] * (z - origin[2]))] = i;
          }
        }
      }
    }
  }

  /**
   * [x0, y0, z0, x1, y1, z1): the page cells a brick owns (per axis those whose owner along it is
   * the brick's index; empty where it owns none).
   */
  private int[] cellRange(BrickKey k) {
    int[] b = {k.bx(), k.by(), k.bz()};
    int[] r = new int[6];
    for (int a = 0; a < 3; a++) {
      double ratio = grid.factor(k.level(), a) / grid.factor(level, a);
      int cellsAlong = grid.bricks(level, a);
      int from = Math.max(0, (int) Math.floor(b[a] * ratio - 0.5) - 1);
      int to = Math.min(cellsAlong, (int) Math.ceil((b[a] + 1) * ratio - 0.5) + 1);
      while (from < to && owner(from, a, k.level()) != b[a]) {
        from++;
      }
      while (to > from && owner(to - 1, a, k.level()) != b[a]) {
        to--;
      }
      r[a] = from;
      r[3 + a] = to;
    }
    return r;
  }

  /** The brick of level L along an axis that owns page cell c (the shader's formula). */
  int owner(int c, int axis, int brickLevel) {
    return (int) Math.floor((c + 0.5) * grid.factor(level, axis) / grid.factor(brickLevel, axis));
  }

  /** The page level: its bricks are the cells. */
  public int level() {
    return level;
  }

  /** The first cell along x, y, z (in the page level's brick grid). */
  public int[] origin() {
    return origin.clone();
  }

  /** Cells along x, y, z. */
  public int[] dims() {
    return dims.clone();
  }

  /** Level-0 voxels along an axis per cell: 32·f_S. */
  public double cellSpan(int axis) {
    return cellSpan[axis];
  }

  /**
   * Per cell, x fastest, the index into the view's bricks of the brick it reads, or {@link #NONE}
   * (shared: do not modify).
   */
  public int[] cells() {
    return cells;
  }

  /** The page cell of a level-0 coordinate along an axis, clamped to the level's bricks. */
  private int cell(double p0, int axis) {
    double c = Math.floor((p0 + 0.5) / cellSpan[axis]);
    return (int) Math.max(0, Math.min(grid.bricks(level, axis) - 1, c));
  }

  /** The brick index a sample at a level-0 voxel coordinate reads, or {@link #NONE}. */
  public int brickAt(double x0, double y0, double z0) {
    int cx = cell(x0, 0) - origin[0];
    int cy = cell(y0, 1) - origin[1];
    int cz = cell(z0, 2) - origin[2];
    if (cx < 0 || cy < 0 || cz < 0 || cx >= dims[0] || cy >= dims[1] || cz >= dims[2]) {
      return NONE;
    }
    return cells[cx + dims[0] * (cy + dims[1] * cz)];
  }
}
