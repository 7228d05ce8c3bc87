package org.leversc.fiji.volume.zarr;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.util.Arrays;
import java.util.LinkedHashMap;
import java.util.Map;

/**
 * Inner chunks of shards: the shard's index (offset and length of each inner chunk, C order) is
 * read once per shard and kept; an inner chunk is one range read.
 */
final class ShardedChunks implements ZarrArray.ChunkLocator {
  /** Shard indexes kept, in bytes of their entries (a 4³-chunk shard's index is 1 KiB). */
  private static final long INDEX_BYTES_KEPT = 16L << 20;

  private final ZarrStore store;
  private final ZarrArray.ChunkLocator shardKeys;
  private final int[] perShard;
  private final int count;
  private final boolean atEnd;
  private final boolean crc;
  private final Map<String, long[]> indexes =
      new LinkedHashMap<>(64, 0.75f, true) {
        @Override
        protected boolean removeEldestEntry(Map.Entry<String, long[]> eldest) {
          if (indexBytes > INDEX_BYTES_KEPT && size() > 1) {
            indexBytes -= 8L * eldest.getValue().length;
            return true;
          }
          return false;
        }
      };
  private long indexBytes;
  private static final long EMPTY = -1L; // 2^64 − 1 as a signed long: an inner chunk not written
  private static final long[] NO_SHARD = new long[0];

  /**
   * @param shardKeys the shards' keys
   */
  ShardedChunks(
      ZarrStore store, ZarrArray.ChunkLocator shardKeys, ZarrArrayMetadata.Shards shards) {
    this.store = store;
    this.shardKeys = shardKeys;
    this.perShard = shards.perShard();
    this.count = shards.count();
    this.atEnd = shards.indexAtEnd();
    this.crc = shards.indexCrc();
  }

  private long[] shardOf(long[] index) {
    long[] shard = new long[index.length];
    for (int k = 0; k < index.length; k++) {
      shard[k] = index[k] / perShard[k];
    }
    return shard;
  }

  private int slot(long[] index) {
    int slot = 0;
    for (int k = 0; k < index.length; k++) {
      slot = slot * perShard[k] + (int) (index[k] % perShard[k]);
    }
    return slot;
  }

  @Override
  public String name(long[] index) {
    long[] inner = new long[index.length];
    for (int k = 0; k < index.length; k++) {
      inner[k] = index[k] % perShard[k];
    }
    return shardKeys.name(shardOf(index)) + " inner chunk " + Arrays.toString(inner);
  }

  @Override
  public byte[] fetch(long[] index, long maxBytes) throws IOException {
    String key = shardKeys.name(shardOf(index));
    long[] entries = index(key);
    if (entries == NO_SHARD) {
      return null;
    }
    int slot = slot(index);
    long offset = entries[2 * slot];
    long length = entries[2 * slot + 1];
    if (offset == EMPTY && length == EMPTY) {
      return null;
    }
    if (offset < 0 || length < 0) {
      throw new IOException("shard index entry " + offset + " + " + length + " is invalid");
    }
    if (length > maxBytes) {
      throw new IOException(
          "shard index entry names "
              + length
              + " stored bytes for one inner chunk, more than the "
              + maxBytes
              + " it may take");
    }
    byte[] bytes = store.getRange(key, offset, (int) length);
    if (bytes == null) {
      throw new IOException("shard " + store.describe(key) + " vanished while being read");
    }
    return bytes;
  }

  private long[] index(String key) throws IOException {
    synchronized (indexes) {
      long[] cached = indexes.get(key);
      if (cached != null) {
        return cached;
      }
    }
    int size = 16 * count + (crc ? 4 : 0);
    byte[] raw = atEnd ? store.getSuffix(key, size) : store.getRange(key, 0, size);
    long[] entries;
    if (raw == null) {
      entries = NO_SHARD;
    } else {
      byte[] body;
      try {
        body = crc ? CodecChain.stripCrc(raw) : raw;
      } catch (IOException e) {
        throw new IOException("shard index of " + store.describe(key) + ": " + e.getMessage());
      }
      entries = new long[2 * count];
      ByteBuffer.wrap(body).order(ByteOrder.LITTLE_ENDIAN).asLongBuffer().get(entries);
    }
    synchronized (indexes) {
      if (indexes.put(key, entries) == null) {
        indexBytes += 8L * entries.length;
      }
    }
    return entries;
  }
}
