package org.leversc.fiji.volume.zarr;

import java.io.IOException;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.ExecutionException;

/**
 * Decoded chunks, least recently used evicted past a byte budget. Bricks straddle chunk borders and
 * neighbouring bricks share chunks, so without it one chunk would be fetched and decoded several
 * times. The lock is held only to look up and insert, never across I/O or decoding; a thread that
 * needs a chunk another thread is loading waits for that load (of that chunk only) instead of
 * fetching it again.
 */
final class ChunkCache {

  /** Marks a chunk the store does not hold, so it is not asked for again. */
  static final byte[] MISSING = new byte[0];

  private final long budget;
  private long bytes;
  private final LinkedHashMap<String, byte[]> chunks = new LinkedHashMap<>(64, 0.75f, true);

  /**
   * @param budget bytes of decoded chunks kept at most
   */
  ChunkCache(long budget) {
    this.budget = budget;
  }

  /** A budget for one source: 1/16 of the JVM's heap limit, at most 64 MiB. */
  static long defaultBudget() {
    return Math.min(64L << 20, Runtime.getRuntime().maxMemory() / 16);
  }

  private final ConcurrentHashMap<String, CompletableFuture<byte[]>> loading =
      new ConcurrentHashMap<>();

  /** Loads a chunk: fetches and decodes it. */
  interface Loader {
    byte[] load() throws IOException;
  }

  /**
   * The chunk under {@code key}: from the cache, from a load another thread has under way, or
   * loaded here (and kept).
   */
  byte[] get(String key, Loader loader) throws IOException {
    byte[] cached = get(key);
    if (cached != null) {
      return cached;
    }
    CompletableFuture<byte[]> mine = new CompletableFuture<>();
    CompletableFuture<byte[]> theirs = loading.putIfAbsent(key, mine);
    if (theirs != null) {
      try {
        return theirs.get();
      } catch (InterruptedException e) {
        Thread.currentThread().interrupt();
        throw new IOException("interrupted waiting for chunk " + key, e);
      } catch (ExecutionException e) {
        Throwable cause = e.getCause();
        if (cause instanceof IOException io) {
          throw new IOException(io.getMessage(), io);
        }
        throw new IOException("loading chunk " + key + " failed: " + cause, cause);
      }
    }
    try {
      // A load that finished between the look-up and the claim left the chunk in the cache.
      byte[] chunk = get(key);
      if (chunk == null) {
        chunk = loader.load();
        put(key, chunk);
      }
      mine.complete(chunk);
      return chunk;
    } catch (IOException | RuntimeException | Error e) {
      mine.completeExceptionally(e);
      throw e;
    } finally {
      loading.remove(key, mine);
    }
  }

  synchronized byte[] get(String key) {
    return chunks.get(key);
  }

  /** What an entry costs: the chunk, the key and the map's own objects. */
  private static long cost(String key, byte[] chunk) {
    return chunk.length + 2L * key.length() + 128;
  }

  synchronized void put(String key, byte[] chunk) {
    long size = cost(key, chunk);
    if (size > budget) {
      return;
    }
    byte[] old = chunks.put(key, chunk);
    if (old != null) {
      bytes -= cost(key, old);
    }
    bytes += size;
    var it = chunks.entrySet().iterator();
    while (bytes > budget && it.hasNext()) {
      Map.Entry<String, byte[]> eldest = it.next();
      bytes -= cost(eldest.getKey(), eldest.getValue());
      it.remove();
    }
  }

  synchronized long bytes() {
    return bytes;
  }
}
