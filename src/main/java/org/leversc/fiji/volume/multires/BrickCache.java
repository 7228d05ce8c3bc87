package org.leversc.fiji.volume.multires;

import java.io.IOException;
import org.leversc.fiji.volume.cache.LoaderCache;

/**
 * The RAM cache of decoded bricks (SPEC §2a): a {@link LoaderCache} of {@link BrickReader} reads
 * under a byte budget, filled by a small pool of daemon loader threads.
 *
 * <p>Each frame {@link #request requests} the bricks it needs, nearest first: bricks of that
 * request already loaded or loading stay, the others are queued in its order, replacing whatever an
 * earlier request had queued, so the loaders always work on what the latest frame needs, nearest
 * first, and none of it is lost however fast requests follow each other. A load starts only once a
 * full brick's bytes are reserved under the budget, evicting least recently used bricks the latest
 * request does not name; where the request needs more than the budget holds, its nearest bricks
 * load and the rest stay queued ({@link #budgetBinds()}). An empty brick (all stored values 0)
 * costs {@value #EMPTY_COST} bytes. A brick whose read fails reads as absent and is not queued
 * again until a back-off has passed (30 s, doubling per failure up to 10 min), so a corrupt chunk
 * costs one read per back-off, not one per frame; a frame treats a failed brick as settled and
 * draws the coarser data there.
 */
public final class BrickCache extends LoaderCache<BrickKey, Brick> {

  /** Loader threads: the processors, at least 2 and at most 4. */
  public static final int DEFAULT_THREADS =
      Math.max(2, Math.min(4, Runtime.getRuntime().availableProcessors()));

  /** First back-off after a failed read, in milliseconds; it doubles per failure. */
  public static final long RETRY_MILLIS = 30_000;

  /** Bytes an empty brick counts under the budget (record, arrays and map entry). */
  public static final long EMPTY_COST = 256;

  private static final long ENTRY_OVERHEAD = 128;
  private static final java.util.concurrent.atomic.AtomicInteger CACHES =
      new java.util.concurrent.atomic.AtomicInteger();

  private final BrickReader reader;
  private final long fullCost;

  /** A cache with {@link #DEFAULT_THREADS} loaders and the default back-off. */
  public BrickCache(BrickReader reader, long budgetBytes) {
    this(reader, budgetBytes, DEFAULT_THREADS, RETRY_MILLIS);
  }

  /**
   * @param reader reads bricks (from the loader threads, at once)
   * @param budgetBytes bytes the cache may hold, > 0
   * @param threads loader threads, ≥ 1
   * @param retryMillis first back-off after a failed read, ≥ 0
   */
  public BrickCache(BrickReader reader, long budgetBytes, int threads, long retryMillis) {
    super(
        "leversc-brick-loader-" + CACHES.incrementAndGet(),
        reader::read,
        (k, b) -> cost(b),
        BrickReader::describe,
        budgetBytes,
        reader.fullBrickBytes() + ENTRY_OVERHEAD,
        requireThreads(threads),
        retryMillis);
    this.reader = reader;
    this.fullCost = reader.fullBrickBytes() + ENTRY_OVERHEAD;
  }

  private static int requireThreads(int threads) {
    if (threads < 1) {
      throw new IllegalArgumentException("a brick cache needs ≥ 1 loader thread, got " + threads);
    }
    return threads;
  }

  private static long cost(Brick b) {
    return b.empty() ? EMPTY_COST : b.bytes() + ENTRY_OVERHEAD;
  }

  /** The reader bricks come from. */
  public BrickReader reader() {
    return reader;
  }

  /**
   * How many bricks with data the budget holds at once (each reserved at its full size while it
   * loads): a frame that requests more sees {@link #budgetBinds()} and never completes, so a
   * selection is best capped by this as well as by the GPU's pool.
   */
  public int fullBricksWithin() {
    return (int) Math.min(Integer.MAX_VALUE, budgetBytes() / fullCost);
  }

  /**
   * A brick, read on the calling thread unless it is loaded or being loaded (then this waits for
   * it). For picks and tests; ignores the failure back-off. The brick is cached where it fits.
   *
   * @throws IOException where the read fails (or failed, for a load this call waited for)
   * @throws IllegalStateException after {@link #close()}
   */
  public Brick load(BrickKey key) throws IOException {
    return get(key);
  }
}
