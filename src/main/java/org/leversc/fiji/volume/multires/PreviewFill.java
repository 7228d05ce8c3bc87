package org.leversc.fiji.volume.multires;

import java.io.IOException;
import java.util.ArrayList;
import java.util.BitSet;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.function.DoubleToIntFunction;
import org.leversc.fiji.DaemonThreads;
import org.leversc.fiji.volume.ChannelLayout;
import org.leversc.fiji.volume.Volume;

/**
 * Fills a multiresolution image's in-core preview (its derived coarsest level) in the background,
 * so that opening an image without a pyramid returns after its metadata. The preview is cut into
 * units of one brick of the coarsest level ({@link BrickGrid#SIZE}³ voxels) at one time point, all
 * channels; a few daemon workers the image owns read them through the derived levels ({@link
 * DownsampledLevels#read}, a slab at a time, so the source's level is never held), the units the
 * latest frame wants first, the rest in order.
 *
 * <p>A unit read is shown to the renderers in steps at most every {@link
 * PreviewLimits#publishMillis()}: its time point's arrays get a new identity ({@link
 * Volume#contentChanged}) before {@link #ready} says so, so a frame that counts on a unit draws it.
 * A unit whose read fails is read once more after the others (a read may fail for a moment), and
 * where it fails again it is settled with what it read (the error is kept for {@code /info}; an
 * {@link Error} is settled as a failure too, and the worker goes on with the next unit); {@link
 * #close} stops the workers between two slabs.
 */
final class PreviewFill {

  /** Its workers' names begin so (tests tell the fill's reads from others by it). */
  static final String WORKER_PREFIX = "leversc-preview-";

  /** Source voxels one slab of a unit's read may cover at most (its planes adapt). */
  static final long SLAB_SOURCE_VOXELS = 1L << 22;

  private final MultiResolutionSource source;
  private final int level;
  private final int[] dims;
  private final int[] bricks;
  private final int perTime;
  private final int total;
  private final int channels;
  private final short[][][] data;
  private final ChannelLayout layout;
  private final DoubleToIntFunction[] store;
  private final long sourcePerVoxel;
  private final long publishMillis;
  private final int threads;
  private final List<Runnable> listeners = new CopyOnWriteArrayList<>();
  private final List<Thread> workers = new ArrayList<>();

  // Guarded by this.
  private final BitSet taken = new BitSet(); // handed to a worker
  private final BitSet read = new BitSet(); // read (or failed) since the last step shown
  private final BitSet shown = new BitSet(); // shown to the renderers
  private final BitSet retried = new BitSet(); // failed once, read again after the others
  private final java.util.ArrayDeque<Integer> retry = new java.util.ArrayDeque<>();
  private int cursor;
  private int running;
  private long lastStep;
  private int failures;
  private String firstFailure;
  private Volume volume;

  private final java.util.concurrent.CountDownLatch full =
      new java.util.concurrent.CountDownLatch(1);
  private volatile int[] wanted = new int[0];
  private volatile boolean cancelled;
  private volatile boolean complete;

  /**
   * @param source the source with its derived levels; {@code level} its coarsest
   * @param data the preview's arrays [time][group], written in place
   * @param store each channel's mapping of raw values to stored ones
   * @param sourcePerVoxel voxels of the source's own coarsest level per preview voxel (≥ 1)
   */
  PreviewFill(
      MultiResolutionSource source,
      int level,
      short[][][] data,
      DoubleToIntFunction[] store,
      long sourcePerVoxel,
      long publishMillis,
      int threads) {
    this.source = source;
    this.level = level;
    this.dims = source.dims(level);
    this.bricks = new int[3];
    for (int a = 0; a < 3; a++) {
      bricks[a] = (dims[a] + BrickGrid.SIZE - 1) / BrickGrid.SIZE;
    }
    this.perTime = bricks[0] * bricks[1] * bricks[2];
    this.total = perTime * data.length;
    this.channels = source.channels();
    this.data = data;
    this.layout = new ChannelLayout(channels);
    this.store = store.clone();
    this.sourcePerVoxel = Math.max(1, sourcePerVoxel);
    this.publishMillis = publishMillis;
    this.threads = Math.max(1, Math.min(threads, total));
  }

