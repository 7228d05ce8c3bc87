package org.leversc.fiji.volume.zarr;

import com.fasterxml.jackson.databind.JsonNode;
import java.io.IOException;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.zip.CRC32C;

/**
 * Zarr v3 arrays ({@code zarr.json}, node_type "array"): data types uint8, int8, uint16, int16,
 * float32; a regular chunk grid; chunk key encodings "default" and "v2"; codecs {@code bytes}
 * (either endianness), {@code transpose} only where it is the identity, {@code blosc}, {@code
 * gzip}, {@code zstd}, {@code crc32c} (checked), and {@code sharding_indexed} (index at the end or
 * the start, its codecs {@code bytes} and {@code crc32c}), read one inner chunk at a time by byte
 * ranges.
 */
final class ZarrV3 {

  private static final long EMPTY = -1L; // 2^64 − 1 as a signed long: an inner chunk not written

  private ZarrV3() {}

  static ZarrArray array(ZarrStore store, String path, byte[] json, ChunkCache cache)
      throws IOException {
    String where = store.describe(ZarrArray.join(path, "zarr.json"));
    JsonNode meta;
    try {
      meta = ZarrArray.JSON.readTree(json);
    } catch (IOException e) {
      throw new IOException("cannot parse " + where + ": " + e.getMessage(), e);
    }
    try {
      return parse(store, path, meta, cache);
    } catch (IOException e) {
      throw new IOException(where + ": " + e.getMessage(), e);
    }
  }

  private static ZarrArray parse(ZarrStore store, String path, JsonNode meta, ChunkCache cache)
      throws IOException {
    if (meta.path("zarr_format").asInt(-1) != 3) {
      throw new IOException("zarr_format " + meta.path("zarr_format") + " is not 3");
    }
    if (!meta.path("node_type").asText("").equals("array")) {
      throw new IOException("node_type " + meta.path("node_type") + " is not \"array\"");
    }
    JsonNode st = meta.get("storage_transformers");
    if (st != null && !(st.isArray() && st.isEmpty())) {
      throw new IOException("storage_transformers " + st + " are not supported");
    }
    JsonNode shapeNode = meta.path("shape");
    if (!shapeNode.isArray() || shapeNode.isEmpty()) {
      throw new IOException("shape " + shapeNode + " is not a non-empty list");
    }
    int n = shapeNode.size();
    long[] shape = new long[n];
    for (int k = 0; k < n; k++) {
      shape[k] = shapeNode.get(k).asLong(-1);
      if (shape[k] < 0) {
        throw new IOException("shape " + shapeNode + " must hold integers ≥ 0");
      }
    }
    JsonNode grid = meta.path("chunk_grid");
    if (!grid.path("name").asText("").equals("regular")) {
      throw new IOException("chunk_grid " + grid + " is not \"regular\"");
    }
    int[] outer = ints(grid.path("configuration").path("chunk_shape"), n, "chunk_shape");
    JsonNode encoding = meta.path("chunk_key_encoding");
    String encodingName = encoding.path("name").asText("default");
    String separator;
    String prefix;
    if (encodingName.equals("default")) {
      separator = encoding.path("configuration").path("separator").asText("/");
      prefix = "c" + separator;
    } else if (encodingName.equals("v2")) {
      separator = encoding.path("configuration").path("separator").asText(".");
      prefix = "";
    } else {
      throw new IOException("chunk_key_encoding \"" + encodingName + "\" is not supported");
    }
    if (!separator.equals("/") && !separator.equals(".")) {
      throw new IOException("chunk key separator \"" + separator + "\" is neither / nor .");
    }
    float fill = ZarrArray.fillValue(meta.get("fill_value"));
    String dataType = meta.path("data_type").asText("");
    Chain chain = chain(meta.path("codecs"), dataType, "codecs");
    ZarrArray.ChunkLocator keys = ZarrArray.keys(store, path, prefix, separator);
    if (chain.shard == null) {
      ZarrArray.checkChunkSize(outer, chain.dtype);
      return new ZarrArray(
          store, path, shape, outer, chain.dtype, false, fill, keys, chain.codec, cache);
    }
    Shard shard = chain.shard;
    int[] inner = shard.innerShape;
    if (inner.length != n) {
      throw new IOException("sharding chunk_shape has " + inner.length + " axes for " + n);
    }
    int[] perShard = new int[n];
    int count = 1;
    for (int k = 0; k < n; k++) {
      if (inner[k] < 1 || outer[k] % inner[k] != 0) {
        throw new IOException(
            "sharding chunk_shape "
                + java.util.Arrays.toString(inner)
                + " does not divide the shard shape "
                + java.util.Arrays.toString(outer));
      }
      perShard[k] = outer[k] / inner[k];
      count *= perShard[k];
      if (count > (1 << 26)) {
        throw new IOException("shards of more than 2^26 inner chunks are not supported");
      }
    }
    ZarrArray.checkChunkSize(inner, shard.chain.dtype);
    return new ZarrArray(
        store,
        path,
        shape,
        inner,
        shard.chain.dtype,
        false,
        fill,
        new ShardLocator(store, keys, perShard, count, shard.indexAtEnd, shard.indexCrc),
        shard.chain.codec,
        cache);
  }

