package org.leversc.fiji.plugin;

import ij.ImagePlus;
import ij.ImageStack;
import ij.VirtualStack;
import ij.process.ByteProcessor;
import ij.process.ImageProcessor;
import ij.process.ShortProcessor;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicInteger;

/**
 * A virtual stack whose planes are generated on demand (8- or 16-bit), counting the planes it
 * serves; a gate can hold every read past a number of them until it is opened, so that a test sees
 * what was read before anything else could be. Its in-memory twin has the same planes and labels.
 */
final class GeneratedVirtualStack extends VirtualStack {

  private final int w;
  private final int h;
  private final int n;
  private final boolean bytes;
  private final AtomicInteger served = new AtomicInteger();
  private final CountDownLatch gate = new CountDownLatch(1);
  private final CountDownLatch reached = new CountDownLatch(1);
  private volatile int free = Integer.MAX_VALUE;

  GeneratedVirtualStack(int w, int h, int n, boolean bytes) {
    super(w, h, n);
    this.w = w;
    this.h = h;
    this.n = n;
    this.bytes = bytes;
  }

  /** The stored value of plane {@code p} (1-based) at (x, y). */
  int value(int p, int x, int y) {
    int v = (p * 131 + x * 17 + y * 7) % 5000;
    return bytes ? v % 251 : 30000 + v;
  }

  /** Planes served so far. */
  int served() {
    return served.get();
  }

  /** From now on, reads past {@code more} further planes wait until {@link #open()}. */
  void holdAfter(int more) {
    free = served.get() + more;
  }

  /**
   * Waits until a read is held: from then on no plane is served until {@link #open()}.
   *
   * @throws IllegalStateException where none is held within 60 s
   */
  void awaitHeld() throws InterruptedException {
    if (!reached.await(60, TimeUnit.SECONDS)) {
      throw new IllegalStateException("no read reached the gate");
    }
  }

  /** Lets every held and later read through. */
  void open() {
    gate.countDown();
  }

  @Override
  public ImageProcessor getProcessor(int p) {
    if (served.get() >= free) {
      reached.countDown();
      try {
        if (!gate.await(60, TimeUnit.SECONDS)) {
          throw new IllegalStateException("the test never opened the gate");
        }
      } catch (InterruptedException e) {
        Thread.currentThread().interrupt();
        throw new IllegalStateException("interrupted at plane " + p, e);
      }
    }
    ImageProcessor ip = plane(p);
    served.incrementAndGet();
    return ip;
  }

  private ImageProcessor plane(int p) {
    if (bytes) {
      byte[] px = new byte[w * h];
      for (int y = 0; y < h; y++) {
        for (int x = 0; x < w; x++) {
          px[x + w * y] = (byte) value(p, x, y);
        }
      }
      return new ByteProcessor(w, h, px);
    }
    short[] px = new short[w * h];
    for (int y = 0; y < h; y++) {
      for (int x = 0; x < w; x++) {
        px[x + w * y] = (short) value(p, x, y);
      }
    }
    return new ShortProcessor(w, h, px, null);
  }

  /** Channel names on the first plane of each channel (as a hyperstack's labels name them). */
  @Override
  public String getSliceLabel(int p) {
    return p == 1 ? "nuclei" : p == 2 ? "membrane" : null;
  }

  /** The same planes and labels in memory. */
  ImageStack inMemory() {
    ImageStack s = new ImageStack(w, h);
    for (int p = 1; p <= n; p++) {
      s.addSlice(getSliceLabel(p), plane(p));
    }
    return s;
  }

  /** An image of this stack, 1 µm voxels but 2 µm planes, as C channels, Z slices, T frames. */
  ImagePlus image(String title, int c, int z, int t) {
    return calibrated(new ImagePlus(title, this), c, z, t);
  }

  /** The in-memory twin of {@link #image}. */
  ImagePlus twin(String title, int c, int z, int t) {
    return calibrated(new ImagePlus(title, inMemory()), c, z, t);
  }

  private static ImagePlus calibrated(ImagePlus imp, int c, int z, int t) {
    imp.setDimensions(c, z, t);
    imp.getCalibration().pixelWidth = 1;
    imp.getCalibration().pixelHeight = 1;
    imp.getCalibration().pixelDepth = 2;
    imp.getCalibration().setUnit("µm");
    return imp;
  }
}
