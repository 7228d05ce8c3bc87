package org.leversc.fiji.volume.multires;

import java.io.IOException;
import java.util.List;
import java.util.Map;
import java.util.Random;
import java.util.Set;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicInteger;

/** Generated pyramids and an instrumented source for the multiresolution tests. */
final class TestPyramids {

  private TestPyramids() {}

  /**
   * Level-0 arrays (per time·channels + channel) of smooth integer blobs plus noise in 0…4000, zero
   * where x ≥ 3/4 of the width (so bricks there are empty).
   */
  static float[][] blobs(int[] d, int channels, int frames, long seed, boolean integer) {
    Random r = new Random(seed);
    float[][] out = new float[channels * frames][d[0] * d[1] * d[2]];
    for (int i = 0; i < out.length; i++) {
      double cx = r.nextDouble() * d[0] / 2;
      double cy = r.nextDouble() * d[1];
      double cz = r.nextDouble() * d[2];
      int v = 0;
      for (int z = 0; z < d[2]; z++) {
        for (int y = 0; y < d[1]; y++) {
          for (int x = 0; x < d[0]; x++, v++) {
            if (4 * x >= 3 * d[0]) {
              continue;
            }
            double q = ((x - cx) * (x - cx) + (y - cy) * (y - cy) + (z - cz) * (z - cz)) / 200.0;
            double val = 3000 * Math.exp(-q) + 1000 * r.nextDouble();
            out[i][v] = integer ? (float) Math.floor(val) : (float) val;
          }
        }
      }
    }
    return out;
  }

  static InMemoryLevels pyramid(int[] d, int channels, int frames, int levels, boolean integer) {
    return InMemoryLevels.pyramid(
        "test",
        d,
        new double[] {1, 1, 2},
        channels,
        frames,
        blobs(d, channels, frames, 7, integer),
        levels,
        integer,
        null);
  }

  /**
   * Wraps a source: counts reads per level and box origin, can hold reads until released, and fails
   * reads whose box contains a named voxel.
   */
  static final class Instrumented extends ForwardingSource {
    final AtomicInteger reads = new AtomicInteger();
    final Map<String, AtomicInteger> readsByBox = new ConcurrentHashMap<>();
    final List<String> order = new CopyOnWriteArrayList<>();
    final Set<String> failing = ConcurrentHashMap.newKeySet(); // "level:x,y,z" voxels
    volatile CountDownLatch gate;
    volatile boolean closed;

    Instrumented(MultiResolutionSource inner) {
      super(inner);
    }

    /** The name a read of brick k's box is counted under. */
    static String box(BrickKey k) {
      return k.level() + ":" + k.time() + ":" + k.bx() + "," + k.by() + "," + k.bz();
    }

    @Override
    public void read(int level, int time, int channel, int[] min, int[] size, float[] out)
        throws IOException {
      // A brick's box starts one voxel before its origin (or at 0): name it by its brick.
      String name =
          level
              + ":"
              + time
              + ":"
              + (min[0] + 1) / BrickGrid.SIZE
              + ","
              + (min[1] + 1) / BrickGrid.SIZE
              + ","
              + (min[2] + 1) / BrickGrid.SIZE;
      if (channel == 0) {
        reads.incrementAndGet();
        readsByBox.computeIfAbsent(name, k -> new AtomicInteger()).incrementAndGet();
        order.add(name);
      }
      CountDownLatch g = gate;
      if (g != null) {
        try {
          if (!g.await(20, TimeUnit.SECONDS)) {
            throw new IOException("gate never opened");
          }
        } catch (InterruptedException e) {
          Thread.currentThread().interrupt();
          throw new IOException("interrupted", e);
        }
      }
      if (failing.contains(name)) {
        throw new IOException("chunk " + name + " is corrupt");
      }
      inner.read(level, time, channel, min, size, out);
    }

    int readsOf(BrickKey k) {
      AtomicInteger n = readsByBox.get(box(k));
      return n == null ? 0 : n.get();
    }

    @Override
    public void close() {
      closed = true;
      inner.close();
    }
  }

  /**
   * A pyramid computed on every read, never held: level L's voxel (x, y, z) is a function of its
   * level-0 position, non-zero only inside a ball, so a level 0 far larger than memory can be
   * opened.
   */
  static final class Procedural implements MultiResolutionSource {
    final int[][] dims;
    final SourceMetadata metadata;
    final AtomicInteger reads = new AtomicInteger();
    final java.util.concurrent.atomic.AtomicLongArray voxelsRead =
        new java.util.concurrent.atomic.AtomicLongArray(16);

    Procedural(int[] level0, int levels) {
      dims = new int[levels][];
      double[][] sizes = new double[levels][];
      for (int l = 0; l < levels; l++) {
        dims[l] = new int[3];
        for (int a = 0; a < 3; a++) {
          dims[l][a] = Math.max(1, level0[a] >> l);
        }
        double f = 1 << l;
        sizes[l] = new double[] {f, f, f};
      }
      metadata =
          new SourceMetadata(
              "procedural",
              dims,
              sizes,
              1,
              1,
              List.of(new SourceChannel("ball", null, 0, 1255, 0, 1255)),
              true);
    }

    static float value(int level, int x, int y, int z, int[] d0) {
      double f = 1 << level;
      double px = (x + 0.5) * f / d0[0] - 0.5;
      double py = (y + 0.5) * f / d0[1] - 0.5;
      double pz = (z + 0.5) * f / d0[2] - 0.5;
      double r2 = px * px + py * py + pz * pz;
      return r2 < 0.16 ? (float) (1000 + ((x * 7 + y * 13 + z * 3) & 255)) : 0;
    }

    @Override
    public SourceMetadata sourceMetadata() {
      return metadata;
    }

    @Override
    public void read(int level, int time, int channel, int[] min, int[] size, float[] out) {
      Boxes.check(this, level, time, channel, min, size, out);
      reads.incrementAndGet();
      voxelsRead.addAndGet(level, (long) size[0] * size[1] * size[2]);
      int i = 0;
      for (int z = 0; z < size[2]; z++) {
        for (int y = 0; y < size[1]; y++) {
          for (int x = 0; x < size[0]; x++) {
            out[i++] = value(level, min[0] + x, min[1] + y, min[2] + z, dims[0]);
          }
        }
      }
    }
  }
}
