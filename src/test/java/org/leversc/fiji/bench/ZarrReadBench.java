package org.leversc.fiji.bench;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import org.leversc.fiji.volume.zarr.BloscTestEncoder.Compressor;
import org.leversc.fiji.volume.zarr.OmeZarrSource;
import org.leversc.fiji.volume.zarr.ZarrTestWriter;

/**
 * How fast the OME-Zarr reader hands out bricks: every 34³ brick (32³ and a one-voxel apron) of a
 * 256³ uint16 array in 64³ chunks, Blosc-LZ4 with byte shuffle, and of the same array with no chunk
 * written (sparse), on 1 and 2 threads, each from a freshly opened source (cold chunk cache). Run:
 * {@code java -cp target/test-classes:target/classes:$(cat target/test-classpath.txt)
 * org.leversc.fiji.bench.ZarrReadBench}
 */
public final class ZarrReadBench {

  private ZarrReadBench() {}

  public static void main(String[] args) throws Exception {
    Path dir = Files.createTempDirectory("zarr-bench");
    try {
      measure(dir);
    } finally {
      try (var files = Files.walk(dir)) {
        files.sorted(java.util.Comparator.reverseOrder()).forEach(p -> p.toFile().delete());
      }
    }
  }

  private static void measure(Path dir) throws Exception {
    int n = 256;
    ZarrTestWriter.Spec dense =
        new ZarrTestWriter.Spec(new long[] {n, n, n}, new int[] {64, 64, 64});
    dense.codec = ZarrTestWriter.blosc(Compressor.LZ4, 1, 1 << 17, false, false);
    // Smooth structure plus a little noise, like a microscope volume.
    dense.values =
        p ->
            1000
                + 800 * Math.sin(p[0] * 0.05) * Math.cos(p[1] * 0.04)
                + (p[2] * 7919 + p[1] * 31 + p[0]) % 17;
    ZarrTestWriter.write(dir.resolve("dense"), dense);
    ZarrTestWriter.Spec sparse =
        new ZarrTestWriter.Spec(new long[] {n, n, n}, new int[] {64, 64, 64});
    sparse.codec = dense.codec;
    sparse.skip = c -> true;
    ZarrTestWriter.write(dir.resolve("sparse"), sparse);
    for (String name : List.of("dense", "sparse")) {
      for (int threads : new int[] {1, 2}) {
        // One warm-up pass, then the measured one.
        run(dir.resolve(name), n, threads);
        long t0 = System.nanoTime();
        int bricks = run(dir.resolve(name), n, threads);
        double s = (System.nanoTime() - t0) / 1e9;
        System.out.printf(
            "%s, %d thread(s): %d bricks in %.3f s = %.0f bricks/s, %.1f M voxels/s%n",
            name, threads, bricks, s, bricks / s, bricks * 34.0 * 34 * 34 / s / 1e6);
      }
    }
  }

  private static int run(Path array, int n, int threads) throws Exception {
    try (OmeZarrSource src = OmeZarrSource.open(array.toString())) {
      ExecutorService pool = Executors.newFixedThreadPool(threads);
      try {
        List<Future<?>> jobs = new ArrayList<>();
        int count = 0;
        for (int z = 0; z < n; z += 32) {
          for (int y = 0; y < n; y += 32) {
            for (int x = 0; x < n; x += 32) {
              int[] min = {Math.max(0, x - 1), Math.max(0, y - 1), Math.max(0, z - 1)};
              int[] size = new int[3];
              for (int k = 0; k < 3; k++) {
                size[k] = Math.min(n, min[k] + 34) - min[k];
              }
              jobs.add(
                  pool.submit(
                      () -> {
                        src.read(0, 0, 0, min, size, new float[34 * 34 * 34]);
                        return null;
                      }));
              count++;
            }
          }
        }
        for (Future<?> f : jobs) {
          f.get();
        }
        return count;
      } finally {
        pool.shutdown();
      }
    }
  }
}
