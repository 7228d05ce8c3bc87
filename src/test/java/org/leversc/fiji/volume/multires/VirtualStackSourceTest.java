package org.leversc.fiji.volume.multires;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import ij.ImagePlus;
import ij.VirtualStack;
import ij.process.ByteProcessor;
import ij.process.ImageProcessor;
import ij.process.ShortProcessor;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicInteger;
import org.junit.jupiter.api.Test;

class VirtualStackSourceTest {

  /** A virtual stack that makes its planes on demand and counts (and checks) the reads. */
  static final class Generated extends VirtualStack {
    final int w;
    final int h;
    final boolean bytes;
    final AtomicInteger reads = new AtomicInteger();
    final AtomicInteger inside = new AtomicInteger();
    volatile boolean overlapped;

    Generated(int w, int h, int n, boolean bytes) {
      super(w, h, n);
      this.w = w;
      this.h = h;
      this.bytes = bytes;
    }

    static int value(int n, int x, int y) {
      return (n * 7 + x * 3 + y * 11) % 250;
    }

    @Override
    public ImageProcessor getProcessor(int n) {
      if (inside.incrementAndGet() > 1) {
        overlapped = true;
      }
      try {
        Thread.onSpinWait();
        reads.incrementAndGet();
        ImageProcessor ip = bytes ? new ByteProcessor(w, h) : new ShortProcessor(w, h);
        for (int y = 0; y < h; y++) {
          for (int x = 0; x < w; x++) {
            ip.set(x, y, value(n, x, y) + (bytes ? 0 : 1000));
          }
        }
        return ip;
      } finally {
        inside.decrementAndGet();
      }
    }
  }

  /**
   * A virtual stack whose first read, once armed, waits (up to a second) for a second read to come
   * in beside it, and notes whether one did.
   */
  static final class Gated extends VirtualStack {
    final CountDownLatch firstIn = new CountDownLatch(1);
    final CountDownLatch secondIn = new CountDownLatch(1);
    final AtomicInteger inside = new AtomicInteger();
    volatile boolean armed;
    volatile boolean overlapped;

    Gated(int w, int h, int n) {
      super(w, h, n);
    }

    @Override
    public ImageProcessor getProcessor(int n) {
      try {
        if (inside.incrementAndGet() > 1) {
          overlapped = true;
          secondIn.countDown();
        } else if (armed && firstIn.getCount() > 0) {
          firstIn.countDown();
          secondIn.await(1, TimeUnit.SECONDS);
        }
        return new ByteProcessor(getWidth(), getHeight());
      } catch (InterruptedException e) {
        throw new IllegalStateException(e);
      } finally {
        inside.decrementAndGet();
      }
    }
  }

  private static ImagePlus image(Generated stack, int c, int z, int t) {
    ImagePlus imp = new ImagePlus("virtual", stack);
    imp.setDimensions(c, z, t);
    imp.getCalibration().pixelWidth = 0.5;
    imp.getCalibration().pixelHeight = 0.5;
    imp.getCalibration().pixelDepth = 2;
    return imp;
  }

  @Test
  void boxesReadTheRightPlanesOfChannelsAndTimePoints() throws Exception {
    Generated stack = new Generated(40, 30, 2 * 5 * 3, false);
    ImagePlus imp = image(stack, 2, 5, 3);
    assertTrue(imp.getStack().isVirtual());
    VirtualStackSource s = new VirtualStackSource(imp);
    assertEquals(1, s.levels());
    assertArrayEquals(new int[] {40, 30, 5}, s.dims(0));
    assertArrayEquals(new double[] {0.5, 0.5, 2}, s.voxelSize(0));
    assertEquals(new org.leversc.fiji.volume.ImagePlusSource(imp).unit(), s.unit());
    imp.getCalibration().setUnit("mm");
    assertEquals("mm", new VirtualStackSource(imp).unit(), "the calibration's unit");
    assertEquals(2, s.channels());
    assertEquals(3, s.frames());
    assertTrue(s.integer());
    int[] min = {3, 4, 1};
    int[] size = {20, 10, 3};
    float[] out = new float[20 * 10 * 3];
    s.read(0, 2, 1, min, size, out);
    int i = 0;
    for (int z = 0; z < 3; z++) {
      int n = imp.getStackIndex(2, z + 2, 3);
      for (int y = 0; y < 10; y++) {
        for (int x = 0; x < 20; x++) {
          assertEquals(1000 + Generated.value(n, x + 3, y + 4), out[i++]);
        }
      }
    }
  }

