package org.leversc.fiji.volume.multires;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import net.imglib2.Cursor;
import net.imglib2.RandomAccessibleInterval;
import net.imglib2.img.array.ArrayImg;
import net.imglib2.img.array.ArrayImgs;
import net.imglib2.img.basictypeaccess.array.ShortArray;
import net.imglib2.type.numeric.RealType;
import net.imglib2.type.numeric.integer.UnsignedShortType;
import net.imglib2.view.Views;
import org.junit.jupiter.api.Test;

class ImgLib2LevelsTest {

  /** Value at (x, y, c, z) of a level: increasing along every axis, within uint16. */
  private static int value(int level, int x, int y, int c, int z) {
    return 1 + x + 64 * y + 1_300 * z + 20_000 * c + 10 * level;
  }

  /** An XYCZ uint16 image. */
  private static ArrayImg<UnsignedShortType, ShortArray> level(
      int level, int x, int y, int c, int z) {
    ArrayImg<UnsignedShortType, ShortArray> img = ArrayImgs.unsignedShorts(x, y, c, z);
    Cursor<UnsignedShortType> cur = img.localizingCursor();
    while (cur.hasNext()) {
      cur.fwd();
      cur.get()
          .set(
              value(
                  level,
                  cur.getIntPosition(0),
                  cur.getIntPosition(1),
                  cur.getIntPosition(2),
                  cur.getIntPosition(3)));
    }
    return img;
  }

  @Test
  void levelsAreReadLazilyAByBoxInTheNamedAxisOrder() throws Exception {
    List<RandomAccessibleInterval<? extends RealType<?>>> levels = new ArrayList<>();
    levels.add(level(0, 11, 8, 2, 6));
    // Level 1 placed at a non-zero origin: reads are relative to each image's own min.
    levels.add(Views.translate(level(1, 6, 4, 2, 3), 5, -2, 0, 7));
    ImgLib2Levels s = new ImgLib2Levels("img", levels, "xycz", new double[] {0.5, 0.5, 2});
    assertEquals(2, s.levels());
    assertEquals(2, s.channels());
    assertEquals(1, s.frames());
    assertTrue(s.integer());
    assertArrayEquals(new int[] {11, 8, 6}, s.dims(0));
    assertArrayEquals(new int[] {6, 4, 3}, s.dims(1));
    assertArrayEquals(new double[] {1, 1, 4}, s.voxelSize(1), "11 → 6 is a factor of 2");
    for (int l = 0; l < 2; l++) {
      int[] d = s.dims(l);
      int[] min = {1, 1, 1};
      int[] size = {d[0] - 2, d[1] - 1, d[2] - 1};
      float[] out = new float[size[0] * size[1] * size[2]];
      s.read(l, 0, 1, min, size, out);
      int i = 0;
      for (int z = 0; z < size[2]; z++) {
        for (int y = 0; y < size[1]; y++) {
          for (int x = 0; x < size[0]; x++) {
            assertEquals(value(l, x + 1, y + 1, 1, z + 1), out[i++]);
          }
        }
      }
    }
  }

  @Test
  void readsFromManyThreadsAgree() throws Exception {
    ImgLib2Levels s =
        new ImgLib2Levels("img", List.of(level(0, 40, 30, 1, 20)), "XYCZ", new double[] {1, 1, 1});
    ExecutorService pool = Executors.newFixedThreadPool(4);
    try {
      List<Future<Boolean>> f = new ArrayList<>();
      for (int k = 0; k < 16; k++) {
        int z0 = k % 10;
        f.add(
            pool.submit(
                () -> {
                  float[] out = new float[40 * 30 * 10];
                  s.read(0, 0, 0, new int[] {0, 0, z0}, new int[] {40, 30, 10}, out);
                  for (int i = 0; i < out.length; i++) {
                    int x = i % 40;
                    int y = (i / 40) % 30;
                    int z = i / 1200 + z0;
                    if (out[i] != value(0, x, y, 0, z)) {
                      return false;
                    }
                  }
                  return true;
                }));
      }
      for (Future<Boolean> r : f) {
        assertTrue(r.get());
      }
    } finally {
      pool.shutdownNow();
    }
  }

  @Test
  void ratiosThatAreNotIntegerSubsamplingsStayRatios() {
    assertEquals(2, ImgLib2Levels.factor(1001, 501));
    assertEquals(2, ImgLib2Levels.factor(1001, 500));
    assertEquals(4, ImgLib2Levels.factor(1000, 250));
    assertEquals(1000 / 300.0, ImgLib2Levels.factor(1000, 300));
    assertEquals(1, ImgLib2Levels.factor(7, 7));
  }

