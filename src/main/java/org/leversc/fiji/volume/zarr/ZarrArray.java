package org.leversc.fiji.volume.zarr;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;
import java.util.Arrays;

/**
 * One Zarr v2 array ({@code .zarray}) in a store, read a box at a time. Chunks are decoded whole
 * (edge chunks are stored full-size, as zarr pads them) and kept in a {@link ChunkCache}; a chunk
 * the store does not hold reads as the fill value. Thread-safe.
 */
public final class ZarrArray {

  static final ObjectMapper JSON = new ObjectMapper();

  private final ZarrStore store;
  private final String path;
  private final long[] shape;
  private final int[] chunks;
  private final ZarrDataType dtype;
  private final boolean fortranOrder;
  private final float fill;
  private final ChunkLocator locator;
  private final ChunkCodec codec;
  private final int chunkElements;
  private final int[] chunkStrides;
  private final ChunkCache cache;

  /**
   * Where a chunk's stored bytes are: one store key per chunk (Zarr v2, Zarr v3 unsharded), or a
   * byte range of a shard (Zarr v3 {@code sharding_indexed}).
   */
  interface ChunkLocator {
    /** The chunk's name in messages and its cache key: a store key, or a shard key and place. */
    String name(long[] index);

    /** The chunk's stored (encoded) bytes, or null where the store holds none. */
    byte[] fetch(long[] index) throws IOException;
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
      public byte[] fetch(long[] index) throws IOException {
        return store.get(name(index));
      }
    };
  }

  ZarrArray(
      ZarrStore store,
      String path,
      long[] shape,
      int[] chunks,
      ZarrDataType dtype,
      boolean fortranOrder,
      float fill,
      ChunkLocator locator,
      ChunkCodec codec,
      ChunkCache cache) {
    this.store = store;
    this.path = path;
    this.shape = shape;
    this.chunks = chunks;
    this.dtype = dtype;
    this.fortranOrder = fortranOrder;
    this.fill = fill;
    this.locator = locator;
    this.codec = codec;
    this.cache = cache;
    int n = shape.length;
    chunkStrides = new int[n];
    int stride = 1;
    for (int k = 0; k < n; k++) {
      int axis = fortranOrder ? k : n - 1 - k;
      chunkStrides[axis] = stride;
      stride *= chunks[axis];
    }
    chunkElements = stride;
  }

  /** Refuses chunks whose decoded size does not fit one Java array. */
  static void checkChunkSize(int[] chunks, ZarrDataType dtype) throws IOException {
    long bytes = dtype.size();
    for (int c : chunks) {
      bytes *= c;
    }
    if (bytes > Integer.MAX_VALUE - 64) {
      throw new IOException(
          "chunks " + Arrays.toString(chunks) + " of " + dtype + " are larger than 2 GiB");
    }
  }

  /**
   * Opens the array at {@code path} ("" for the store's root).
   *
   * @param cache where decoded chunks are kept (shared by the arrays of one source)
   * @throws IOException where there is no {@code .zarray} or it is not one this reader takes,
   *     naming the array and what is wrong
   */
  public static ZarrArray open(ZarrStore store, String path, ChunkCache cache) throws IOException {
    String key = join(path, ".zarray");
    byte[] bytes = store.get(key);
    if (bytes == null) {
      byte[] v3 = store.get(join(path, "zarr.json"));
      if (v3 != null) {
        return ZarrV3.array(store, path, v3, cache);
      }
      throw new IOException("no Zarr array at " + store.describe(key));
    }
    JsonNode meta;
    try {
      meta = JSON.readTree(bytes);
    } catch (IOException e) {
      throw new IOException("cannot parse " + store.describe(key) + ": " + e.getMessage(), e);
    }
    try {
      return parse(store, path, meta, cache);
    } catch (IOException e) {
      throw new IOException(store.describe(key) + ": " + e.getMessage(), e);
    }
  }

  private static ZarrArray parse(ZarrStore store, String path, JsonNode meta, ChunkCache cache)
      throws IOException {
    int format = meta.path("zarr_format").asInt(-1);
    if (format != 2) {
      throw new IOException("zarr_format " + meta.path("zarr_format") + " is not 2");
    }
    JsonNode shapeNode = meta.path("shape");
    JsonNode chunkNode = meta.path("chunks");
    if (!shapeNode.isArray() || !chunkNode.isArray() || shapeNode.size() != chunkNode.size()) {
      throw new IOException("shape and chunks must be lists of the same length");
    }
    int n = shapeNode.size();
    if (n == 0) {
      throw new IOException("a 0-dimensional array holds no image");
    }
    long[] shape = new long[n];
    int[] chunks = new int[n];
    long chunkElements = 1;
    for (int k = 0; k < n; k++) {
      if (!shapeNode.get(k).canConvertToLong() || !chunkNode.get(k).canConvertToInt()) {
        throw new IOException("shape and chunks must hold integers");
      }
      shape[k] = shapeNode.get(k).asLong();
      chunks[k] = chunkNode.get(k).asInt();
      if (shape[k] < 0 || chunks[k] < 1) {
        throw new IOException(
            "shape " + shapeNode + " and chunks " + chunkNode + " must be ≥ 0 and ≥ 1");
      }
      chunkElements *= chunks[k];
    }
    ZarrDataType dtype =
        ZarrDataType.parse(
            meta.path("dtype").isTextual()
                ? meta.get("dtype").asText()
                : String.valueOf(meta.get("dtype")));
    checkChunkSize(chunks, dtype);
    String order = meta.path("order").asText("C");
    if (!order.equals("C") && !order.equals("F")) {
      throw new IOException("order \"" + order + "\" is neither \"C\" nor \"F\"");
    }
    JsonNode filters = meta.get("filters");
    if (filters != null && !filters.isNull() && !(filters.isArray() && filters.isEmpty())) {
      throw new IOException("filters " + filters + " are not supported (only null)");
    }
    String separator = meta.path("dimension_separator").asText(".");
    if (!separator.equals(".") && !separator.equals("/")) {
      throw new IOException("dimension_separator \"" + separator + "\" is neither \".\" nor \"/\"");
    }
    float fill = fillValue(meta.get("fill_value"));
    ChunkCodec codec = ChunkCodec.of(meta.get("compressor"));
    return new ZarrArray(
        store,
        path,
        shape,
        chunks,
        dtype,
        order.equals("F"),
        fill,
        keys(store, path, "", separator),
        codec,
        cache);
  }

  static float fillValue(JsonNode node) throws IOException {
    if (node == null || node.isNull()) {
      return 0f;
    }
    if (node.isNumber()) {
      return (float) node.asDouble();
    }
    if (node.isTextual()) {
      switch (node.asText()) {
        case "NaN":
          return Float.NaN;
        case "Infinity":
          return Float.POSITIVE_INFINITY;
        case "-Infinity":
          return Float.NEGATIVE_INFINITY;
        default:
          // Zarr v3 writes a float's bits as a hex string, e.g. "0x7fc00000".
          String text = node.asText();
          if (text.matches("0x[0-9a-fA-F]{8}")) {
            return Float.intBitsToFloat(Integer.parseUnsignedInt(text.substring(2), 16));
          }
          break;
      }
    }
    throw new IOException("fill_value " + node + " is not a number");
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
      copyChunk(index, min, size, outStrides, out);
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

  /** The decoded chunk, or {@link ChunkCache#MISSING}. */
  byte[] chunk(long[] index) throws IOException {
    String key = chunkKey(index);
    return cache.get(key, () -> load(index, key));
  }

  private byte[] load(long[] index, String key) throws IOException {
    byte[] stored;
    try {
      stored = locator.fetch(index);
    } catch (IOException e) {
      throw new IOException(
          "chunk " + key + " of array " + describePath() + " cannot be read: " + e.getMessage(), e);
    }
    if (stored == null) {
      return ChunkCache.MISSING;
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

  private void copyChunk(long[] index, long[] min, int[] size, int[] outStrides, float[] out)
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
      if (data == ChunkCache.MISSING) {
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
