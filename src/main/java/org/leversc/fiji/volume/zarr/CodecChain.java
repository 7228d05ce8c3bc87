package org.leversc.fiji.volume.zarr;

import com.fasterxml.jackson.databind.JsonNode;
import java.io.IOException;
import java.util.zip.CRC32C;

/**
 * A Zarr v3 codec list as this reader takes it: {@code transpose} only where it is the identity,
 * then {@code bytes} (either endianness) or {@code sharding_indexed} (index at the end or the
 * start, its codecs {@code bytes} and {@code crc32c}), then at most one of {@code blosc}, {@code
 * gzip}, {@code zstd}, and {@code crc32c} (checked). Data types uint8, int8, uint16, int16,
 * float32.
 *
 * @param dtype the element type the chain yields (null where it shards)
 * @param codec how a stored chunk becomes its raw bytes (null where it shards)
 * @param shard the sharding codec's settings, or null
 */
record CodecChain(ZarrDataType dtype, ChunkCodec codec, Sharding shard) {

  /**
   * A {@code sharding_indexed} codec.
   *
   * @param innerShape the inner chunks' shape
   * @param chain the inner chunks' codecs
   * @param indexAtEnd whether the index is at the shard's end
   * @param indexCrc whether the index carries a crc32c
   */
  record Sharding(int[] innerShape, CodecChain chain, boolean indexAtEnd, boolean indexCrc) {}

  /** Parses a codec list for elements of {@code dataType}; {@code what} names it in messages. */
  static CodecChain parse(JsonNode codecs, String dataType, String what) throws IOException {
    if (!codecs.isArray() || codecs.isEmpty()) {
      throw new IOException(what + " " + codecs + " is not a non-empty list");
    }
    ZarrDataType dtype = null;
    Sharding shard = null;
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
              CodecChain innerChain = parse(conf.path("codecs"), dataType, "sharding codecs");
              if (innerChain.shard() != null) {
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
              shard = new Sharding(inner, innerChain, atEnd, indexCrc);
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
          compressor = ChunkCodec.of(ZarrJson.JSON.createObjectNode().put("id", name));
          break;
        default:
          throw new IOException(what + ": the codec \"" + name + "\" is not supported");
      }
    }
    if (shard != null) {
      return new CodecChain(null, null, shard);
    }
    if (dtype == null) {
      throw new IOException(what + " " + codecs + " has no bytes codec");
    }
    ChunkCodec decompress = compressor == null ? (bytes, size) -> bytes : compressor;
    boolean checked = crc;
    ChunkCodec codec = (bytes, size) -> decompress.decode(checked ? stripCrc(bytes) : bytes, size);
    return new CodecChain(dtype, codec, null);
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
}
