package org.leversc.fiji.volume.zarr;

import com.fasterxml.jackson.databind.JsonNode;
import com.github.luben.zstd.Zstd;
import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.util.zip.DataFormatException;
import java.util.zip.GZIPInputStream;
import java.util.zip.Inflater;

/**
 * A Zarr v2 {@code compressor}: turns a stored chunk into its raw bytes. Thread-safe (no state is
 * shared between calls).
 */
public interface ChunkCodec {

  /**
   * Decodes one chunk.
   *
   * @param encoded the bytes the store holds
   * @param decodedSize how many bytes the chunk must decode to
   * @throws IOException saying what failed (the caller names the chunk)
   */
  byte[] decode(byte[] encoded, int decodedSize) throws IOException;

  /** The codec for a {@code .zarray}'s {@code compressor} value (null or JSON null: none). */
  static ChunkCodec of(JsonNode compressor) throws IOException {
    if (compressor == null || compressor.isNull()) {
      return (encoded, size) -> encoded;
    }
    String id = compressor.path("id").asText("");
    switch (id) {
      case "blosc":
        return BloscDecoder::decode;
      case "zlib":
        return (encoded, size) -> inflate(encoded, size, false);
      case "gzip":
        return ChunkCodec::gunzip;
      case "zstd":
        return ChunkCodec::unzstd;
      default:
        throw new IOException(
            "compressor \""
                + id
                + "\" is not supported (supported: blosc, zlib, gzip, zstd or none)");
    }
  }

  /** zlib (RFC 1950) or, with {@code raw}, deflate (RFC 1951) data of a known decoded size. */
  static byte[] inflate(byte[] encoded, int size, boolean raw) throws IOException {
    Inflater inflater = new Inflater(raw);
    try {
      inflater.setInput(encoded);
      byte[] out = new byte[size];
      int n = 0;
      while (n < size && !inflater.finished()) {
        int got = inflater.inflate(out, n, size - n);
        if (got == 0 && (inflater.needsInput() || inflater.needsDictionary())) {
          throw new IOException("zlib stream ends after " + n + " of " + size + " bytes");
        }
        n += got;
      }
      if (n != size) {
        throw new IOException("zlib stream holds " + n + " bytes, expected " + size);
      }
      return out;
    } catch (DataFormatException e) {
      throw new IOException("zlib: " + e.getMessage(), e);
    } finally {
      inflater.end();
    }
  }

  private static byte[] gunzip(byte[] encoded, int size) throws IOException {
    try (GZIPInputStream in = new GZIPInputStream(new ByteArrayInputStream(encoded))) {
      byte[] out = in.readNBytes(size);
      if (out.length != size || in.read() >= 0) {
        throw new IOException("gzip stream does not hold " + size + " bytes");
      }
      return out;
    } catch (java.util.zip.ZipException e) {
      throw new IOException("gzip: " + e.getMessage(), e);
    }
  }

  private static byte[] unzstd(byte[] encoded, int size) throws IOException {
    return ZstdFrames.decompress(encoded, 0, encoded.length, size);
  }

  /** zstd frames through zstd-jni; errors become IOExceptions. */
  final class ZstdFrames {
    private ZstdFrames() {}

    /** Decompresses zstd frame(s) that must hold exactly {@code size} bytes. */
    static byte[] decompress(byte[] src, int offset, int length, int size) throws IOException {
      byte[] out = new byte[size];
      long n;
      try {
        n = Zstd.decompressByteArray(out, 0, size, src, offset, length);
      } catch (RuntimeException e) {
        throw new IOException("zstd: " + e.getMessage(), e);
      } catch (LinkageError e) {
        // zstd-jni's native library is not there for this platform, or did not load.
        throw new IOException("zstd is not available on this platform: " + e, e);
      }
      if (Zstd.isError(n)) {
        throw new IOException("zstd: " + Zstd.getErrorName(n));
      }
      if (n != size) {
        throw new IOException("zstd frame holds " + n + " bytes, expected " + size);
      }
      return out;
    }
  }
}
