package org.leversc.fiji.render;

import java.util.ArrayList;
import java.util.List;
import org.leversc.fiji.math.VolumeGeometry;
import org.leversc.fiji.params.ChannelParams;
import org.leversc.fiji.params.FigureState;
import org.leversc.fiji.params.ViewParams;
import org.leversc.fiji.volume.ChannelLayout;
import org.leversc.fiji.volume.LoadOptions;
import org.leversc.fiji.volume.Volume;
import org.leversc.fiji.volume.VolumeLoader;
import org.leversc.fiji.volume.VoxelSource;
import org.leversc.fiji.volume.multires.Brick;
import org.leversc.fiji.volume.multires.BrickGrid;
import org.leversc.fiji.volume.multires.BrickKey;
import org.leversc.fiji.volume.multires.BrickView;

/**
 * A small generated pyramid for the renderers' multiresolution tests: level 0 of smooth uint16
 * data, each further level the 2× average of the one before; the in-core volume of every level
 * (stored = raw exactly, so every level has the same stored units); the figure's in-core volume
 * (level 0 downsampled by the loader to the coarsest level's size, its source grid level 0); and
 * bricks cut from a level's volume with clamped aprons, as the brick reader makes them.
 */
public final class TestPyramid {

  public final BrickGrid grid;

  /** Each level's own in-core volume (its source grid is that level). */
  public final Volume[] levels;

  /** What a figure shows of the image: the coarsest level's size, level 0's source grid. */
  public final Volume coarse;

  private TestPyramid(BrickGrid grid, Volume[] levels, Volume coarse) {
    this.grid = grid;
    this.levels = levels;
    this.coarse = coarse;
  }

  /**
   * A pyramid of {@code count} levels over an nx×ny×nz level 0 (each divisible by 2^(count−1)),
   * voxel size (0.5, 0.5, 1).
   */
  public static TestPyramid smooth(int channels, int nx, int ny, int nz, int count) {
    double[] s0 = {0.5, 0.5, 1};
    int[][][] data = new int[count][channels][];
    int[][] dims = new int[count][];
    dims[0] = new int[] {nx, ny, nz};
    for (int c = 0; c < channels; c++) {
      int[] d = new int[nx * ny * nz];
      double cx = nx * (0.3 + 0.4 * ((c * 0.37) % 1.0));
      double cy = ny * (0.3 + 0.4 * ((c * 0.61) % 1.0));
      double cz = nz * (0.35 + 0.3 * ((c * 0.23) % 1.0));
      for (int z = 0; z < nz; z++) {
        for (int y = 0; y < ny; y++) {
          for (int x = 0; x < nx; x++) {
            double dx = (x - cx) * s0[0];
            double dy = (y - cy) * s0[1];
            double dz = (z - cz) * s0[2];
            double r2 = dx * dx + dy * dy + dz * dz;
            // A blob, a wave and a ripple of a few voxels that the coarser levels smooth away.
            double v =
                0.7 * Math.exp(-r2 / 60)
                    + 0.1 * (1 + Math.sin(0.31 * x + 0.17 * y * (c + 1)))
                    + 0.08 * (1 + Math.sin(0.9 * x + 0.7 * z + c) * Math.cos(0.8 * y));
            d[x + nx * (y + ny * z)] = (int) Math.round(Math.max(0, Math.min(1, v)) * 60000);
          }
        }
      }
      data[0][c] = d;
    }
    for (int l = 1; l < count; l++) {
      int[] p = dims[l - 1];
      int[] q = {p[0] / 2, p[1] / 2, p[2] / 2};
      dims[l] = q;
      for (int c = 0; c < channels; c++) {
        int[] src = data[l - 1][c];
        int[] dst = new int[q[0] * q[1] * q[2]];
        for (int z = 0; z < q[2]; z++) {
          for (int y = 0; y < q[1]; y++) {
            for (int x = 0; x < q[0]; x++) {
              long sum = 0;
              for (int k = 0; k < 8; k++) {
                int xx = 2 * x + (k & 1);
                int yy = 2 * y + ((k >> 1) & 1);
                int zz = 2 * z + (k >> 2);
                sum += src[xx + p[0] * (yy + p[1] * zz)];
              }
              dst[x + q[0] * (y + q[1] * z)] = (int) ((sum + 4) / 8);
            }
          }
        }
        data[l][c] = dst;
      }
    }
    VolumeGeometry[] geometries = new VolumeGeometry[count];
    Volume[] volumes = new Volume[count];
    for (int l = 0; l < count; l++) {
      double f = 1 << l;
      double[] s = {s0[0] * f, s0[1] * f, s0[2] * f};
      geometries[l] = new VolumeGeometry(dims[l], s);
      volumes[l] =
          VolumeLoader.load(source(dims[l], s, data[l]), LoadOptions.DEFAULT.withBitDepth(16));
    }
    int[] dc = dims[count - 1];
    long coarseBytes = (long) dc[0] * dc[1] * dc[2] * channels * 2;
    Volume coarse =
        VolumeLoader.load(
            source(dims[0], s0, data[0]),
            LoadOptions.DEFAULT.withBitDepth(16).withLimits(2048, coarseBytes));
    if (!java.util.Arrays.equals(coarse.geometry().dims(), dc)) {
      throw new IllegalStateException("the loader did not downsample to the coarsest level");
    }
    return new TestPyramid(new BrickGrid(geometries), volumes, coarse);
  }