  @Test
  void planesAreReadOnceForNeighbouringBoxesAndNeverConcurrently() throws Exception {
    Generated stack = new Generated(64, 64, 16, false);
    VirtualStackSource s = new VirtualStackSource(image(stack, 1, 16, 1));
    stack.reads.set(0); // ImagePlus reads a plane of its own when it is made
    ExecutorService pool = Executors.newFixedThreadPool(4);
    try {
      List<Future<?>> f = new ArrayList<>();
      for (int k = 0; k < 8; k++) {
        int x0 = 8 * k;
        f.add(
            pool.submit(
                () -> {
                  float[] out = new float[8 * 64 * 16];
                  s.read(0, 0, 0, new int[] {x0, 0, 0}, new int[] {8, 64, 16}, out);
                  return null;
                }));
      }
      for (Future<?> r : f) {
        r.get();
      }
    } finally {
      pool.shutdownNow();
    }
    assertEquals(16, stack.reads.get(), "each plane read once: the planes read last are kept");
    assertTrue(!stack.overlapped, "reads of one virtual stack are serialized");
  }

  @Test
  void twoSourcesOfOneStackNeverReadItAtOnce() throws Exception {
    for (boolean copy : new boolean[] {false, true}) {
      Gated stack = new Gated(16, 16, 2);
      ImagePlus imp = new ImagePlus("virtual", stack);
      VirtualStackSource first = new VirtualStackSource(imp);
      // A second figure of the image has a source of its own; keeping() copies one.
      VirtualStackSource second =
          copy ? first.keeping(first.planeBytes()) : new VirtualStackSource(imp);
      stack.armed = true;
      ExecutorService pool = Executors.newSingleThreadExecutor();
      try {
        Future<?> reading =
            pool.submit(
                () -> {
                  first.read(0, 0, 0, new int[] {0, 0, 0}, new int[] {16, 16, 1}, new float[256]);
                  return null;
                });
        assertTrue(stack.firstIn.await(20, TimeUnit.SECONDS), "the first read began");
        second.read(0, 0, 0, new int[] {0, 0, 1}, new int[] {16, 16, 1}, new float[256]);
        reading.get();
      } finally {
        pool.shutdownNow();
      }
      assertTrue(!stack.overlapped, (copy ? "a copy" : "another source") + " read it at once");
    }
  }

  @Test
  void eightBitStacksKeepTheirRangeAndGetDerivedLevels() throws Exception {
    Generated stack = new Generated(300, 20, 10, true);
    ImagePlus imp = image(stack, 1, 10, 1);
    VirtualStackSource s = new VirtualStackSource(imp);
    assertEquals(0, s.channelInfo().get(0).min());
    assertEquals(255, s.channelInfo().get(0).max());
    try (MultiResolutionImage img =
        MultiResolutionImage.open(s, new CacheBudgets(1 << 20, 16L << 20))) {
      assertEquals(2, img.grid().levels(), "300 wide: one derived level");
      // 0.5 × 0.5 × 2 µm voxels: x and y are halved, z (already coarser) is not.
      assertArrayEquals(new int[] {150, 10, 10}, img.volume().geometry().dims());
      var ci = img.volume().channelInfo().get(0);
      assertEquals(0, ci.min());
      assertEquals(255, ci.max());
      int n = imp.getStackIndex(1, 4, 1);
      assertEquals(Generated.value(n, 17, 9), img.raw(0, 0, 17, 9, 3));
    }
  }

  @Test
  void thePlanesKeptAreBoundedByTheirBytes() throws Exception {
    Generated stack = new Generated(50, 40, 10, false);
    VirtualStackSource s = new VirtualStackSource(image(stack, 1, 10, 1), 3 * 50 * 40 * 2);
    assertEquals(3 * 50 * 40 * 2, s.planeCacheBytes());
    stack.reads.set(0);
    float[] out = new float[50 * 40 * 10];
    s.read(0, 0, 0, new int[3], new int[] {50, 40, 10}, out);
    assertEquals(10, stack.reads.get());
    s.read(0, 0, 0, new int[] {0, 0, 7}, new int[] {50, 40, 3}, out);
    assertEquals(10, stack.reads.get(), "the last three planes are kept");
    s.read(0, 0, 0, new int[] {0, 0, 6}, new int[] {50, 40, 1}, out);
    assertEquals(11, stack.reads.get(), "an older one was let go");
  }

