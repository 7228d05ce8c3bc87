package org.leversc.fiji.volume.zarr;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.concurrent.TimeUnit;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;
import org.leversc.fiji.volume.zarr.BloscTestEncoder.Compressor;

/** Zarr v2 arrays written by {@link ZarrTestWriter} read back exactly, whatever their encoding. */
class ZarrArrayReadTest {

  @TempDir Path dir;

  /** A value with high and low bytes that differ, so byte order and shuffling show. */
  static double value(String dtype, long c, long z, long y, long x) {
    long v = (x * 37 + y * 1009 + z * 7919 + c * 104729) % 60000;
    switch (dtype.substring(1)) {
      case "u1":
        return v % 256;
      case "i1":
        return v % 256 - 128;
      case "u2":
        return v;
      case "i2":
        return v - 30000;
      default:
        return v * 0.5 - 777.25;
    }
  }

  static Stream<Arguments> encodings() {
    List<Arguments> out = new ArrayList<>();
    String[] dtypes = {"|u1", "|i1", "<u2", ">u2", "<i2", ">i2", "<f4", ">f4"};
    for (String dtype : dtypes) {
      out.add(Arguments.of("none", dtype, ".", ZarrTestWriter.NONE));
      out.add(Arguments.of("zlib", dtype, "/", ZarrTestWriter.ZLIB));
      out.add(Arguments.of("gzip", dtype, ".", ZarrTestWriter.GZIP));
      out.add(Arguments.of("zstd", dtype, "/", ZarrTestWriter.ZSTD));
      for (int shuffle = 0; shuffle <= 2; shuffle++) {
        out.add(
            Arguments.of(
                "blosc lz4 shuffle " + shuffle,
                dtype,
                ".",
                ZarrTestWriter.blosc(Compressor.LZ4, shuffle, 1 << 16, false, false)));
      }
      out.add(
          Arguments.of(
              "blosc zstd bitshuffle, not split",
              dtype,
              "/",
              ZarrTestWriter.blosc(Compressor.ZSTD, 2, 1 << 16, false, true)));
      out.add(
          Arguments.of(
              "blosc zlib shuffle",
              dtype,
              ".",
              ZarrTestWriter.blosc(Compressor.ZLIB, 1, 1 << 16, false, false)));
      // Blocks of 1000 elements: several per chunk, split, and a leftover block.
      out.add(
          Arguments.of(
              "blosc lz4 small blocks",
              dtype,
              ".",
              ZarrTestWriter.blosc(
                  Compressor.LZ4, 1, 1000 * ZarrTestWriter.typesize(dtype), false, false)));
      out.add(
          Arguments.of(
              "blosc bitshuffle small blocks",
              dtype,
              ".",
              ZarrTestWriter.blosc(
                  Compressor.ZSTD, 2, 1004 * ZarrTestWriter.typesize(dtype), false, false)));
      out.add(
          Arguments.of(
              "blosc memcpyed",
              dtype,
              ".",
              ZarrTestWriter.blosc(Compressor.LZ4, 1, 1 << 16, true, false)));
      out.add(
          Arguments.of(
              "blosc blosclz (raw streams)",
              dtype,
              ".",
              ZarrTestWriter.blosc(Compressor.BLOSCLZ, 1, 1 << 16, false, false)));
    }
    return out.stream();
  }

  private ZarrTestWriter.Spec spec(String dtype, String separator, ZarrTestWriter.Codec codec) {
    // czyx, edge chunks in every spatial axis.
    ZarrTestWriter.Spec s =
        new ZarrTestWriter.Spec(new long[] {2, 13, 21, 19}, new int[] {1, 8, 16, 12});
    s.dtype = dtype;
    s.separator = separator;
    s.codec = codec;
    s.values = p -> value(dtype, p[0], p[1], p[2], p[3]);
    return s;
  }

  @ParameterizedTest(name = "{0} {1} separator {2}")
  @MethodSource("encodings")
  void everyEncodingReadsBackExactly(
      String label, String dtype, String separator, ZarrTestWriter.Codec codec) throws Exception {
    Path array = dir.resolve("a");
    ZarrTestWriter.write(array, spec(dtype, separator, codec));
    try (OmeZarrSource src = OmeZarrSource.open(array.toString())) {
      assertEquals(1, src.levels());
      assertEquals(2, src.channels());
      assertEquals(1, src.frames());
      assertEquals(List.of(19, 21, 13), List.of(src.dims(0)[0], src.dims(0)[1], src.dims(0)[2]));
      assertEquals(!dtype.endsWith("f4"), src.integer());
      for (int c = 0; c < 2; c++) {
        checkBox(src, dtype, c, new int[] {0, 0, 0}, new int[] {19, 21, 13});
        checkBox(src, dtype, c, new int[] {5, 14, 7}, new int[] {9, 7, 6});
        checkBox(src, dtype, c, new int[] {18, 20, 12}, new int[] {1, 1, 1});
      }
    }
  }