  private static int[] ints(JsonNode node, int n, String what) throws IOException {
    if (!node.isArray() || node.size() != n) {
      throw new IOException(what + " " + node + " does not have " + n + " values");
    }
    int[] out = new int[n];
    for (int k = 0; k < n; k++) {
      out[k] = node.get(k).asInt(0);
      if (out[k] < 1) {
        throw new IOException(what + " " + node + " must hold integers ≥ 1");
      }
    }
    return out;
  }

  /** A parsed codec list: the element type it yields, and how a stored chunk is decoded. */
  private record Chain(ZarrDataType dtype, ChunkCodec codec, Shard shard) {}

  private record Shard(int[] innerShape, Chain chain, boolean indexAtEnd, boolean indexCrc) {}

  private static Chain chain(JsonNode codecs, String dataType, String what) throws IOException {
    if (!codecs.isArray() || codecs.isEmpty()) {
      throw new IOException(what + " " + codecs + " is not a non-empty list");
    }
    ZarrDataType dtype = null;
    Shard shard = null;
    ChunkCodec compressor = null;
    boolean crc = false;
    for (JsonNode c : codecs) {
      String name = c.isTextual() ? c.asText() : c.path("name").asText("");
      JsonNode conf = c.path("configuration");
      if (dtype == null && shard == null) {
        // Array → array, then array → bytes.
        switch (name) {
          case "transpose":
            {
              JsonNode order = conf.path("order");
              for (int k = 0; k < order.size(); k++) {
                if (order.get(k).asInt(-1) != k) {
                  throw new IOException("a transpose codec " + order + " is not supported");
                }
              }
              continue;
            }
          case "bytes":
            dtype = dtype(dataType, conf.path("endian").asText("little"));
            continue;
          case "sharding_indexed":
            {
              Chain innerChain = chain(conf.path("codecs"), dataType, "sharding codecs");
              if (innerChain.shard != null) {
                throw new IOException("nested sharding is not supported");
              }
              boolean atEnd = conf.path("index_location").asText("end").equals("end");
              boolean indexCrc = false;
              for (JsonNode ic : conf.path("index_codecs")) {
                String icName = ic.path("name").asText("");
                if (icName.equals("crc32c")) {
                  indexCrc = true;
                } else if (!icName.equals("bytes")
                    || !ic.path("configuration").path("endian").asText("little").equals("little")) {
                  throw new IOException(
                      "shard index codec " + ic + " is not supported (bytes little, crc32c)");
                }
              }
              int[] inner = new int[conf.path("chunk_shape").size()];
              for (int k = 0; k < inner.length; k++) {
                inner[k] = conf.path("chunk_shape").get(k).asInt(0);
              }
              shard = new Shard(inner, innerChain, atEnd, indexCrc);
              continue;
            }
          default:
            throw new IOException(
                what
                    + ": the codec \""
                    + name
                    + "\" where bytes or sharding_indexed should be"
                    + " is not supported");
        }
      }
      if (shard != null) {
        throw new IOException(what + ": codecs after sharding_indexed are not supported");
      }
      // Bytes → bytes.
      switch (name) {
        case "crc32c":
          crc = true;
          break;
        case "blosc":
        case "gzip":
        case "zstd":
          if (compressor != null) {
            throw new IOException(what + ": more than one compressor is not supported");
          }
          if (crc) {
            throw new IOException(what + ": a compressor after crc32c is not supported");
          }
          compressor = ChunkCodec.of(ZarrArray.JSON.createObjectNode().put("id", name));
          break;
        default:
          throw new IOException(what + ": the codec \"" + name + "\" is not supported");
      }
    }
    if (shard != null) {
      return new Chain(null, null, shard);
    }
    if (dtype == null) {
      throw new IOException(what + " " + codecs + " has no bytes codec");
    }
    ChunkCodec decompress = compressor == null ? (bytes, size) -> bytes : compressor;
    boolean checked = crc;
    ChunkCodec codec = (bytes, size) -> decompress.decode(checked ? stripCrc(bytes) : bytes, size);
    return new Chain(dtype, codec, null);
  }