  @Test
  void anInterruptedReaderReadsNoFurtherPlane() throws Exception {
    Generated stack = new Generated(20, 10, 6, true);
    VirtualStackSource s = new VirtualStackSource(image(stack, 1, 6, 1));
    float[] out = new float[20 * 10 * 3];
    s.read(0, 0, 0, new int[3], new int[] {20, 10, 3}, out);
    stack.reads.set(0);
    Thread.currentThread().interrupt();
    try {
      s.read(0, 0, 0, new int[3], new int[] {20, 10, 3}, out); // kept planes: no read
      assertThrows(
          java.io.InterruptedIOException.class,
          () -> s.read(0, 0, 0, new int[] {0, 0, 3}, new int[] {20, 10, 3}, new float[600]));
    } finally {
      assertTrue(Thread.interrupted(), "the interrupt is left for the caller to see");
    }
    assertEquals(0, stack.reads.get(), "a closed image's fill and loaders stop at the next plane");
    s.read(0, 0, 0, new int[] {0, 0, 3}, new int[] {20, 10, 3}, new float[600]);
    assertEquals(3, stack.reads.get());
  }

  @Test
  void signed16BitCalibrationGivesTheValuesImageJShows() throws Exception {
    Generated stack = new Generated(20, 10, 4, false);
    ImagePlus imp = image(stack, 1, 4, 1);
    imp.getCalibration().setSigned16BitCalibration();
    VirtualStackSource s = new VirtualStackSource(imp);
    assertTrue(s.integer(), "a straight line with integer coefficients keeps integers");
    float[] out = new float[1];
    s.read(0, 0, 0, new int[] {7, 3, 2}, new int[] {1, 1, 1}, out);
    int n = imp.getStackIndex(1, 3, 1);
    assertEquals(1000 + Generated.value(n, 7, 3) - 32768, out[0]);
  }

  @Test
  void keepingThePlanesThePreviewFillNeedsReadsEachPlaneAboutOnce() throws Exception {
    // 256×256×600 in 1 µm voxels under a 32 MiB RAM cache: the preview is 64×64×150 (f = 4),
    // four fill units side by side, each 32 preview planes (128 planes of the stack) deep.
    CacheBudgets b = new CacheBudgets(64L << 20, 32L << 20);
    int z = 600;
    long plane = 256 * 256 * 2;
    for (boolean sized : new boolean[] {true, false}) {
      Generated stack = new Generated(256, 256, z, false);
      ImagePlus imp = new ImagePlus("fill", stack);
      imp.getCalibration().pixelDepth = 1;
      VirtualStackSource s = new VirtualStackSource(imp, 1);
      long want = s.previewPlaneBytes(256, MultiResolutionImage.coarseBytes(b));
      assertEquals((32 * 4 + 2) * plane, want, "a unit's depth of planes and two");
      VirtualStackSource kept = s.keeping(sized ? want : 32 * plane);
      stack.reads.set(0);
      try (MultiResolutionImage img = MultiResolutionImage.open(kept, b)) {
        assertArrayEquals(new int[] {64, 64, 150}, img.volume().geometry().dims());
        assertTrue(img.awaitPreviewFilled(60_000));
      }
      int reads = stack.reads.get();
      if (sized) {
        assertTrue(reads <= 1.5 * z, reads + " plane reads for " + z + " planes");
      } else {
        assertTrue(reads > 2 * z, "fewer planes kept: units read them again (" + reads + ")");
      }
    }
  }

  @Test
  void anImageJVirtualStackOfTiffFilesReadsAsTheSamePlanesInMemory(
      @org.junit.jupiter.api.io.TempDir java.nio.file.Path dir) throws Exception {
    // As File › Import › Image Sequence… (virtual) opens a folder of planes.
    ij.ImageStack planes = new ij.ImageStack(40, 30);
    for (int n = 1; n <= 6; n++) {
      ShortProcessor ip = new ShortProcessor(40, 30);
      for (int p = 0; p < 40 * 30; p++) {
        ip.set(p, (p * 13 + n * 977) % 60000);
      }
      String name = String.format("plane%02d.tif", n);
      assertTrue(ij.IJ.saveAsTiff(new ImagePlus(name, ip), dir.resolve(name).toString()));
      planes.addSlice(name, ip);
    }
    VirtualStack files = new VirtualStack(40, 30, null, dir.toString() + java.io.File.separator);
    for (int n = 1; n <= 6; n++) {
      files.addSlice(String.format("plane%02d.tif", n));
    }
    ImagePlus imp = new ImagePlus("files", files);
    assertTrue(imp.getStack().isVirtual());
    VirtualStackSource s = new VirtualStackSource(imp);
    assertArrayEquals(new int[] {40, 30, 6}, s.dims(0));
    float[] out = new float[20 * 10 * 4];
    s.read(0, 0, 0, new int[] {5, 7, 1}, new int[] {20, 10, 4}, out);
    int i = 0;
    for (int z = 1; z < 5; z++) {
      for (int y = 7; y < 17; y++) {
        for (int x = 5; x < 25; x++) {
          assertEquals(planes.getProcessor(z + 1).get(x, y), out[i++], "plane " + (z + 1));
        }
      }
    }
  }
}