  /** Starts the workers; {@code v} is the preview holding the arrays. */
  synchronized void start(Volume v) {
    volume = v;
    lastStep = System.nanoTime();
    running = threads;
    for (int i = 0; i < threads; i++) {
      workers.add(DaemonThreads.of(this::work, WORKER_PREFIX + source.title() + "-" + i));
    }
    for (Thread t : workers) {
      t.start();
    }
  }

  /** Who hears that a step of the preview is shown (the figure draws again). */
  void addListener(Runnable r) {
    listeners.add(r);
  }

  void removeListener(Runnable r) {
    listeners.remove(r);
  }

  /** Whether every unit is read and shown. */
  boolean complete() {
    return complete;
  }

  /** Waits up to {@code millis} for {@link #complete()}; whether it is. */
  boolean await(long millis) throws InterruptedException {
    return full.await(millis, java.util.concurrent.TimeUnit.MILLISECONDS);
  }

  /** The share of units shown, 0…1. */
  synchronized double fraction() {
    return complete ? 1 : (double) shown.cardinality() / total;
  }

  /** Units that could not be read, and the first one's error, or null where none failed. */
  synchronized String failureSummary() {
    if (failures == 0) {
      return null;
    }
    return failures == 1
        ? "a part of the preview could not be read: " + firstFailure
        : failures + " parts of the preview could not be read; the first: " + firstFailure;
  }

  /**
   * Whether the preview holds, as shown to the renderers, the coarsest-level bricks {@code keys}
   * and the bricks around them (a sample near a brick's face reads its neighbour); it also makes
   * those the next units read.
   */
  boolean ready(List<BrickKey> keys) {
    if (complete) {
      return true;
    }
    BitSet near = new BitSet();
    for (BrickKey k : keys) {
      if (k.level() != level || k.time() < 0 || k.time() >= data.length) {
        continue;
      }
      for (int dz = -1; dz <= 1; dz++) {
        for (int dy = -1; dy <= 1; dy++) {
          for (int dx = -1; dx <= 1; dx++) {
            int x = k.bx() + dx;
            int y = k.by() + dy;
            int z = k.bz() + dz;
            if (x >= 0 && y >= 0 && z >= 0 && x < bricks[0] && y < bricks[1] && z < bricks[2]) {
              near.set(k.time() * perTime + x + bricks[0] * (y + bricks[1] * z));
            }
          }
        }
      }
    }
    boolean ready;
    synchronized (this) {
      BitSet missing = (BitSet) near.clone();
      missing.andNot(shown);
      ready = missing.isEmpty();
      if (!ready) {
        near.andNot(taken);
      }
    }
    if (!ready) {
      wanted = near.stream().toArray();
    }
    return ready || complete;
  }

  /** Stops the workers between two slabs; they read nothing after that. Never waits for them. */
  void close() {
    cancelled = true;
    synchronized (this) {
      for (Thread t : workers) {
        t.interrupt();
      }
    }
  }

  private void work() {
    try {
      while (!cancelled) {
        int u = take();
        if (u < 0) {
          break;
        }
        try {
          fill(u);
        } catch (Throwable e) {
          // Errors too (an OutOfMemoryError on one unit's buffers): a unit taken and never
          // settled would keep every frame that samples it a preview for good.
          if (cancelled) {
            return;
          }
          if (again(u)) {
            continue;
          }
          failed(u, e);
        }
        if (cancelled) {
          return;
        }
        if (finished(u)) {
          step();
        }
      }
    } finally {
      boolean last;
      synchronized (this) {
        last = --running == 0;
      }
      if (last && !cancelled) {
        step();
      }
    }
  }

