package org.leversc.fiji.volume;

/**
 * The largest value of each channel in each brick of 8³ voxels of one time point, with a one-voxel
 * apron on the upper side: everything a trilinear sample whose (clamped) voxel coordinate falls in
 * the brick can read. A renderer skips bricks in which no visible channel exceeds its dark level,
 * since every sample there is fully transparent.
 */
public final class BrickMaxima {

  /** Voxels per brick side. */
  public static final int BRICK = 8;

  private final int[] bricks = new int[3];
  private final int channels;
  private final int maxRaw;
  private final int[][] max; // [channel][brick]

  public BrickMaxima(Volume v, int t) {
    int nx = v.sizeX();
    int ny = v.sizeY();
    int nz = v.sizeZ();
    bricks[0] = (nx + BRICK - 1) / BRICK;
    bricks[1] = (ny + BRICK - 1) / BRICK;
    bricks[2] = (nz + BRICK - 1) / BRICK;
    channels = v.channels();
    maxRaw = v.maxRaw();
    max = new int[channels][];
    for (int c = 0; c < channels; c++) {
      // Brick b reads voxels 8b … 8b + 8 along each axis (clamped): a separable box maximum,
      // taken along x, then y, then z. The channel is element k + n·voxel of its group's array.
      int g = ChannelLayout.group(c);
      int n = v.layout().stride(c);
      int k = v.layout().index(c, 0);
      int[] alongX = new int[bricks[0] * ny * nz];
      if (v.bitDepth() == 8) {
        byte[] raw = v.groupBytes(t, g);
        for (int row = 0; row < ny * nz; row++) {
          int base = row * nx;
          for (int bx = 0; bx < bricks[0]; bx++) {
            int m = 0;
            int end = n * (base + Math.min(nx - 1, bx * BRICK + BRICK)) + k;
            for (int i = n * (base + bx * BRICK) + k; i <= end; i += n) {
              m = Math.max(m, raw[i] & 0xff);
            }
            alongX[row * bricks[0] + bx] = m;
          }
        }
      } else {
        short[] raw = v.groupShorts(t, g);
        for (int row = 0; row < ny * nz; row++) {
          int base = row * nx;
          for (int bx = 0; bx < bricks[0]; bx++) {
            int m = 0;
            int end = n * (base + Math.min(nx - 1, bx * BRICK + BRICK)) + k;
            for (int i = n * (base + bx * BRICK) + k; i <= end; i += n) {
              m = Math.max(m, raw[i] & 0xffff);
            }
            alongX[row * bricks[0] + bx] = m;
          }
        }
      }
      int[] alongY = boxMax(alongX, bricks[0], ny, nz, bricks[1]);
      max[c] = boxMax(alongY, bricks[0] * bricks[1], nz, 1, bricks[2]);
    }
  }

  /**
   * Maxima over windows of BRICK + 1 along the middle axis of an array laid out [outer][n][inner]
   * (inner fastest), window b starting at BRICK·b.
   */
  private static int[] boxMax(int[] in, int inner, int n, int outer, int windows) {
    int[] out = new int[inner * windows * outer];
    for (int o = 0; o < outer; o++) {
      for (int b = 0; b < windows; b++) {
        int dst = (o * windows + b) * inner;
        for (int i = b * BRICK, end = Math.min(n - 1, i + BRICK); i <= end; i++) {
          int src = (o * n + i) * inner;
          for (int k = 0; k < inner; k++) {
            out[dst + k] = Math.max(out[dst + k], in[src + k]);
          }
        }
      }
    }
    return out;
  }

  /** The largest raw value channel {@code c} has in brick {@code b} (x fastest), apron included. */
  int maximum(int c, int b) {
    return max[c][b];
  }

  /** Bricks along x, y, z. */
  public int[] bricks() {
    return bricks.clone();
  }

  /**
   * One byte per brick (x fastest): 1 where some channel with opacity may be visible, 0 where all
   * are at or below their dark level (a conservative half-level margin included).
   *
   * @param dark per channel, normalized
   * @param alpha per channel effective opacity (0 for hidden channels)
   */
  public byte[] occupancy(double[] dark, double[] alpha) {
    byte[] out = new byte[max[0].length];
    for (int c = 0; c < channels; c++) {
      if (alpha[c] <= 0) {
        continue;
      }
      // A sample is visible where its value exceeds dark. All-zero bricks interpolate to
      // exactly 0, which never does; elsewhere a value at dark itself counts as visible, in
      // case the GPU's float arithmetic lands a hair above it.
      double threshold = (dark[c] - 1e-6) * maxRaw;
      int[] m = max[c];
      for (int b = 0; b < m.length; b++) {
        if (m[b] > 0 && m[b] > threshold) {
          out[b] = 1;
        }
      }
    }
    return out;
  }

  /** Fraction of bricks an occupancy marks as occupied. */
  public static double occupiedFraction(byte[] occupancy) {
    int n = 0;
    for (byte b : occupancy) {
      n += b;
    }
    return n / (double) occupancy.length;
  }
}
