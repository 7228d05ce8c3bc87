package org.leversc.fiji.volume.zarr;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import com.github.luben.zstd.Zstd;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.function.Predicate;
import java.util.function.ToDoubleFunction;
import java.util.zip.GZIPOutputStream;

/**
 * Writes Zarr v2 arrays and OME-NGFF 0.4 metadata for the reader's tests: every dtype the reader
 * takes, C order, either separator, each compressor (Blosc frames through {@link
 * BloscTestEncoder}), edge chunks padded to full size as zarr stores them.
 */
public final class ZarrTestWriter {

  static final ObjectMapper JSON = new ObjectMapper();

  /** How chunks are compressed, with the {@code .zarray} compressor it declares. */
  public interface Codec {
    byte[] encode(byte[] raw, int typesize);

    String json();
  }

  public static final Codec NONE = codec(null, (raw, ts) -> raw);
  public static final Codec ZLIB =
      codec("{\"id\":\"zlib\",\"level\":6}", (raw, ts) -> BloscTestEncoder.deflate(raw));
  public static final Codec GZIP = codec("{\"id\":\"gzip\",\"level\":5}", (raw, ts) -> gzip(raw));
  public static final Codec ZSTD =
      codec("{\"id\":\"zstd\",\"level\":3}", (raw, ts) -> Zstd.compress(raw, 3));

  /** A Blosc codec: shuffle 0/1/2, the block size in bytes, memcpyed or not, split or not. */
  public static Codec blosc(
      BloscTestEncoder.Compressor c,
      int shuffle,
      int blocksize,
      boolean memcpy,
      boolean dontSplit) {
    String cname = c.name().toLowerCase();
    return codec(
        "{\"id\":\"blosc\",\"cname\":\""
            + cname
            + "\",\"clevel\":5,\"shuffle\":"
            + shuffle
            + ",\"blocksize\":0}",
        (raw, ts) -> BloscTestEncoder.encode(raw, ts, shuffle, c, blocksize, memcpy, dontSplit));
  }

  private static Codec codec(
      String json, java.util.function.BiFunction<byte[], Integer, byte[]> f) {
    return new Codec() {
      @Override
      public byte[] encode(byte[] raw, int typesize) {
        return f.apply(raw, typesize);
      }

      @Override
      public String json() {
        return json == null ? "null" : json;
      }
    };
  }

  private static byte[] gzip(byte[] raw) {
    try {
      ByteArrayOutputStream out = new ByteArrayOutputStream();
      try (GZIPOutputStream gz = new GZIPOutputStream(out)) {
        gz.write(raw);
      }
      return out.toByteArray();
    } catch (IOException e) {
      throw new UncheckedIOException(e);
    }
  }

  /** One array to write. */
  public static final class Spec {
    public String dtype = "<u2";
    public long[] shape;
    public int[] chunks;
    public String separator = ".";
    public Codec codec = NONE;
    public String fill = "0";

    /** Value at an index (array axis order); stored as the dtype (cast). */
    public ToDoubleFunction<long[]> values = p -> 0;

    /** Chunks (by chunk index) not written: they read as the fill value. */
    public Predicate<long[]> skip = c -> false;

    public Spec(long[] shape, int[] chunks) {
      this.shape = shape;
      this.chunks = chunks;
    }
  }

