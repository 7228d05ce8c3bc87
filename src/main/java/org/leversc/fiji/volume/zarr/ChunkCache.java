package org.leversc.fiji.volume.zarr;

import java.util.LinkedHashMap;
import java.util.Map;

/**
 * Decoded chunks, least recently used evicted past a byte budget. Bricks straddle chunk borders and
 * neighbouring bricks share chunks, so without it one chunk would be fetched and decoded several
 * times. The lock is held only to look up and insert, never across I/O or decoding: two threads
 * that miss the same chunk at once both decode it, and one copy is kept.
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

  synchronized byte[] get(String key) {
    return chunks.get(key);
  }

  synchronized void put(String key, byte[] chunk) {
    long size = chunk.length + 64L;
    if (size > budget) {
      return;
    }
    byte[] old = chunks.put(key, chunk);
    if (old != null) {
      bytes -= old.length + 64L;
    }
    bytes += size;
    var it = chunks.entrySet().iterator();
    while (bytes > budget && it.hasNext()) {
      Map.Entry<String, byte[]> eldest = it.next();
      bytes -= eldest.getValue().length + 64L;
      it.remove();
    }
  }

  synchronized long bytes() {
    return bytes;
  }
}