  private static ZarrDataType dtype(String dataType, String endian) throws IOException {
    String order = endian.equals("big") ? ">" : "<";
    String v2;
    switch (dataType) {
      case "uint8":
        v2 = "|u1";
        break;
      case "int8":
        v2 = "|i1";
        break;
      case "uint16":
        v2 = order + "u2";
        break;
      case "int16":
        v2 = order + "i2";
        break;
      case "float32":
        v2 = order + "f4";
        break;
      default:
        throw new IOException(
            "data_type \""
                + dataType
                + "\" is not supported (supported: uint8, int8, uint16, int16, float32)");
    }
    return ZarrDataType.parse(v2);
  }

  /** Checks and removes a trailing crc32c (little-endian) of the bytes before it. */
  static byte[] stripCrc(byte[] bytes) throws IOException {
    if (bytes.length < 4) {
      throw new IOException("shorter than its crc32c checksum");
    }
    int n = bytes.length - 4;
    CRC32C crc = new CRC32C();
    crc.update(bytes, 0, n);
    int stored = BloscDecoder.int32(bytes, n);
    if ((int) crc.getValue() != stored) {
      throw new IOException("crc32c checksum does not match");
    }
    return java.util.Arrays.copyOf(bytes, n);
  }

  /**
   * Inner chunks of shards: the shard's index (offset and length of each inner chunk, C order) is
   * read once per shard and kept; an inner chunk is one range read.
   */
  private static final class ShardLocator implements ZarrArray.ChunkLocator {
    private static final int INDEXES_KEPT = 1024;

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
            return size() > INDEXES_KEPT;
          }
        };
    private static final long[] NO_SHARD = new long[0];

    ShardLocator(
        ZarrStore store,
        ZarrArray.ChunkLocator shardKeys,
        int[] perShard,
        int count,
        boolean atEnd,
        boolean crc) {
      this.store = store;
      this.shardKeys = shardKeys;
      this.perShard = perShard;
      this.count = count;
      this.atEnd = atEnd;
      this.crc = crc;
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
      return shardKeys.name(shardOf(index)) + " inner chunk " + java.util.Arrays.toString(inner);
    }

    @Override
    public byte[] fetch(long[] index) throws IOException {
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
      if (offset < 0 || length < 0 || length > Integer.MAX_VALUE) {
        throw new IOException("shard index entry " + offset + " + " + length + " is invalid");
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
          body = crc ? stripCrc(raw) : raw;
        } catch (IOException e) {
          throw new IOException("shard index of " + store.describe(key) + ": " + e.getMessage());
        }
        entries = new long[2 * count];
        java.nio.ByteBuffer.wrap(body)
            .order(java.nio.ByteOrder.LITTLE_ENDIAN)
            .asLongBuffer()
            .get(entries);
      }
      synchronized (indexes) {
        indexes.put(key, entries);
      }
      return entries;
    }
  }
}