  private synchronized int take() {
    for (int u : wanted) {
      if (!taken.get(u)) {
        taken.set(u);
        return u;
      }
    }
    cursor = taken.nextClearBit(cursor);
    if (cursor < total) {
      taken.set(cursor);
      return cursor;
    }
    for (Integer u = retry.poll(); u != null; u = retry.poll()) {
      if (!taken.get(u)) { // a frame may have wanted it first
        taken.set(u);
        return u;
      }
    }
    return -1;
  }

  /**
   * Whether a unit whose read failed goes back to be read once more after the others (a read may
   * fail for a moment: a connection dropped); false where it failed before.
   */
  private synchronized boolean again(int u) {
    if (retried.get(u)) {
      return false;
    }
    retried.set(u);
    taken.clear(u);
    retry.add(u);
    return true;
  }

  /** Marks a unit read; whether a step is due. */
  private synchronized boolean finished(int u) {
    read.set(u);
    return System.nanoTime() - lastStep >= publishMillis * 1_000_000L;
  }

  private synchronized void failed(int u, Throwable e) {
    failures++;
    if (firstFailure == null) {
      firstFailure = e.getMessage() != null ? e.getMessage() : e.toString();
    }
  }

  /** Shows what was read since the last step: new array identities first, then the units. */
  private void step() {
    synchronized (this) {
      int last = -1;
      for (int u = read.nextSetBit(0); u >= 0; u = read.nextSetBit(u + 1)) {
        int t = u / perTime;
        if (t != last) {
          volume.contentChanged(t);
          last = t;
        }
      }
      shown.or(read);
      read.clear();
      lastStep = System.nanoTime();
      if (shown.cardinality() == total) {
        complete = true;
      }
    }
    for (Runnable r : listeners) {
      r.run();
    }
    if (complete) {
      full.countDown(); // after the listeners: who waits for the fill finds them told
    }
  }

  /** Reads one unit, every channel, a slab of planes at a time. */
  private void fill(int u) throws IOException {
    int t = u / perTime;
    int b = u % perTime;
    int[] min = {
      BrickGrid.SIZE * (b % bricks[0]),
      BrickGrid.SIZE * ((b / bricks[0]) % bricks[1]),
      BrickGrid.SIZE * (b / (bricks[0] * bricks[1]))
    };
    int[] size = new int[3];
    for (int a = 0; a < 3; a++) {
      size[a] = Math.min(BrickGrid.SIZE, dims[a] - min[a]);
    }
    long plane = (long) size[0] * size[1] * sourcePerVoxel;
    int planes = (int) Math.max(1, Math.min(size[2], SLAB_SOURCE_VOXELS / plane));
    for (int c = 0; c < channels; c++) {
      float[] buf = new float[size[0] * size[1] * planes];
      short[] out = data[t][ChannelLayout.group(c)];
      int n = layout.stride(c);
      int slot = ChannelLayout.slot(c);
      for (int z0 = 0; z0 < size[2]; z0 += planes) {
        if (cancelled) {
          return;
        }
        int zn = Math.min(planes, size[2] - z0);
        if (zn != planes) { // the last slab of a unit: a box of its own size
          buf = new float[size[0] * size[1] * zn];
        }
        source.read(
            level,
            t,
            c,
            new int[] {min[0], min[1], min[2] + z0},
            new int[] {size[0], size[1], zn},
            buf);
        for (int z = 0; z < zn; z++) {
          for (int y = 0; y < size[1]; y++) {
            int from = size[0] * (y + size[1] * z);
            int voxel = min[0] + dims[0] * (min[1] + y + dims[1] * (min[2] + z0 + z));
            for (int x = 0; x < size[0]; x++) {
              out[slot + n * (voxel + x)] = (short) store[c].applyAsInt(buf[from + x]);
            }
          }
        }
      }
    }
  }
}
