package org.leversc.fiji.volume.multires;

import java.io.IOException;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.HashSet;
import java.util.Iterator;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.function.Consumer;

/**
 * The RAM cache of decoded bricks (SPEC §2a), under a byte budget, filled by a small pool of daemon
 * loader threads.
 *
 * <p>Each frame {@link #request requests} the bricks it needs, nearest first. Bricks of that
 * request already loaded or loading stay; the others are queued in its order, replacing whatever an
 * earlier request had queued, so the loaders always work on what the latest frame needs, nearest
 * first. Every brick of the latest request is therefore loaded, loading, queued or failed: none is
 * lost, however fast requests follow each other.
 *
 * <p>Memory: a load starts only once a full brick's bytes are reserved under the budget, evicting
 * least recently used bricks that the latest request does not name; the bricks of the latest
 * request are never evicted for each other. Where the request needs more than the budget holds, its
 * nearest bricks load and the rest stay queued, and {@link #budgetBinds()} says so. Loaded and
 * reserved bytes together never exceed the budget. An empty brick (all stored values 0) costs
 * {@value #EMPTY_COST} bytes (its record and map entry) and is remembered like any other.
 *
 * <p>Failures: a brick whose read fails records the message ({@link #errors()}), reads as absent
 * ({@link #peek} gives null, {@link #state} {@link State#FAILED}) and is not queued again until a
 * back-off has passed (30 s, doubling per failure up to 10 min), so a corrupt chunk costs one read
 * per back-off, not one per frame. A frame treats a failed brick as settled: it draws the coarser
 * data there.
 *
 * <p>Listeners hear each brick that arrives or fails, on the loader thread, holding no lock of the
 * cache.
 */
public final class BrickCache implements AutoCloseable {

  /** Where a brick stands. */
  public enum State {
    /** Neither loaded, loading, queued nor failed. */
    ABSENT,
    QUEUED,
    LOADING,
    LOADED,
    /** Its last read failed; see {@link #errors()}. */
    FAILED
  }

  /**
   * A brick whose last read failed.
   *
   * @param key the brick
   * @param message what went wrong, naming the brick and the chunk or file
   * @param attempts reads that failed in a row
   * @param retryAtNanos {@link System#nanoTime()} from which a request queues it again
   */
  public record Failure(BrickKey key, String message, int attempts, long retryAtNanos) {}

  /**
   * Counters for {@code /info}, the window and benchmarks.
   *
   * @param loaded bricks held
   * @param loadedBytes bytes they cost under the budget
   * @param budgetBytes the budget
   * @param queued bricks waiting for a loader
   * @param loading bricks being read
   * @param failed bricks whose last read failed (kept, at most {@value #MAX_FAILURES_KEPT})
   * @param reads reads started since the cache opened
   * @param evictions bricks evicted since the cache opened
   * @param budgetBinds whether the latest request needs more than the budget holds
   */
  public record Stats(
      int loaded,
      long loadedBytes,
      long budgetBytes,
      int queued,
      int loading,
      int failed,
      long reads,
      long evictions,
      boolean budgetBinds) {}

  /** Loader threads: the processors, at least 2 and at most 4. */
  public static final int DEFAULT_THREADS =
      Math.max(2, Math.min(4, Runtime.getRuntime().availableProcessors()));

  /** First back-off after a failed read, in milliseconds; it doubles per failure. */
  public static final long RETRY_MILLIS = 30_000;

  /** Longest back-off after a failed read, in milliseconds. */
  public static final long MAX_RETRY_MILLIS = 600_000;

  /** Bytes an empty brick counts under the budget (record, arrays and map entry). */
  public static final long EMPTY_COST = 256;

  /** Failures kept for {@link #errors()}; older ones are forgotten (and may be read again). */
  public static final int MAX_FAILURES_KEPT = 4096;

  private static final long ENTRY_OVERHEAD = 128;
  private static final AtomicInteger CACHES = new AtomicInteger();

