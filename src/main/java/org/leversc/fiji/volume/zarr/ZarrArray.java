package org.leversc.fiji.volume.zarr;

import java.io.IOException;
import java.util.Arrays;
import org.leversc.fiji.volume.cache.LoaderCache;
import org.leversc.fiji.volume.multires.MultiResolutionSource;

/**
 * One Zarr array (v2, or v3 sharded or not; {@link ZarrArrayMetadata}) in a store, read a box at a
 * time. Chunks are decoded whole (edge chunks are stored full-size, as zarr pads them) and kept in
 * a chunk cache ({@link #chunkCache}); a chunk the store does not hold reads as the fill value.
 * Thread-safe.
 */
public final class ZarrArray {

  private final ZarrStore store;
  private final String path;
  private final long[] shape;
  private final int[] chunks;
  private final ZarrDataType dtype;
  private final ZarrArrayMetadata meta;
  private final float fill;
  private final ChunkLocator locator;
  private final ChunkCodec codec;
  private final int chunkElements;
  private final int[] chunkStrides;
  private final LoaderCache<String, byte[]> cache;

  /**
   * Where a chunk's stored bytes are: one store key per chunk (Zarr v2, Zarr v3 unsharded), or a
   * byte range of a shard (Zarr v3 {@code sharding_indexed}).
   */
  interface ChunkLocator {
    /** The chunk's name in messages and its cache key: a store key, or a shard key and place. */
    String name(long[] index);

    /**
     * The chunk's stored (encoded) bytes, or null where the store holds none.
     *
     * @param maxBytes the most bytes a stored chunk may take (refused, not read, beyond)
     */
    byte[] fetch(long[] index, long maxBytes) throws IOException;
  }

  /** One store key per chunk: the indices joined by the separator after a prefix. */
  static ChunkLocator keys(ZarrStore store, String path, String prefix, String separator) {
    return new ChunkLocator() {
      @Override
      public String name(long[] index) {
        StringBuilder key = new StringBuilder(prefix);
        for (int k = 0; k < index.length; k++) {
          if (k > 0) {
            key.append(separator);
          }
          key.append(index[k]);
        }
        return join(path, key.toString());
      }

      @Override
      public byte[] fetch(long[] index, long maxBytes) throws IOException {
        return store.get(name(index), maxBytes);
      }
    };
  }

  /**
   * An array read through {@code store} as its metadata says.
   *
   * @param cache where decoded chunks are kept (shared by the arrays of one source)
   * @throws IOException where its chunks (or shard indexes) are larger than the store's {@link
   *     ZarrLimits#maxChunkBytes()}
   */
  ZarrArray(ZarrStore store, ZarrArrayMetadata meta, LoaderCache<String, byte[]> cache)
      throws IOException {
    this.store = store;
    this.meta = meta;
    this.path = meta.path();
    this.shape = meta.shape();
    this.chunks = meta.chunks();
    this.dtype = meta.dtype();
    this.fill = meta.fill();
    this.codec = meta.codec();
    this.cache = cache;
    long limit = store.limits().maxChunkBytes();
    if (meta.chunkBytes() > limit) {
      throw new IOException(
          store.describe(path)
              + ": chunks "
              + Arrays.toString(chunks)
              + " of "
              + dtype
              + " hold "
              + meta.chunkBytes()
              + " bytes, more than the "
              + limit
              + " this reader takes");
    }
    ChunkLocator keys = keys(store, path, meta.keyPrefix(), meta.separator());
    if (meta.shard() == null) {
      this.locator = keys;
    } else {
      if (meta.shard().indexBytes() > limit) {
        throw new IOException(
            store.describe(path)
                + ": a shard index of "
                + meta.shard().count()
                + " inner chunks takes "
                + meta.shard().indexBytes()
                + " bytes, more than the "
                + limit
                + " this reader takes");
      }
      this.locator = new ShardedChunks(store, keys, meta.shard());
    }
    int n = shape.length;
    chunkStrides = new int[n];
    int stride = 1;
    for (int k = 0; k < n; k++) {
      int axis = meta.fortranOrder() ? k : n - 1 - k;
      chunkStrides[axis] = stride;
      stride *= chunks[axis];
    }
    chunkElements = stride;
  }

