package org.leversc.fiji.render;

import java.util.ArrayList;
import java.util.List;
import org.leversc.fiji.math.Mat3;
import org.leversc.fiji.params.ChannelParams;
import org.leversc.fiji.params.FigureState;
import org.leversc.fiji.params.ViewParams;
import org.leversc.fiji.volume.LoadOptions;
import org.leversc.fiji.volume.RawUint8Source;
import org.leversc.fiji.volume.SampleSpheroid;
import org.leversc.fiji.volume.Volume;
import org.leversc.fiji.volume.VolumeLoader;
import org.leversc.fiji.volume.VoxelSource;

/** Generated volumes and scenes shared by the renderer tests. */
public final class TestScenes {

  private TestScenes() {}

  /** A uniform single-channel uint8 volume. */
  public static Volume uniform(int nx, int ny, int nz, int value, double[] voxelSize) {
    byte[] b = new byte[nx * ny * nz];
    java.util.Arrays.fill(b, (byte) value);
    return VolumeLoader.load(
        RawUint8Source.ofChannels(new int[] {nx, ny, nz}, voxelSize, List.of("u"), List.of(b)));
  }

  /**
   * Three channels holding exact ramps 5x, 15y, 17z over a 52×18×16 grid, so each channel's
   * normalized value is a linear function of position.
   */
  public static Volume ramps() {
    int nx = 52;
    int ny = 18;
    int nz = 16;
    byte[][] c = new byte[3][nx * ny * nz];
    for (int z = 0; z < nz; z++) {
      for (int y = 0; y < ny; y++) {
        for (int x = 0; x < nx; x++) {
          int i = x + nx * (y + ny * z);
          c[0][i] = (byte) (5 * x);
          c[1][i] = (byte) (15 * y);
          c[2][i] = (byte) (17 * z);
        }
      }
    }
    return VolumeLoader.load(
        RawUint8Source.ofChannels(
            new int[] {nx, ny, nz},
            new double[] {1, 1, 1},
            List.of("x", "y", "z"),
            List.of(c[0], c[1], c[2])));
  }

  /** The built-in sample on a small grid, 8- or 16-bit. */
  public static Volume spheroid(int bits) {
    return VolumeLoader.load(
        new SampleSpheroid(40, 40, 20), LoadOptions.DEFAULT.withBitDepth(bits));
  }

  /** A voxel's value as a function of where it is. */
  @FunctionalInterface
  public interface VoxelFunction {
    double at(int t, int c, int x, int y, int z);
  }

  /** A float source of the given shape whose voxels are {@code fn}'s values. */
  public static VoxelSource function(
      int nx, int ny, int nz, int channels, int frames, double[] size, VoxelFunction fn) {
    return new VoxelSource() {
      public int sizeX() {
        return nx;
      }

      public int sizeY() {
        return ny;
      }

      public int sizeZ() {
        return nz;
      }

      public int channels() {
        return channels;
      }

      public int frames() {
        return frames;
      }

      public double[] voxelSize() {
        return size.clone();
      }

      public void readPlane(int t, int c, int z, float[] dest) {
        for (int y = 0; y < ny; y++) {
          for (int x = 0; x < nx; x++) {
            dest[x + nx * y] = (float) fn.at(t, c, x, y, z);
          }
        }
      }

      public String channelName(int c) {
        return "c" + c;
      }
    };
  }

  /** {@code channels} overlapping smooth blobs, one per channel, on an anisotropic grid. */
  public static Volume blobs(int channels, int bits) {
    int nx = 36;
    int ny = 28;
    int nz = 14;
    VoxelSource src =
        function(
            nx,
            ny,
            nz,
            channels,
            2,
            new double[] {0.4, 0.4, 1.3},
            (t, c, x, y, z) -> {
              double cx = nx * (0.3 + 0.4 * ((c * 0.37) % 1.0));
              double cy = ny * (0.3 + 0.4 * ((c * 0.61) % 1.0));
              double cz = nz * (0.35 + 0.3 * ((c * 0.23 + 0.5 * t) % 1.0));
              double dx = (x - cx) * 0.4;
              double dy = (y - cy) * 0.4;
              double dz = (z - cz) * 1.3;
              double r2 = dx * dx + dy * dy + dz * dz;
              return (float) (Math.exp(-r2 / 18) + 0.15 * Math.sin(0.7 * x + 0.3 * y * c));
            });
    return VolumeLoader.load(src, LoadOptions.DEFAULT.withBitDepth(bits));
  }

