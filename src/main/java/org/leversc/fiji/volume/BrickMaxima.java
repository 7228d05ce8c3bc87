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
    max = new int[channels][bricks[0] * bricks[1] * bricks[2]];
    for (int c = 0; c < channels; c++) {
      int[] m = max[c];
      for (int z = 0; z < nz; z++) {
        for (int y = 0; y < ny; y++) {
          int row = nx * (y + ny * z);
          for (int x = 0; x < nx; x++) {
            int value = v.raw(t, c, row + x);
            if (value == 0) {
              continue;
            }
            // A voxel is read by samples in its own brick and, on a brick's first row, by the
            // brick below it (whose samples reach one voxel up).
            for (int bz = lower(z); bz <= z / BRICK; bz++) {
              for (int by = lower(y); by <= y / BRICK; by++) {
                for (int bx = lower(x); bx <= x / BRICK; bx++) {
                  int b = bx + bricks[0] * (by + bricks[1] * bz);
                  if (value > m[b]) {
                    m[b] = value;
                  }
                }
              }
            }
          }
        }
      }
    }
  }

  private static int lower(int coordinate) {
    return coordinate > 0 && coordinate % BRICK == 0 ? coordinate / BRICK - 1 : coordinate / BRICK;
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
