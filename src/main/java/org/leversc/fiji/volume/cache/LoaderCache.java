package org.leversc.fiji.volume.cache;

import java.io.IOException;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.HashSet;
import java.util.Iterator;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.Set;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.function.Consumer;
import java.util.function.Function;
import org.leversc.fiji.DaemonThreads;

/**
 * A cache of loaded values under a weight budget (bytes), least recently used evicted first, that
 * loads each key once at a time (single flight) and can load in the background on a bounded pool of
 * its own daemon threads. The decoded chunks of a Zarr source and the decoded bricks of a
 * multiresolution image are both kept in one.
 *
 * <p>Two ways in. {@link #get} returns a value now: from the cache, from a load another thread has
 * under way (waiting for that key only), or loaded on the calling thread and kept where it fits.
 * {@link #request} names the keys wanted now, in order: those not loaded or loading are queued for
 * the loader threads in that order, replacing whatever an earlier request queued, and are protected
 * from eviction until the next request. {@link #peek} never blocks and never loads.
 *
 * <p>Memory: a background load starts only once {@code reservation} bytes are reserved under the
 * budget (evicting values the latest request does not name), so that loaded and reserved bytes
 * together never exceed it; where the request needs more, the first keys load and the rest stay
 * queued, and {@link #budgetBinds()} says so. A value heavier than what the budget can make room
 * for is returned but not kept.
 *
 * <p>Failures: a load that fails is recorded ({@link #errors()}) and is not queued again by
 * requests until a back-off has passed (doubling per failure, up to {@link #MAX_RETRY_MILLIS}), so
 * it costs one load per back-off, not one per request; {@link #get} always tries again, so no
 * failure is kept for ever. Listeners hear each key that loads or fails in the background or
 * through {@link #get}, holding no lock of the cache.
 *
 * @param <K> keys (with equals and hashCode)
 * @param <V> values
 */
public class LoaderCache<K, V> implements AutoCloseable {

  /** Where a key stands. */
  public enum State {
    /** Neither loaded, loading, queued nor failed. */
    ABSENT,
    QUEUED,
    LOADING,
    LOADED,
    /** Its last load failed; see {@link #errors()}. */
    FAILED
  }

  /**
   * A key whose last load failed.
   *
   * @param key the key
   * @param message what went wrong
   * @param attempts loads that failed in a row
   * @param retryAtNanos {@link System#nanoTime()} from which a request queues it again
   */
  public record Failure<K>(K key, String message, int attempts, long retryAtNanos) {}

  /**
   * Counters for {@code /info}, the window and benchmarks.
   *
   * @param loaded values held
   * @param loadedBytes their weight
   * @param budgetBytes the budget
   * @param queued keys waiting for a loader thread
   * @param loading keys being loaded
   * @param failed keys whose last load failed (at most {@link #MAX_FAILURES_KEPT})
   * @param reads loads started since the cache opened
   * @param evictions values evicted since the cache opened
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

  /** Loads the value of a key; may do I/O. */
  @FunctionalInterface
  public interface Loader<K, V> {
    V load(K key) throws IOException;
  }

  /** What an entry weighs under the budget, in bytes (the value and the cache's own objects). */
  @FunctionalInterface
  public interface Weigher<K, V> {
    long weigh(K key, V value);
  }

  /** Longest back-off after a failed load, in milliseconds. */
  public static final long MAX_RETRY_MILLIS = 600_000;

  /** Failures kept for {@link #errors()}; older ones are forgotten (and may be loaded again). */
  public static final int MAX_FAILURES_KEPT = 4096;

  private final Loader<K, V> loader;
  private final Weigher<K, V> weigher;
  private final Function<K, String> describe;
  private final long budget;
  private final long reservation;
  private final long retryNanos;
  private final LinkedHashMap<K, V> loaded = new LinkedHashMap<>(256, 0.75f, true);
  private final Map<K, V> present = new ConcurrentHashMap<>(); // lock-free peeks
  private final Map<K, Long> loading = new HashMap<>(); // → bytes reserved
  private final LinkedHashMap<K, Failure<K>> failures = new LinkedHashMap<>();
  private final List<Consumer<K>> listeners = new CopyOnWriteArrayList<>();
  private final Thread[] workers;
  private LinkedHashSet<K> queue = new LinkedHashSet<>();
  private Set<K> wanted = Set.of();
  private long loadedBytes;
  private long reserved;
  private long reads;
  private long evictions;
  private boolean budgetBinds;
  private boolean closed;

