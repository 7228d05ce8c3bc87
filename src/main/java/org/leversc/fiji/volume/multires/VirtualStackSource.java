package org.leversc.fiji.volume.multires;

import ij.ImagePlus;
import ij.ImageStack;
import ij.process.ImageProcessor;
import java.io.IOException;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.leversc.fiji.volume.ImagePlusSource;

/**
 * An ImageJ image whose stack is virtual ({@link ImageStack#isVirtual()}: planes read from disk on
 * demand) as a one-level source; {@link MultiResolutionImage} derives the coarser levels ({@link
 * DownsampledLevels}). Planes are read through {@link ImageStack#getProcessor} one at a time, never
 * the whole stack: virtual stacks are not guaranteed thread-safe, so the reads of one stack are
 * serialized (across every source of it), and the planes read last are kept (up to {@link
 * #planeCacheBytes()}, as the stack gives them: 8/16/32-bit or RGB) because neighbouring bricks
 * read the same planes. A thread that is interrupted (a closed image's preview fill and brick
 * loaders are) reads no further plane. Channels, calibration (its unit too), a 16-bit calibration
 * function (signed 16-bit), names, colours, LUTs (colour maps and label LUTs) and display ranges
 * are read as {@link ImagePlusSource} reads them (RGB becomes three channels), so that a virtual
 * stack shows and picks as the same image in core; 8-bit and RGB data keep the range 0…255 (SPEC
 * §2), wider data is normalized over the coarsest level.
 */
public final class VirtualStackSource implements MultiResolutionSource {

  private final ImagePlus imp;
  private final ImageStack stack;
  private final SourceMetadata metadata;
  private final int[] dims;
  private final boolean rgb;
  private final int bits;
  private final float[] cTable; // 16-bit calibration function, or null
  private final long cacheBytes;
  private final LinkedHashMap<Integer, Object> planes = new LinkedHashMap<>(16, 0.75f, true);
  private long cachedBytes;

  /** A source reading {@code imp}'s stack plane by plane, keeping the default bytes of planes. */
  public VirtualStackSource(ImagePlus imp) {
    this(imp, defaultPlaneCacheBytes());
  }

  /**
   * A source reading {@code imp}'s stack plane by plane.
   *
   * @param planeCacheBytes bytes of recently read planes to keep (at least one plane is): a brick
   *     reads {@link BrickGrid#PADDED} planes, so bricks side by side read each plane once where
   *     that many planes fit
   */
  public VirtualStackSource(ImagePlus imp, long planeCacheBytes) {
    if (imp == null || imp.getStack() == null) {
      throw new IllegalArgumentException("no image");
    }
    this.imp = imp;
    this.stack = imp.getStack();
    ImagePlusSource meta = new ImagePlusSource(imp);
    this.dims = new int[] {imp.getWidth(), imp.getHeight(), imp.getNSlices()};
    this.rgb = imp.getType() == ImagePlus.COLOR_RGB;
    this.bits = imp.getBitDepth();
    ij.measure.Calibration cal = imp.getCalibration();
    this.cTable = bits == 16 && cal != null && cal.calibrated() ? cal.getCTable() : null;
    this.cacheBytes = Math.max(planeBytes(), planeCacheBytes); // dims and bits are set
    boolean bytes = bits == 8 || bits == 24;
    List<SourceChannel> info = new ArrayList<>();
    for (int c = 0; c < meta.channels(); c++) {
      double[] display = meta.displayRange(c);
      info.add(
          new SourceChannel(
              meta.channelName(c),
              meta.channelColor(c),
              bytes ? 0 : Double.NaN,
              bytes ? 255 : Double.NaN,
              display != null ? display[0] : Double.NaN,
              display != null ? display[1] : Double.NaN,
              meta.labelChannel(c),
              meta.channelMap(c)));
    }
    this.metadata =
        new SourceMetadata(
            imp.getTitle(),
            new int[][] {dims},
            new double[][] {meta.voxelSize()},
            meta.channels(),
            imp.getNFrames(),
            info,
            meta.integerValues(),
            meta.unit());
  }

  /** The same source keeping {@code planeCacheBytes} of planes (at least one plane). */
  private VirtualStackSource(VirtualStackSource o, long planeCacheBytes) {
    this.imp = o.imp;
    this.stack = o.stack;
    this.metadata = o.metadata;
    this.dims = o.dims;
    this.rgb = o.rgb;
    this.bits = o.bits;
    this.cTable = o.cTable;
    this.cacheBytes = Math.max(planeBytes(), planeCacheBytes);
  }

  /**
   * This source keeping {@code bytes} of planes instead (at least one plane), with nothing read
   * yet.
   */
  public VirtualStackSource keeping(long bytes) {
    return new VirtualStackSource(this, bytes);
  }

  /** Bytes of one plane as the stack gives it. */
  public long planeBytes() {
    return (bits == 8 ? 1L : bits == 16 ? 2L : 4L) * dims[0] * dims[1];
  }