  @Test
  void mismatchedLevelsAndAxesAreRefusedNamingWhatIsWrong() {
    var a = level(0, 8, 8, 2, 4);
    var b = level(1, 4, 4, 3, 2);
    var e =
        assertThrows(
            IllegalArgumentException.class,
            () -> new ImgLib2Levels("x", List.of(a, b), "XYCZ", new double[] {1, 1, 1}));
    assertTrue(e.getMessage().contains("level 1"), e.getMessage());
    assertThrows(
        IllegalArgumentException.class,
        () -> new ImgLib2Levels("x", List.of(a), "XYZ", new double[] {1, 1, 1}));
    assertThrows(
        IllegalArgumentException.class,
        () -> new ImgLib2Levels("x", List.of(a), "XYQZ", new double[] {1, 1, 1}));
    assertThrows(
        IllegalArgumentException.class,
        () -> new ImgLib2Levels("x", List.of(), "XYCZ", new double[] {1, 1, 1}));
  }

  @Test
  void floatLevelsAreNotIntegerAndGivenVoxelSizesAreKept() {
    var f = ArrayImgs.floats(8, 8, 8);
    var g = ArrayImgs.floats(4, 4, 8);
    ImgLib2Levels s =
        new ImgLib2Levels(
            "f",
            List.of(f, g),
            "XYZ",
            new double[] {1, 1, 1},
            new double[][] {{1, 1, 1}, {2, 2, 1}},
            null);
    assertFalse(s.integer());
    assertArrayEquals(new double[] {2, 2, 1}, s.voxelSize(1));
  }

  @Test
  void anImageOfImgLib2LevelsShowsTheirValues() throws Exception {
    List<RandomAccessibleInterval<? extends RealType<?>>> levels =
        List.of(level(0, 64, 40, 2, 30), level(1, 32, 20, 2, 15));
    ImgLib2Levels s = new ImgLib2Levels("img", levels, "XYCZ", new double[] {1, 1, 1});
    try (MultiResolutionImage img =
        MultiResolutionImage.open(s, new CacheBudgets(1 << 20, 16L << 20))) {
      assertArrayEquals(new int[] {32, 20, 15}, img.volume().geometry().dims());
      assertEquals(value(0, 63, 39, 1, 29), img.raw(0, 1, 63, 39, 29));
      var ci = img.volume().channelInfo().get(1);
      // the coarsest level's range, widened where level 0's sample reaches further
      assertTrue(ci.min() <= value(1, 0, 0, 1, 0) && ci.min() >= value(0, 0, 0, 1, 0));
      assertTrue(ci.max() >= value(1, 31, 19, 1, 14) && ci.max() <= value(0, 63, 39, 1, 29));
      assertEquals(value(1, 5, 6, 1, 7) - ci.min(), img.volume().raw(0, 1, 5 + 32 * (6 + 20 * 7)));
    }
  }

  @Test
  void aLevelFarLargerThanMemoryIsReadLazilyOnlyWhereABoxAsks() throws Exception {
    // 20000 × 20000 × 20000 voxels, computed where accessed and counted.
    java.util.concurrent.atomic.AtomicLong evaluated = new java.util.concurrent.atomic.AtomicLong();
    var fn =
        new net.imglib2.position.FunctionRandomAccessible<UnsignedShortType>(
            3,
            (pos, t) -> {
              evaluated.incrementAndGet();
              t.set(
                  (pos.getIntPosition(0) + 3 * pos.getIntPosition(1) + 5 * pos.getIntPosition(2))
                      & 0xffff);
            },
            UnsignedShortType::new);
    RandomAccessibleInterval<UnsignedShortType> huge =
        Views.interval(fn, new long[] {0, 0, 0}, new long[] {19999, 19999, 19999});
    // Level 1 in cells, as N5 readers give them.
    var cells =
        new net.imglib2.img.cell.CellImgFactory<>(new UnsignedShortType(), 16).create(25, 25, 25);
    ImgLib2Levels s =
        new ImgLib2Levels("lazy", List.of(huge, cells), "XYZ", new double[] {1, 1, 1});
    assertArrayEquals(new double[] {800, 800, 800}, s.voxelSize(1));
    float[] out = new float[34 * 34 * 34];
    s.read(0, 0, 0, new int[] {12000, 5000, 19966}, new int[] {34, 34, 34}, out);
    assertEquals(34 * 34 * 34, evaluated.get(), "only the box was read");
    assertEquals((12033 + 3 * 5033 + 5 * 19999) & 0xffff, out[out.length - 1]);
    float[] c = new float[25 * 25 * 25];
    s.read(1, 0, 0, new int[3], new int[] {25, 25, 25}, c);
    assertEquals(0, c[12345]);
  }
}