  /** Writes the array's {@code .zarray} and chunks under {@code dir}. */
  public static void write(Path dir, Spec s) throws IOException {
    Files.createDirectories(dir);
    int n = s.shape.length;
    ObjectNode meta = JSON.createObjectNode();
    meta.put("zarr_format", 2);
    ArrayNode shape = meta.putArray("shape");
    ArrayNode chunks = meta.putArray("chunks");
    for (int k = 0; k < n; k++) {
      shape.add(s.shape[k]);
      chunks.add(s.chunks[k]);
    }
    meta.put("dtype", s.dtype);
    meta.set("compressor", JSON.readTree(s.codec.json()));
    meta.set("fill_value", JSON.readTree(s.fill));
    meta.put("order", "C");
    meta.putNull("filters");
    meta.put("dimension_separator", s.separator);
    Files.write(
        dir.resolve(".zarray"), JSON.writerWithDefaultPrettyPrinter().writeValueAsBytes(meta));
    long[] grid = new long[n];
    for (int k = 0; k < n; k++) {
      grid[k] = (s.shape[k] + s.chunks[k] - 1) / s.chunks[k];
    }
    int elements = 1;
    for (int c : s.chunks) {
      elements *= c;
    }
    int size = typesize(s.dtype);
    long[] index = new long[n];
    while (true) {
      if (!s.skip.test(index.clone())) {
        byte[] raw = new byte[elements * size];
        long[] p = new long[n];
        for (int e = 0; e < elements; e++) {
          int rest = e;
          boolean inside = true;
          for (int k = n - 1; k >= 0; k--) {
            p[k] = index[k] * s.chunks[k] + rest % s.chunks[k];
            rest /= s.chunks[k];
            inside &= p[k] < s.shape[k];
          }
          // zarr pads edge chunks; what it pads with does not matter, so pad with garbage.
          double v = inside ? s.values.applyAsDouble(p) : 12345;
          store(raw, e, s.dtype, v);
        }
        StringBuilder key = new StringBuilder();
        for (int k = 0; k < n; k++) {
          key.append(k == 0 ? "" : s.separator).append(index[k]);
        }
        Path file = dir.resolve(key.toString());
        Files.createDirectories(file.getParent());
        Files.write(file, s.codec.encode(raw, size));
      }
      int k = n - 1;
      while (k >= 0 && index[k] == grid[k] - 1) {
        index[k] = 0;
        k--;
      }
      if (k < 0) {
        return;
      }
      index[k]++;
    }
  }

  static int typesize(String dtype) {
    return Integer.parseInt(dtype.substring(2));
  }

  static void store(byte[] raw, int e, String dtype, double v) {
    boolean big = dtype.charAt(0) == '>';
    switch (dtype.substring(1)) {
      case "u1":
      case "i1":
        raw[e] = (byte) (long) v;
        break;
      case "u2":
      case "i2":
        {
          int x = (int) (long) v;
          raw[2 * e + (big ? 1 : 0)] = (byte) x;
          raw[2 * e + (big ? 0 : 1)] = (byte) (x >> 8);
          break;
        }
      case "f4":
        {
          int x = Float.floatToRawIntBits((float) v);
          for (int b = 0; b < 4; b++) {
            raw[4 * e + (big ? 3 - b : b)] = (byte) (x >> (8 * b));
          }
          break;
        }
      default:
        throw new IllegalArgumentException(dtype);
    }
  }

  /**
   * Writes {@code .zgroup} and {@code .zattrs} with one multiscale: the given axes (names; types
   * from the names), dataset paths "0", "1", … with the given scales, and omero channels.
   */
  static void writeMultiscales(
      Path dir, String axes, double[][] scales, String omeroJson, String name) throws IOException {
    Files.createDirectories(dir);
    Files.writeString(dir.resolve(".zgroup"), "{\"zarr_format\": 2}");
    ObjectNode root = JSON.createObjectNode();
    ObjectNode m = root.putArray("multiscales").addObject();
    m.put("version", "0.4");
    if (name != null) {
      m.put("name", name);
    }
    ArrayNode ax = m.putArray("axes");
    for (char a : axes.toCharArray()) {
      ObjectNode o = ax.addObject();
      o.put("name", String.valueOf(a));
      o.put("type", a == 't' ? "time" : a == 'c' ? "channel" : "space");
      if ("zyx".indexOf(a) >= 0) {
        o.put("unit", "micrometer");
      }
    }
    ArrayNode ds = m.putArray("datasets");
    for (int l = 0; l < scales.length; l++) {
      ObjectNode d = ds.addObject();
      d.put("path", String.valueOf(l));
      ObjectNode t = d.putArray("coordinateTransformations").addObject();
      t.put("type", "scale");
      ArrayNode sc = t.putArray("scale");
      for (double v : scales[l]) {
        sc.add(v);
      }
    }
    if (omeroJson != null) {
      root.set("omero", JSON.readTree(omeroJson));
    }
    Files.write(
        dir.resolve(".zattrs"), JSON.writerWithDefaultPrettyPrinter().writeValueAsBytes(root));
  }
}