  /**
   * Opens the array at {@code path} ("" for the store's root).
   *
   * @param cache where decoded chunks are kept (shared by the arrays of one source)
   * @throws IOException where there is no {@code .zarray} or {@code zarr.json}, or it is not one
   *     this reader takes, naming the array and what is wrong
   */
  public static ZarrArray open(ZarrStore store, String path, LoaderCache<String, byte[]> cache)
      throws IOException {
    return new ZarrArray(store, ZarrArrayMetadata.read(store, path), cache);
  }

  /** What the array's metadata says. */
  public ZarrArrayMetadata metadata() {
    return meta;
  }

  /** The array's path in its store. */
  public String path() {
    return path;
  }

  /** The array's shape, in its own axis order. */
  public long[] shape() {
    return shape.clone();
  }

  /** The chunk shape. */
  public int[] chunks() {
    return chunks.clone();
  }

  /** The element type. */
  public ZarrDataType dtype() {
    return dtype;
  }

  /** The value a chunk the store does not hold reads as. */
  public float fillValue() {
    return fill;
  }

  /** The name of a chunk: its store key, e.g. {@code "0/0.1.2"}, or its shard key and place. */
  public String chunkKey(long[] index) {
    return locator.name(index);
  }

  /**
   * Reads a box into {@code out}, converting to float: voxel {@code p} (array coordinates, {@code
   * min ≤ p < min + size}) goes to {@code out[Σ (p[k] − min[k]) · outStrides[k]]}.
   *
   * @throws IOException naming the array and chunk key and what failed, where a chunk cannot be
   *     read or decoded
   */
  public void read(long[] min, int[] size, int[] outStrides, float[] out) throws IOException {
    read(min, size, outStrides, out, null, 0, 0);
  }

  /**
   * Reads a box of an integer array as stored 16-bit values, {@code clamp(raw − offset, 0, full)},
   * never through float (see {@link
   * org.leversc.fiji.volume.multires.MultiResolutionSource#readStored}); a missing chunk reads as
   * the fill value (NaN as 0). Layout as {@link #read(long[], int[], int[], float[])}.
   *
   * @throws IllegalStateException where the array's type is not an integer one
   */
  public void readStored(
      long[] min, int[] size, int[] outStrides, long offset, int full, short[] out)
      throws IOException {
    if (!dtype.integer()) {
      throw new IllegalStateException("array of " + dtype + " is not of integers");
    }
    read(min, size, outStrides, null, out, offset, full);
  }

  private void read(
      long[] min, int[] size, int[] outStrides, float[] out, short[] stored, long offset, int full)
      throws IOException {
    int n = shape.length;
    if (min.length != n || size.length != n || outStrides.length != n) {
      throw new IllegalArgumentException("box of " + min.length + " axes for " + n);
    }
    long[] first = new long[n];
    long[] last = new long[n];
    for (int k = 0; k < n; k++) {
      if (size[k] <= 0) {
        return;
      }
      if (min[k] < 0 || min[k] + size[k] > shape[k]) {
        throw new IllegalArgumentException(
            "box "
                + Arrays.toString(min)
                + " + "
                + Arrays.toString(size)
                + " outside "
                + Arrays.toString(shape));
      }
      first[k] = min[k] / chunks[k];
      last[k] = (min[k] + size[k] - 1) / chunks[k];
    }
    long[] index = first.clone();
    while (true) {
      copyChunk(index, min, size, outStrides, out, stored, offset, full);
      int k = n - 1;
      while (k >= 0 && index[k] == last[k]) {
        index[k] = first[k];
        k--;
      }
      if (k < 0) {
        return;
      }
      index[k]++;
    }
  }

  /** Marks a chunk the store does not hold, so it is not asked for again. */
  static final byte[] MISSING = new byte[0];

  /**
   * A cache for the decoded chunks of one source's arrays: bricks straddle chunk borders and
   * neighbouring bricks share chunks, so without it one chunk would be fetched and decoded several
   * times. Chunks load on the thread that reads them (a brick loader), one load per chunk at a
   * time.
   *
   * @param budget bytes of decoded chunks kept at most
   */
  public static LoaderCache<String, byte[]> chunkCache(long budget) {
    return new LoaderCache<>(
        "leversc-chunks",
        key -> {
          throw new IOException("chunk " + key + " has no loader"); // every get names its own
        },
        (key, chunk) -> chunk.length + 2L * key.length() + 128,
        key -> "chunk " + key,
        budget,
        0,
        0,
        0);
  }