  /**
   * @param name names the loader threads ({@code name-1}, {@code name-2}, …)
   * @param loader loads a key (on the loader threads, several at once, and in {@link #get})
   * @param weigher weighs an entry
   * @param describe names a key for people, in messages
   * @param budgetBytes the weight the cache may hold, > 0
   * @param reservation bytes reserved for each background load while it runs (the most a value
   *     weighs), ≥ 0
   * @param threads loader threads, ≥ 0 (0: values come only through {@link #get})
   * @param retryMillis first back-off after a failed load, ≥ 0
   */
  public LoaderCache(
      String name,
      Loader<K, V> loader,
      Weigher<K, V> weigher,
      Function<K, String> describe,
      long budgetBytes,
      long reservation,
      int threads,
      long retryMillis) {
    if (budgetBytes <= 0 || reservation < 0 || threads < 0 || retryMillis < 0) {
      throw new IllegalArgumentException(
          "a cache needs a budget > 0 and ≥ 0 threads, got "
              + budgetBytes
              + " bytes, "
              + threads
              + " threads");
    }
    this.loader = Objects.requireNonNull(loader, "loader");
    this.weigher = Objects.requireNonNull(weigher, "weigher");
    this.describe = Objects.requireNonNull(describe, "describe");
    this.budget = budgetBytes;
    this.reservation = reservation;
    this.retryNanos = retryMillis * 1_000_000L;
    workers = new Thread[threads];
    for (int i = 0; i < threads; i++) {
      workers[i] = DaemonThreads.of(this::work, name + "-" + (i + 1));
      workers[i].start();
    }
  }

  /** The budget in bytes. */
  public long budgetBytes() {
    return budget;
  }

  /** A loaded value, or null; never blocks and never loads. */
  public V peek(K key) {
    return present.get(key);
  }

  /** Where a key stands. */
  /**
   * Whether the last load of a key failed, also while a retry after its back-off is queued or
   * loading: a frame counts such a key as settled (SPEC §2a: complete means nothing more is
   * awaited), so that a capture and {@code /drawComplete} keep agreeing while retries run.
   */
  public synchronized boolean hasFailed(K key) {
    return failures.containsKey(key) && !present.containsKey(key);
  }

