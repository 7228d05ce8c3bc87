package org.leversc.fiji.volume.zarr;

import com.fasterxml.jackson.databind.JsonNode;
import java.io.IOException;
import java.util.Arrays;

/**
 * What a Zarr array's metadata says, v2 ({@code .zarray}) and v3 ({@code zarr.json}) alike: its
 * shape, the chunks it is read in (a sharded array's inner chunks), the element type and order, the
 * fill value, how chunk keys are spelled and how a stored chunk is decoded. Parsing checks
 * everything a reader relies on, so a record is one {@link ZarrArray} can read.
 *
 * @param path the array's path in its store ("" for the root)
 * @param zarrFormat 2 or 3
 * @param shape the array's shape, in its own axis order
 * @param chunks the shape of the unit that is fetched and decoded (inner chunks where sharded)
 * @param dtype the element type
 * @param fortranOrder whether a chunk's elements are stored first axis fastest
 * @param fill the value a chunk the store does not hold reads as
 * @param keyPrefix what a chunk key starts with after the path ({@code "c/"} for v3's default)
 * @param separator what joins a key's chunk indices ("." or "/")
 * @param codec how a stored chunk becomes its raw bytes
 * @param shard where chunks live in shards (Zarr v3 {@code sharding_indexed}), or null
 */
public record ZarrArrayMetadata(
    String path,
    int zarrFormat,
    long[] shape,
    int[] chunks,
    ZarrDataType dtype,
    boolean fortranOrder,
    float fill,
    String keyPrefix,
    String separator,
    ChunkCodec codec,
    Shards shard) {

  /**
   * A sharded array's layout: chunks (the keys) hold {@code perShard} inner chunks each, and an
   * index of {@code 16 · count} bytes (plus a crc32c) at its end or start.
   *
   * @param perShard inner chunks per shard along each axis
   * @param count inner chunks per shard
   * @param indexAtEnd whether the index is at the shard's end
   * @param indexCrc whether the index carries a crc32c
   */
  public record Shards(int[] perShard, int count, boolean indexAtEnd, boolean indexCrc) {
    public Shards {
      perShard = perShard.clone();
    }

    /** The index's size in bytes. */
    public int indexBytes() {
      return 16 * count + (indexCrc ? 4 : 0);
    }

    @Override
    public int[] perShard() {
      return perShard.clone();
    }
  }

  public ZarrArrayMetadata {
    shape = shape.clone();
    chunks = chunks.clone();
  }

  @Override
  public long[] shape() {
    return shape.clone();
  }

  @Override
  public int[] chunks() {
    return chunks.clone();
  }

  /** The number of elements of one decoded chunk. */
  public long chunkElements() {
    long n = 1;
    for (int c : chunks) {
      n *= c;
    }
    return n;
  }

  /** The size of one decoded chunk in bytes (what every stored chunk must decode to). */
  public long chunkBytes() {
    return chunkElements() * dtype.size();
  }

  /**
   * Reads the metadata of the array at {@code path}: {@code .zarray}, else {@code zarr.json}.
   *
   * @throws IOException where there is none or it is not one this reader takes, naming the file and
   *     what is wrong
   */
  public static ZarrArrayMetadata read(ZarrStore store, String path) throws IOException {
    String v2 = ZarrArray.join(path, ".zarray");
    JsonNode meta = ZarrJson.read(store, v2);
    if (meta != null) {
      try {
        return parseV2(path, meta);
      } catch (IOException e) {
        throw new IOException(store.describe(v2) + ": " + e.getMessage(), e);
      }
    }
    String v3 = ZarrArray.join(path, "zarr.json");
    meta = ZarrJson.read(store, v3);
    if (meta == null) {
      throw new IOException("no Zarr array at " + store.describe(v2));
    }
    try {
      return parseV3(path, meta);
    } catch (IOException e) {
      throw new IOException(store.describe(v3) + ": " + e.getMessage(), e);
    }
  }

  /** A Zarr v2 {@code .zarray}. */
  static ZarrArrayMetadata parseV2(String path, JsonNode meta) throws IOException {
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
    return new ZarrArrayMetadata(
        path, 2, shape, chunks, dtype, order.equals("F"), fill, "", separator, codec, null);
  }

  /** A Zarr v3 {@code zarr.json} of node_type "array". */
  static ZarrArrayMetadata parseV3(String path, JsonNode meta) throws IOException {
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
    int[] outer = positiveInts(grid.path("configuration").path("chunk_shape"), n, "chunk_shape");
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
    float fill = fillValue(meta.get("fill_value"));
    String dataType = meta.path("data_type").asText("");
    CodecChain chain = CodecChain.parse(meta.path("codecs"), dataType, "codecs");
    if (chain.shard() == null) {
      checkChunkSize(outer, chain.dtype());
      return new ZarrArrayMetadata(
          path,
          3,
          shape,
          outer,
          chain.dtype(),
          false,
          fill,
          prefix,
          separator,
          chain.codec(),
          null);
    }
    CodecChain.Sharding shard = chain.shard();
    int[] inner = shard.innerShape();
    if (inner.length != n) {
      throw new IOException("sharding chunk_shape has " + inner.length + " axes for " + n);
    }
    int[] perShard = new int[n];
    int count = 1;
    for (int k = 0; k < n; k++) {
      if (inner[k] < 1 || outer[k] % inner[k] != 0) {
        throw new IOException(
            "sharding chunk_shape "
                + Arrays.toString(inner)
                + " does not divide the shard shape "
                + Arrays.toString(outer));
      }
      perShard[k] = outer[k] / inner[k];
      count *= perShard[k];
      if (count > (1 << 26)) {
        throw new IOException("shards of more than 2^26 inner chunks are not supported");
      }
    }
    CodecChain innerChain = shard.chain();
    checkChunkSize(inner, innerChain.dtype());
    return new ZarrArrayMetadata(
        path,
        3,
        shape,
        inner,
        innerChain.dtype(),
        false,
        fill,
        prefix,
        separator,
        innerChain.codec(),
        new Shards(perShard, count, shard.indexAtEnd(), shard.indexCrc()));
  }

  private static int[] positiveInts(JsonNode node, int n, String what) throws IOException {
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

  /** A {@code fill_value}: a number, "NaN", "±Infinity", or (v3) a float's bits in hex. */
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
}