  private static VoxelSource source(int[] dims, double[] size, int[][] channels) {
    return new VoxelSource() {
      public int sizeX() {
        return dims[0];
      }

      public int sizeY() {
        return dims[1];
      }

      public int sizeZ() {
        return dims[2];
      }

      public int channels() {
        return channels.length;
      }

      public int frames() {
        return 1;
      }

      public double[] voxelSize() {
        return size.clone();
      }

      public int bitsPerValue() {
        return 16;
      }

      public boolean integerValues() {
        return true;
      }

      public double[] fixedRange(int c) {
        return new double[] {0, 65535};
      }

      public void readPlane(int t, int c, int z, float[] dest) {
        int plane = dims[0] * dims[1];
        for (int i = 0; i < plane; i++) {
          dest[i] = channels[c][i + plane * z];
        }
      }

      public String channelName(int c) {
        return "c" + c;
      }
    };
  }

  /** A brick of a level cut from its volume, the apron clamped at the level's border. */
  public Brick brick(BrickKey k) {
    Volume v = levels[k.level()];
    int n = BrickGrid.PADDED;
    ChannelLayout layout = v.layout();
    short[][] data = new short[layout.groups()][];
    int[] max = new int[v.channels()];
    boolean any = false;
    for (int g = 0; g < data.length; g++) {
      int m = layout.groupChannels(g);
      short[] src = v.groupShorts(k.time(), g);
      short[] d = new short[m * n * n * n];
      for (int pz = 0; pz < n; pz++) {
        int z = clamp(BrickGrid.SIZE * k.bz() + pz - 1, v.sizeZ());
        for (int py = 0; py < n; py++) {
          int y = clamp(BrickGrid.SIZE * k.by() + py - 1, v.sizeY());
          for (int px = 0; px < n; px++) {
            int x = clamp(BrickGrid.SIZE * k.bx() + px - 1, v.sizeX());
            int voxel = x + v.sizeX() * (y + v.sizeY() * z);
            for (int j = 0; j < m; j++) {
              short s = src[j + m * voxel];
              d[j + m * (px + n * (py + n * pz))] = s;
              int c = ChannelLayout.first(g) + j;
              max[c] = Math.max(max[c], s & 0xffff);
              any |= s != 0;
            }
          }
        }
      }
      data[g] = d;
    }
    return new Brick(k, any ? data : null, max);
  }

  private static int clamp(int i, int n) {
    return Math.max(0, Math.min(n - 1, i));
  }

  /** Every brick of a level. */
  public List<Brick> bricks(int level) {
    List<Brick> out = new ArrayList<>();
    for (int z = 0; z < grid.bricks(level, 2); z++) {
      for (int y = 0; y < grid.bricks(level, 1); y++) {
        for (int x = 0; x < grid.bricks(level, 0); x++) {
          out.add(brick(new BrickKey(level, 0, x, y, z)));
        }
      }
    }
    return out;
  }

  /** The complete view of every brick of one level. */
  public BrickView levelView(int level) {
    return new BrickView(grid, bricks(level), level, true);
  }

  /**
   * A scene of the figure's volume (translucent channels, the plane through {@code plane} in
   * level-0 voxels), drawing {@code bricks} (null: none).
   */
  public Scene scene(int w, int h, double[] plane, BrickView bricks) {
    return sceneOf(coarse, w, h, plane).withBricks(bricks);
  }

  /** The in-core scene of one level with the same view (the plane moved into its voxels). */
  public Scene levelScene(int level, Scene like) {
    double[] p = like.view().planeCenter();
    double[] q = new double[3];
    for (int a = 0; a < 3; a++) {
      q[a] = grid.fromLevel0(level, a, p[a]);
    }
    return new Scene(
        levels[level],
        like.view().withPlaneCenter(q),
        like.channels(),
        like.planeGrid(),
        like.width(),
        like.height());
  }

  private static Scene sceneOf(Volume v, int w, int h, double[] plane) {
    FigureState m = FigureState.of(v);
    List<ChannelParams> ch = new ArrayList<>();
    for (ChannelParams c : m.render()) {
      ch.add(c.withAlpha(0.1).withLevels(0.15, 0.5, 0.9));
    }
    ViewParams view = m.view().withPlaneCenter(plane);
    return new Scene(v, view, ch, false, w, h);
  }
}