  /**
   * Nuclei and their labels: channel 0 bright blobs, channel 1 their ids (integers, 0 outside),
   * touching where the blobs meet (each voxel of the union of spheres takes the id of the nearest
   * centre), ids spread up to a few hundred (up to 210 for 8 bits, which hold no more than 256
   * distinct values), on an anisotropic grid.
   */
  public static Volume labelled(int bits) {
    return labelled(bits, bits == 8);
  }

  /** As {@link #labelled(int)}, with the ids of 8 bits (small) or of 16 at either depth. */
  public static Volume labelled(int bits, boolean smallIds) {
    int nx = 40;
    int ny = 32;
    int nz = 18;
    java.util.Random rnd = new java.util.Random(7);
    List<double[]> seeds = new ArrayList<>();
    for (int z = 3; z < nz; z += 5) {
      for (int y = 3; y < ny; y += 6) {
        for (int x = 3; x < nx; x += 6) {
          seeds.add(
              new double[] {
                x + rnd.nextDouble() * 2, y + rnd.nextDouble() * 2, z + rnd.nextDouble() * 1.5
              });
        }
      }
    }
    int[] ids = new int[seeds.size()];
    for (int k = 0; k < ids.length; k++) {
      // Not consecutive: up to 7 × 104 at 16 bits, 2 × 104 at 8.
      ids[k] = smallIds ? 1 + 2 * k + (k % 2) : 1 + 7 * k + (k % 3);
    }
    VoxelSource src =
        function(
            nx,
            ny,
            nz,
            2,
            1,
            new double[] {0.5, 0.5, 1.0},
            (t, c, x, y, z) -> {
              int best = -1;
              double bestD = Double.POSITIVE_INFINITY;
              for (int k = 0; k < ids.length; k++) {
                double[] p = seeds.get(k);
                double dx = x - p[0];
                double dy = y - p[1];
                double dz = (z - p[2]) * 2;
                double d = dx * dx + dy * dy + dz * dz;
                if (d < bestD) {
                  bestD = d;
                  best = k;
                }
              }
              double r = Math.sqrt(bestD);
              if (c == 0) {
                return 200 * Math.exp(-r * r / 8) + 10;
              }
              return r < 3.6 ? ids[best] : 0;
            });
    return VolumeLoader.load(src, LoadOptions.DEFAULT.withBitDepth(bits));
  }

  /** A scene of {@link #labelled}: the nuclei faint, their labels a label channel. */
  public static Scene labelScene(int bits, int w, int h) {
    Scene s = scene(labelled(bits), w, h);
    List<ChannelParams> ch =
        List.of(
            s.channels().get(0).withAlpha(0.15).withLevels(0.1, 0.5, 0.9),
            s.channels().get(1).withLabels(true).withAlpha(1));
    return s.withChannels(ch);
  }

  /** A scene with the volume's default parameters, translucent channels, no grid. */
  public static Scene scene(Volume v, int w, int h) {
    FigureState m = FigureState.of(v);
    List<ChannelParams> ch = new ArrayList<>();
    for (ChannelParams c : m.render()) {
      ch.add(c.withAlpha(0.08).withLevels(0.1, 0.6, 0.95));
    }
    return new Scene(v, m.view(), ch, false, w, h);
  }

  public static ViewParams rotated(ViewParams v, double ax, double ay, double az, double deg) {
    return v.withWorldRot(Mat3.rotation(ax, ay, az, Math.toRadians(deg)).toColumnMajor4x4());
  }
}