  private final BrickReader reader;
  private final long budget;
  private final long fullCost;
  private final long retryNanos;
  private final LinkedHashMap<BrickKey, Brick> loaded = new LinkedHashMap<>(256, 0.75f, true);
  private final Map<BrickKey, Brick> present = new ConcurrentHashMap<>(); // lock-free peeks
  private final Map<BrickKey, Long> loading = new HashMap<>(); // → bytes reserved
  private final LinkedHashMap<BrickKey, Failure> failures = new LinkedHashMap<>();
  private final List<Consumer<BrickKey>> listeners = new CopyOnWriteArrayList<>();
  private final Thread[] workers;
  private LinkedHashSet<BrickKey> queue = new LinkedHashSet<>();
  private Set<BrickKey> wanted = Set.of();
  private long loadedBytes;
  private long reserved;
  private long reads;
  private long evictions;
  private boolean budgetBinds;
  private boolean closed;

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
    if (budgetBytes <= 0 || threads < 1 || retryMillis < 0) {
      throw new IllegalArgumentException(
          "brick cache needs a budget > 0 and ≥ 1 thread, got "
              + budgetBytes
              + " bytes, "
              + threads
              + " threads");
    }
    this.reader = reader;
    this.budget = budgetBytes;
    this.fullCost = reader.fullBrickBytes() + ENTRY_OVERHEAD;
    this.retryNanos = retryMillis * 1_000_000L;
    int id = CACHES.incrementAndGet();
    workers = new Thread[threads];
    for (int i = 0; i < threads; i++) {
      workers[i] = new Thread(this::work, "leversc-brick-loader-" + id + "-" + (i + 1));
      workers[i].setDaemon(true);
      workers[i].start();
    }
  }

  /** The reader bricks come from. */
  public BrickReader reader() {
    return reader;
  }

  /** The budget in bytes. */
  public long budgetBytes() {
    return budget;
  }

  /**
   * How many bricks with data the budget holds at once (each reserved at its full size while it
   * loads): a frame that requests more sees {@link #budgetBinds()} and never completes, so a
   * selection is best capped by this as well as by the GPU's pool.
   */
  public int fullBricksWithin() {
    return (int) Math.min(Integer.MAX_VALUE, budget / fullCost);
  }

  /** A loaded brick, or null; never blocks on I/O and never reads. */
  public Brick peek(BrickKey key) {
    return present.get(key);
  }

  /** Where a brick stands. */
  public synchronized State state(BrickKey key) {
    if (present.containsKey(key)) {
      return State.LOADED;
    }
    if (loading.containsKey(key)) {
      return State.LOADING;
    }
    if (queue.contains(key)) {
      return State.QUEUED;
    }
    return failures.containsKey(key) ? State.FAILED : State.ABSENT;
  }

  /**
   * The bricks a frame needs now, nearest first. Queued loads this list does not name are dropped
   * (loading and loaded bricks stay); the bricks it names are protected from eviction until the
   * next request. Failed bricks within their back-off are not queued.
   */
  public void request(List<BrickKey> nearestFirst) {
    long now = System.nanoTime();
    synchronized (this) {
      if (closed) {
        return;
      }
      LinkedHashSet<BrickKey> q = new LinkedHashSet<>();
      Set<BrickKey> w = new HashSet<>(Math.max(16, 2 * nearestFirst.size()));
      for (BrickKey k : nearestFirst) {
        if (!w.add(k)) {
          continue;
        }
        if (loaded.get(k) != null || loading.containsKey(k)) {
          continue; // get: the brick is now recently used
        }
        Failure f = failures.get(k);
        if (f != null && now - f.retryAtNanos() < 0) {
          continue;
        }
        q.add(k);
      }
      queue = q;
      wanted = w;
      budgetBinds = false;
      notifyAll();
    }
  }

  /**
   * A brick, read on the calling thread unless it is loaded or being loaded (then this waits for
   * it). For picks and tests; ignores the failure back-off. The brick is cached where it fits.
   *
   * @throws IOException where the read fails (or failed, for a load this call waited for)
   * @throws IllegalStateException after {@link #close()}
   */
  public Brick load(BrickKey key) throws IOException {
    synchronized (this) {
      boolean waited = false;
      while (true) {
        if (closed) {
          throw new IllegalStateException("the brick cache is closed");
        }
        Brick b = loaded.get(key);
        if (b != null) {
          return b;
        }
        if (!loading.containsKey(key)) {
          if (waited && failures.containsKey(key)) {
            throw new IOException(failures.get(key).message());
          }
          break;
        }
        waited = true;
        try {
          wait();
        } catch (InterruptedException e) {
          Thread.currentThread().interrupt();
          throw new IOException("interrupted waiting for " + BrickReader.describe(key), e);
        }
      }
      queue.remove(key);
      loading.put(key, 0L);
      reads++;
    }
    Brick b = null;
    Exception error = null;
    try {
      b = reader.read(key);
    } catch (IOException | RuntimeException e) {
      error = e;
    }
    finish(key, b, error);
    if (error instanceof IOException io) {
      throw io;
    }
    if (error != null) {
      throw (RuntimeException) error;
    }
    return b;
  }

  /** Called after each brick that arrives or fails, on the loader thread, holding no lock. */
  public void addListener(Consumer<BrickKey> listener) {
    listeners.add(listener);
  }

  public void removeListener(Consumer<BrickKey> listener) {
    listeners.remove(listener);
  }

  /** Whether the latest request names more bricks than the budget holds at once. */
  public synchronized boolean budgetBinds() {
    return budgetBinds;
  }

  /** Bricks whose last read failed, oldest failure first. */
  public synchronized List<Failure> errors() {
    return List.copyOf(failures.values());
  }

  public synchronized Stats stats() {
    return new Stats(
        loaded.size(),
        loadedBytes,
        budget,
        queue.size(),
        loading.size(),
        failures.size(),
        reads,
        evictions,
        budgetBinds);
  }

  /** Stops the loaders (reads in progress finish or are interrupted) and drops every brick. */
  @Override
  public void close() {
    synchronized (this) {
      if (closed) {
        return;
      }
      closed = true;
      queue = new LinkedHashSet<>();
      wanted = Set.of();
      notifyAll();
    }
    for (Thread t : workers) {
      t.interrupt();
    }
    for (Thread t : workers) {
      try {
        t.join(5000);
      } catch (InterruptedException e) {
        Thread.currentThread().interrupt();
        break;
      }
    }
    synchronized (this) {
      loaded.clear();
      present.clear();
      loadedBytes = 0;
    }
  }

  /** Whether every loader thread has ended. */
  public boolean stopped() {
    for (Thread t : workers) {
      if (t.isAlive()) {
        return false;
      }
    }
    return true;
  }

  private static long cost(Brick b) {
    return b.empty() ? EMPTY_COST : b.bytes() + ENTRY_OVERHEAD;
  }

  private void work() {
    while (true) {
      BrickKey key;
      synchronized (this) {
        while (true) {
          if (closed) {
            return;
          }
          Iterator<BrickKey> it = queue.iterator();
          key = it.hasNext() ? it.next() : null;
          if (key != null) {
            if (makeRoom(fullCost)) {
              it.remove();
              loading.put(key, fullCost);
              reserved += fullCost;
              reads++;
              break;
            }
            budgetBinds = true;
          }
          try {
            wait();
          } catch (InterruptedException e) {
            if (closed) {
              return;
            }
          }
        }
      }
      Brick b = null;
      Throwable error = null;
      try {
        b = reader.read(key);
      } catch (IOException | RuntimeException | OutOfMemoryError e) {
        error = e; // a brick too large for the heap now fails alone; the loader carries on
      }
      finish(key, b, error);
    }
  }

  /** Records a finished read (cached where it fits) and tells the listeners. */
  private void finish(BrickKey key, Brick b, Throwable error) {
    boolean tell;
    synchronized (this) {
      Long r = loading.remove(key);
      reserved -= r == null ? 0 : r;
      tell = !closed;
      if (closed) {
        // dropped
      } else if (b != null) {
        failures.remove(key);
        long c = cost(b);
        if (makeRoom(c)) {
          loaded.put(key, b);
          present.put(key, b);
          loadedBytes += c;
        }
      } else {
        Failure old = failures.remove(key);
        int attempts = old == null ? 1 : old.attempts() + 1;
        long delay =
            Math.min(MAX_RETRY_MILLIS * 1_000_000L, retryNanos << Math.min(attempts - 1, 20));
        String message =
            error instanceof IOException
                ? error.getMessage()
                : BrickReader.describe(key) + ": " + error;
        failures.put(key, new Failure(key, message, attempts, System.nanoTime() + delay));
        while (failures.size() > MAX_FAILURES_KEPT) {
          Iterator<BrickKey> it = failures.keySet().iterator();
          it.next();
          it.remove();
        }
      }
      notifyAll();
    }
    if (tell) {
      for (Consumer<BrickKey> l : listeners) {
        try {
          l.accept(key);
        } catch (RuntimeException e) {
          // A listener's failure is its own; the loader carries on.
        }
      }
    }
  }

  /**
   * Evicts least recently used bricks the latest request does not name until {@code need} more
   * bytes fit; whether they do.
   */
  private boolean makeRoom(long need) {
    if (loadedBytes + reserved + need <= budget) {
      return true;
    }
    Iterator<Map.Entry<BrickKey, Brick>> it = loaded.entrySet().iterator();
    while (loadedBytes + reserved + need > budget && it.hasNext()) {
      Map.Entry<BrickKey, Brick> e = it.next();
      if (wanted.contains(e.getKey())) {
        continue;
      }
      it.remove();
      present.remove(e.getKey());
      loadedBytes -= cost(e.getValue());
      evictions++;
    }
    return loadedBytes + reserved + need <= budget;
  }

  /** Keys of the loaded bricks, least recently used first (for tests). */
  synchronized List<BrickKey> loadedKeys() {
    return new ArrayList<>(loaded.keySet());
  }
}