  public synchronized State state(K key) {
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
   * The keys wanted now, first first. Queued loads this list does not name are dropped (loading and
   * loaded values stay); the keys it names are protected from eviction until the next request.
   * Failed keys within their back-off are not queued. Does nothing after {@link #close()}.
   */
  public void request(List<K> inOrder) {
    long now = System.nanoTime();
    synchronized (this) {
      if (closed) {
        return;
      }
      LinkedHashSet<K> q = new LinkedHashSet<>();
      Set<K> w = new HashSet<>(Math.max(16, 2 * inOrder.size()));
      for (K k : inOrder) {
        if (!w.add(k)) {
          continue;
        }
        if (loaded.get(k) != null || loading.containsKey(k)) {
          continue; // get: the value is now recently used
        }
        Failure<K> f = failures.get(k);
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

  /** {@link #get(Object, Loader)} with the cache's own loader. */
  public V get(K key) throws IOException {
    return get(key, loader);
  }

  /**
   * The value of a key: from the cache, from a load under way (this waits for it), or loaded here
   * with {@code load} and kept where it fits. Ignores the failure back-off.
   *
   * @throws IOException where the load fails (or failed, for a load this call waited for)
   * @throws IllegalStateException after {@link #close()}
   */
  public V get(K key, Loader<K, V> load) throws IOException {
    synchronized (this) {
      boolean waited = false;
      while (true) {
        if (closed) {
          throw new IllegalStateException("the cache is closed");
        }
        V v = loaded.get(key);
        if (v != null) {
          return v;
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
          throw new IOException("interrupted waiting for " + describe.apply(key), e);
        }
      }
      queue.remove(key);
      loading.put(key, 0L);
      reads++;
    }
    V v = null;
    Throwable error = null;
    try {
      v = Objects.requireNonNull(load.load(key), "a loader returned null");
    } catch (IOException | RuntimeException | Error e) {
      error = e;
    }
    finish(key, v, error);
    if (error instanceof IOException io) {
      throw io;
    }
    if (error instanceof RuntimeException re) {
      throw re;
    }
    if (error != null) {
      throw (Error) error;
    }
    return v;
  }

  /** Called after each key that loads or fails, on the loading thread, holding no lock. */
  public void addListener(Consumer<K> listener) {
    listeners.add(listener);
  }

  public void removeListener(Consumer<K> listener) {
    listeners.remove(listener);
  }

  /** Whether the latest request names more than the budget holds at once. */
  public synchronized boolean budgetBinds() {
    return budgetBinds;
  }

  /** Keys whose last load failed, oldest failure first. */
  public synchronized List<Failure<K>> errors() {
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

  /**
   * Stops the loader threads (loads in progress finish or are interrupted; this waits up to 5 s for
   * each) and drops every value.
   */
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

  private void work() {
    while (true) {
      K key;
      synchronized (this) {
        while (true) {
          if (closed) {
            return;
          }
          Iterator<K> it = queue.iterator();
          key = it.hasNext() ? it.next() : null;
          if (key != null) {
            if (makeRoom(reservation)) {
              it.remove();
              loading.put(key, reservation);
              reserved += reservation;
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
      V v = null;
      Throwable error = null;
      try {
        v = Objects.requireNonNull(loader.load(key), "a loader returned null");
      } catch (IOException | RuntimeException | OutOfMemoryError e) {
        error = e; // a value too large for the heap now fails alone; the loader carries on
      }
      finish(key, v, error);
    }
  }

  /** Records a finished load (kept where it fits) and tells the listeners. */
  private void finish(K key, V v, Throwable error) {
    boolean tell;
    synchronized (this) {
      Long r = loading.remove(key);
      reserved -= r == null ? 0 : r;
      tell = !closed;
      if (closed) {
        // dropped
      } else if (v != null) {
        failures.remove(key);
        long c = weigher.weigh(key, v);
        if (c <= budget && makeRoom(c)) {
          V old = loaded.put(key, v);
          if (old != null) {
            loadedBytes -= weigher.weigh(key, old);
          }
          present.put(key, v);
          loadedBytes += c;
        }
      } else {
        Failure<K> old = failures.remove(key);
        int attempts = old == null ? 1 : old.attempts() + 1;
        long delay =
            Math.min(MAX_RETRY_MILLIS * 1_000_000L, retryNanos << Math.min(attempts - 1, 20));
        String message =
            error instanceof IOException ? error.getMessage() : describe.apply(key) + ": " + error;
        failures.put(key, new Failure<>(key, message, attempts, System.nanoTime() + delay));
        while (failures.size() > MAX_FAILURES_KEPT) {
          Iterator<K> it = failures.keySet().iterator();
          it.next();
          it.remove();
        }
      }
      notifyAll();
    }
    if (tell) {
      for (Consumer<K> l : listeners) {
        try {
          l.accept(key);
        } catch (RuntimeException e) {
          // A listener's failure is its own; the loader carries on.
        }
      }
    }
  }

  /**
   * Evicts least recently used values the latest request does not name until {@code need} more
   * bytes fit; whether they do.
   */
  private boolean makeRoom(long need) {
    if (loadedBytes + reserved + need <= budget) {
      return true;
    }
    Iterator<Map.Entry<K, V>> it = loaded.entrySet().iterator();
    while (loadedBytes + reserved + need > budget && it.hasNext()) {
      Map.Entry<K, V> e = it.next();
      if (wanted.contains(e.getKey())) {
        continue;
      }
      it.remove();
      present.remove(e.getKey());
      loadedBytes -= weigher.weigh(e.getKey(), e.getValue());
      evictions++;
    }
    return loadedBytes + reserved + need <= budget;
  }

  /** Keys of the loaded values, least recently used first (for tests). */
  public synchronized List<K> loadedKeys() {
    return new ArrayList<>(loaded.keySet());
  }
}