  static void checkBox(OmeZarrSource src, String dtype, int c, int[] min, int[] size)
      throws IOException {
    float[] out = new float[size[0] * size[1] * size[2]];
    src.read(0, 0, c, min, size, out);
    int i = 0;
    for (int z = 0; z < size[2]; z++) {
      for (int y = 0; y < size[1]; y++) {
        for (int x = 0; x < size[0]; x++, i++) {
          float want = (float) value(dtype, c, min[2] + z, min[1] + y, min[0] + x);
          if (want != out[i]) {
            fail(
                dtype
                    + " c "
                    + c
                    + " ("
                    + (min[0] + x)
                    + ","
                    + (min[1] + y)
                    + ","
                    + (min[2] + z)
                    + "): read "
                    + out[i]
                    + ", wrote "
                    + want);
          }
        }
      }
    }
  }

  @Test
  void aMissingChunkReadsAsTheFillValue() throws Exception {
    Path array = dir.resolve("a");
    ZarrTestWriter.Spec s = spec("<u2", ".", ZarrTestWriter.ZSTD);
    s.fill = "4242";
    s.skip = c -> c[0] == 1 && c[1] == 1 && c[2] == 0 && c[3] == 1;
    ZarrTestWriter.write(array, s);
    try (OmeZarrSource src = OmeZarrSource.open(array.toString())) {
      float[] out = new float[19 * 21 * 13];
      src.read(0, 0, 1, new int[] {0, 0, 0}, new int[] {19, 21, 13}, out);
      int i = 0;
      for (int z = 0; z < 13; z++) {
        for (int y = 0; y < 21; y++) {
          for (int x = 0; x < 19; x++, i++) {
            boolean missing = z >= 8 && y < 16 && x >= 12;
            float want = missing ? 4242 : (float) value("<u2", 1, z, y, x);
            assertEquals(want, out[i], "(" + x + "," + y + "," + z + ")");
          }
        }
      }
      // Channel 0 is all there.
      checkBox(src, "<u2", 0, new int[] {0, 0, 0}, new int[] {19, 21, 13});
    }
  }

  @Test
  void fillValuesNullAndNaNAreReadAsZeroAndNaN() throws Exception {
    for (String fill : List.of("null", "\"NaN\"", "-3.5")) {
      Path array = dir.resolve("f" + fill.hashCode());
      ZarrTestWriter.Spec s = spec("<f4", "/", ZarrTestWriter.NONE);
      s.fill = fill;
      s.skip = c -> true;
      ZarrTestWriter.write(array, s);
      try (OmeZarrSource src = OmeZarrSource.open(array.toString())) {
        float[] out = new float[8];
        src.read(0, 0, 0, new int[] {3, 3, 3}, new int[] {2, 2, 2}, out);
        float want = fill.equals("null") ? 0f : fill.contains("NaN") ? Float.NaN : -3.5f;
        for (float v : out) {
          assertEquals(Float.floatToIntBits(want), Float.floatToIntBits(v), fill);
        }
      }
    }
  }

  @Test
  void aCorruptChunkGivesAnErrorNamingTheArrayAndTheChunk() throws Exception {
    for (ZarrTestWriter.Codec codec :
        List.of(
            ZarrTestWriter.ZLIB,
            ZarrTestWriter.GZIP,
            ZarrTestWriter.ZSTD,
            ZarrTestWriter.blosc(Compressor.LZ4, 1, 1 << 16, false, false),
            ZarrTestWriter.NONE)) {
      Path array = dir.resolve("c" + codec.hashCode());
      ZarrTestWriter.write(array, spec("<u2", ".", codec));
      Path chunk = array.resolve("1.0.1.0");
      byte[] bytes = Files.readAllBytes(chunk);
      // Damage the middle and cut the end off.
      for (int i = bytes.length / 3; i < bytes.length / 2; i++) {
        bytes[i] ^= (byte) 0x5A;
      }
      Files.write(chunk, java.util.Arrays.copyOf(bytes, bytes.length * 3 / 4));
      try (OmeZarrSource src = OmeZarrSource.open(array.toString())) {
        float[] out = new float[19 * 21 * 13];
        IOException e =
            assertThrows(
                IOException.class,
                () -> src.read(0, 0, 1, new int[] {0, 0, 0}, new int[] {19, 21, 13}, out),
                codec.json());
        assertTrue(e.getMessage().contains("chunk 1.0.1.0"), e.getMessage());
        assertTrue(e.getMessage().contains(array.toString()), e.getMessage());
        // The other chunks still read.
        checkBox(src, "<u2", 0, new int[] {0, 0, 0}, new int[] {19, 21, 13});
      }
    }
  }