  /** A chunk budget for one source: 1/16 of the JVM's heap limit, at most 64 MiB. */
  public static long defaultChunkBudget() {
    return Math.min(64L << 20, Runtime.getRuntime().maxMemory() / 16);
  }

  /** The decoded chunk, or {@link #MISSING}. */
  byte[] chunk(long[] index) throws IOException {
    String key = chunkKey(index);
    return cache.get(key, k -> load(index, k));
  }

  private byte[] load(long[] index, String key) throws IOException {
    byte[] stored;
    try {
      stored = locator.fetch(index, ZarrLimits.maxStoredBytes(meta.chunkBytes()));
    } catch (IOException e) {
      throw new IOException(
          "chunk " + key + " of array " + describePath() + " cannot be read: " + e.getMessage(), e);
    }
    if (stored == null) {
      return MISSING;
    }
    int expected = chunkElements * dtype.size();
    byte[] decoded;
    try {
      decoded = codec.decode(stored, expected);
    } catch (IOException | RuntimeException e) {
      throw new IOException(
          "chunk " + key + " of array " + describePath() + " cannot be decoded: " + e.getMessage(),
          e);
    }
    if (decoded.length != expected) {
      throw new IOException(
          "chunk "
              + key
              + " of array "
              + describePath()
              + " decodes to "
              + decoded.length
              + " bytes, expected "
              + expected
              + " (chunks "
              + Arrays.toString(chunks)
              + " of "
              + dtype
              + ")");
    }
    return decoded;
  }

  private String describePath() {
    return store.describe(path.isEmpty() ? "" : path);
  }

  /**
   * Copies a chunk's part of the box into floats ({@code out}) or stored values ({@code stored}).
   */
  private void copyChunk(
      long[] index,
      long[] min,
      int[] size,
      int[] outStrides,
      float[] out,
      short[] stored,
      long offset,
      int full)
      throws IOException {
    int n = shape.length;
    byte[] data = chunk(index);
    // The part of the box inside this chunk, in chunk-relative coordinates.
    int[] lo = new int[n];
    int[] hi = new int[n];
    int outBase = 0;
    int chunkBase = 0;
    for (int k = 0; k < n; k++) {
      long origin = index[k] * chunks[k];
      long a = Math.max(min[k], origin);
      long b = Math.min(min[k] + size[k], origin + chunks[k]);
      lo[k] = (int) (a - origin);
      hi[k] = (int) (b - origin);
      outBase += (int) (a - min[k]) * outStrides[k];
      chunkBase += lo[k] * chunkStrides[k];
    }
    int inner = n - 1;
    int innerLength = hi[inner] - lo[inner];
    int innerOut = outStrides[inner];
    int innerChunk = chunkStrides[inner];
    int[] pos = lo.clone();
    while (true) {
      int o = outBase;
      int c = chunkBase;
      for (int k = 0; k < inner; k++) {
        o += (pos[k] - lo[k]) * outStrides[k];
        c += (pos[k] - lo[k]) * chunkStrides[k];
      }
      if (stored != null) {
        if (data == MISSING) {
          long raw = Float.isNaN(fill) ? 0 : Math.round((double) fill);
          short v = (short) MultiResolutionSource.storedOf(raw, offset, full);
          for (int i = 0; i < innerLength; i++, o += innerOut) {
            stored[o] = v;
          }
        } else {
          for (int i = 0; i < innerLength; i++, o += innerOut, c += innerChunk) {
            stored[o] =
                (short) MultiResolutionSource.storedOf(dtype.getLong(data, c), offset, full);
          }
        }
      } else if (data == MISSING) {
        for (int i = 0; i < innerLength; i++, o += innerOut) {
          out[o] = fill;
        }
      } else {
        for (int i = 0; i < innerLength; i++, o += innerOut, c += innerChunk) {
          out[o] = dtype.get(data, c);
        }
      }
      int k = inner - 1;
      while (k >= 0 && pos[k] == hi[k] - 1) {
        pos[k] = lo[k];
        k--;
      }
      if (k < 0) {
        return;
      }
      pos[k]++;
    }
  }

  static String join(String path, String key) {
    return path.isEmpty() ? key : path + "/" + key;
  }
}