  /**
   * The bytes of planes that let the background fill of this source's preview read each plane about
   * once: a unit of the fill is {@link BrickGrid#SIZE} preview planes deep, each averaging f planes
   * of the stack (f the derived levels' factor along z, where they are derived to fit {@code
   * maxSide} and {@code coarseBytes}, as {@link MultiResolutionImage#open} derives them), and the
   * units beside it read the same planes; a level-0 brick reads {@link BrickGrid#PADDED}. Fewer
   * planes kept make each unit read its planes again.
   */
  public long previewPlaneBytes(int maxSide, long coarseBytes) {
    MultiResolutionSource fitted = DownsampledLevels.toFit(this, maxSide, coarseBytes);
    int dz = fitted.dims(fitted.levels() - 1)[2];
    long f = (dims[2] + dz - 1) / dz;
    long planes = Math.min(dims[2], Math.max(BrickGrid.PADDED, BrickGrid.SIZE * f + 2));
    return planes * planeBytes();
  }

  /** The default bytes of planes kept: 64 MiB or a sixteenth of the heap, whichever is less. */
  public static long defaultPlaneCacheBytes() {
    return Math.min(64L << 20, Runtime.getRuntime().maxMemory() / 16);
  }

  /** Bytes of planes kept (at least one plane). */
  public long planeCacheBytes() {
    return cacheBytes;
  }

  @Override
  public SourceMetadata sourceMetadata() {
    return metadata;
  }

  @Override
  public void read(int level, int time, int channel, int[] min, int[] size, float[] out)
      throws IOException {
    Boxes.check(this, level, time, channel, min, size, out);
    int w = dims[0];
    int i = 0;
    int shift = rgb ? 16 - 8 * (channel % 3) : 0;
    for (int z = 0; z < size[2]; z++) {
      int n = imp.getStackIndex((rgb ? channel / 3 : channel) + 1, min[2] + z + 1, time + 1);
      Object px = plane(n);
      for (int y = 0; y < size[1]; y++) {
        int row = w * (min[1] + y) + min[0];
        if (px instanceof byte[] b) {
          for (int x = 0; x < size[0]; x++) {
            out[i++] = b[row + x] & 0xff;
          }
        } else if (px instanceof short[] s && cTable != null) {
          for (int x = 0; x < size[0]; x++) {
            out[i++] = cTable[s[row + x] & 0xffff];
          }
        } else if (px instanceof short[] s) {
          for (int x = 0; x < size[0]; x++) {
            out[i++] = s[row + x] & 0xffff;
          }
        } else if (px instanceof float[] f) {
          System.arraycopy(f, row, out, i, size[0]);
          i += size[0];
        } else {
          int[] argb = (int[]) px;
          for (int x = 0; x < size[0]; x++) {
            out[i++] = (argb[row + x] >> shift) & 0xff;
          }
        }
      }
    }
  }

  /** The pixels of stack plane n (1-based), from the kept planes or read now. */
  private Object plane(int n) throws IOException {
    synchronized (planes) {
      Object px = planes.get(n);
      if (px != null) {
        return px;
      }
      if (Thread.currentThread().isInterrupted()) {
        // A closed image's fill and loaders are interrupted: stop at the next plane, not after
        // the slab or brick (many planes of a stack) being read.
        throw new java.io.InterruptedIOException(
            "reading " + imp.getTitle() + " was stopped before plane " + n);
      }
      // The stack, not this source, is what must not be read twice at once: two figures of one
      // image, and the copies keeping() makes, read the same stack.
      synchronized (stack) {
        ImageProcessor ip;
        try {
          ip = stack.getProcessor(n);
        } catch (RuntimeException e) {
          throw new IOException(
              "could not read plane " + n + " of " + imp.getTitle() + ": " + e, e);
        }
        px = ip == null ? null : ip.getPixels();
      }
      if (!(px instanceof byte[]
              || px instanceof short[]
              || px instanceof float[]
              || px instanceof int[])
          || java.lang.reflect.Array.getLength(px) < dims[0] * dims[1]) {
        throw new IOException("plane " + n + " of " + imp.getTitle() + " could not be read");
      }
      long bytes = bytesOf(px);
      planes.put(n, px);
      cachedBytes += bytes;
      var it = planes.entrySet().iterator();
      while (cachedBytes > cacheBytes && planes.size() > 1) {
        Map.Entry<Integer, Object> e = it.next();
        cachedBytes -= bytesOf(e.getValue());
        it.remove();
      }
      return px;
    }
  }

  private static long bytesOf(Object px) {
    int n = java.lang.reflect.Array.getLength(px);
    return px instanceof byte[] ? n : px instanceof short[] ? 2L * n : 4L * n;
  }

  @Override
  public void close() {
    synchronized (planes) {
      planes.clear();
      cachedBytes = 0;
    }
  }
}