  @Test
  void threadsThatNeedTheSameChunkAtOnceFetchItOnce() throws Exception {
    Path array = dir.resolve("a");
    ZarrTestWriter.write(array, spec("<u2", ".", ZarrTestWriter.ZSTD));
    DirectoryStore files = new DirectoryStore(array);
    java.util.Map<String, java.util.concurrent.atomic.AtomicInteger> gets =
        new java.util.concurrent.ConcurrentHashMap<>();
    ZarrStore slow =
        new ZarrStore() {
          @Override
          public byte[] get(String key) throws IOException {
            gets.computeIfAbsent(key, k -> new java.util.concurrent.atomic.AtomicInteger())
                .incrementAndGet();
            if (!key.startsWith(".")) {
              try {
                Thread.sleep(30); // a slow store: the threads overlap
              } catch (InterruptedException e) {
                throw new IOException(e);
              }
            }
            return files.get(key);
          }

          @Override
          public String describe(String key) {
            return files.describe(key);
          }
        };
    try (OmeZarrSource src = OmeZarrSource.open(slow, "slow")) {
      ExecutorService pool = Executors.newFixedThreadPool(4);
      try {
        List<Future<?>> jobs = new ArrayList<>();
        java.util.concurrent.CountDownLatch start = new java.util.concurrent.CountDownLatch(1);
        for (int t = 0; t < 4; t++) {
          jobs.add(
              pool.submit(
                  () -> {
                    start.await();
                    checkBox(src, "<u2", 1, new int[] {0, 0, 0}, new int[] {19, 21, 13});
                    return null;
                  }));
        }
        start.countDown();
        for (Future<?> job : jobs) {
          job.get(60, TimeUnit.SECONDS);
        }
      } finally {
        pool.shutdownNow();
      }
    }
    gets.forEach(
        (key, n) -> {
          if (!key.startsWith(".")) {
            assertEquals(1, n.get(), key + " fetched " + n + " times");
          }
        });
    assertEquals(8, gets.keySet().stream().filter(k -> k.startsWith("1.")).count());
  }

  @Test
  void aDatasetPathOutsideTheStoreIsRefused() throws Exception {
    Path root = dir.resolve("img");
    ZarrTestWriter.writeMultiscales(root, "zyx", new double[][] {{1, 1, 1}}, null, null);
    Files.writeString(
        root.resolve(".zattrs"),
        Files.readString(root.resolve(".zattrs")).replace("\"0\"", "\"../a\""));
    ZarrTestWriter.write(dir.resolve("a"), spec("<u2", ".", ZarrTestWriter.NONE));
    IOException e = assertThrows(IOException.class, () -> OmeZarrSource.open(root.toString()));
    assertTrue(e.getMessage().contains("not a key inside"), e.getMessage());
  }

  @Test
  void severalThreadsReadingAtOnceReadWhatWasWritten() throws Exception {
    Path array = dir.resolve("a");
    ZarrTestWriter.write(
        array, spec("<u2", ".", ZarrTestWriter.blosc(Compressor.LZ4, 1, 1 << 16, false, false)));
    try (OmeZarrSource src = OmeZarrSource.open(array.toString())) {
      ExecutorService pool = Executors.newFixedThreadPool(4);
      try {
        List<Future<?>> jobs = new ArrayList<>();
        for (int t = 0; t < 4; t++) {
          int seed = t;
          jobs.add(
              pool.submit(
                  () -> {
                    Random r = new Random(seed);
                    for (int n = 0; n < 200; n++) {
                      int[] d = {19, 21, 13};
                      int[] min = new int[3];
                      int[] size = new int[3];
                      for (int k = 0; k < 3; k++) {
                        min[k] = r.nextInt(d[k]);
                        size[k] = 1 + r.nextInt(d[k] - min[k]);
                      }
                      checkBox(src, "<u2", r.nextInt(2), min, size);
                    }
                    return null;
                  }));
        }
        for (Future<?> job : jobs) {
          job.get(60, TimeUnit.SECONDS);
        }
      } finally {
        pool.shutdownNow();
      }
    }
  }
}
