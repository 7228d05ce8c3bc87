package org.leversc.fiji.volume.zarr;

import com.github.luben.zstd.Zstd;
import java.io.ByteArrayOutputStream;
import java.util.Arrays;
import java.util.zip.Deflater;
import net.jpountz.lz4.LZ4Factory;

/**
 * Writes Blosc1 chunks for the reader's tests, following the c-blosc 1.x layout: header, block
 * offsets, each block shuffled and split into streams as c-blosc splits it, a stream stored raw
 * where compressing does not make it smaller.
 */
public final class BloscTestEncoder {

  public enum Compressor {
    BLOSCLZ(0),
    LZ4(1),
    ZLIB(3),
    ZSTD(4);

    final int code;

    Compressor(int code) {
      this.code = code;
    }
  }

  private BloscTestEncoder() {}

  /**
   * @param shuffle 0 none, 1 byte, 2 bit
   * @param blocksize bytes per block (the last block holds the leftover)
   * @param memcpy write the memcpyed form (raw bytes after the header)
   * @param dontSplit set flag bit 4: one stream per block
   * @param compressor BLOSCLZ stores every stream raw (no encoder here)
   */
  static byte[] encode(
      byte[] raw,
      int typesize,
      int shuffle,
      Compressor compressor,
      int blocksize,
      boolean memcpy,
      boolean dontSplit) {
    int flags = compressor.code << 5;
    if (shuffle == 1) {
      flags |= BloscDecoder.DOSHUFFLE;
    } else if (shuffle == 2) {
      flags |= BloscDecoder.DOBITSHUFFLE;
    }
    if (dontSplit) {
      flags |= BloscDecoder.DONT_SPLIT;
    }
    // As c-blosc: a block is never larger than the buffer, and holds whole elements.
    blocksize = Math.max(1, Math.min(blocksize, raw.length));
    if (blocksize > typesize) {
      blocksize = blocksize / typesize * typesize;
    }
    ByteArrayOutputStream out = new ByteArrayOutputStream();
    byte[] header = new byte[16];
    header[0] = 2;
    header[1] = 1;
    header[3] = (byte) typesize;
    put32(header, 4, raw.length);
    put32(header, 8, blocksize);
    if (memcpy) {
      header[2] = (byte) (flags | BloscDecoder.MEMCPYED);
      put32(header, 12, raw.length + 16);
      out.writeBytes(header);
      out.writeBytes(raw);
      return out.toByteArray();
    }
    header[2] = (byte) flags;
    int nblocks = (raw.length + blocksize - 1) / blocksize;
    byte[] starts = new byte[4 * nblocks];
    ByteArrayOutputStream body = new ByteArrayOutputStream();
    int offset = 16 + starts.length;
    for (int b = 0; b < nblocks; b++) {
      put32(starts, 4 * b, offset + body.size());
      int from = b * blocksize;
      int bsize = Math.min(blocksize, raw.length - from);
      boolean leftover = bsize < blocksize;
      byte[] block = Arrays.copyOfRange(raw, from, from + bsize);
      if (shuffle == 1 && typesize > 1) {
        block = shuffle(block, typesize);
      } else if (shuffle == 2 && bsize >= typesize) {
        block = bitShuffle(block, typesize);
      }
      boolean split =
          !dontSplit
              && typesize <= BloscDecoder.MAX_SPLITS
              && bsize / typesize >= BloscDecoder.MIN_BUFFERSIZE
              && !leftover;
      int nsplits = split ? typesize : 1;
      int neblock = bsize / nsplits;
      for (int j = 0; j < nsplits; j++) {
        byte[] stream = Arrays.copyOfRange(block, j * neblock, (j + 1) * neblock);
        byte[] packed = compress(compressor, stream);
        if (packed == null || packed.length >= neblock) {
          packed = stream;
        }
        byte[] len = new byte[4];
        put32(len, 0, packed.length);
        body.writeBytes(len);
        body.writeBytes(packed);
      }
    }
    put32(header, 12, offset + body.size());
    out.writeBytes(header);
    out.writeBytes(starts);
    out.writeBytes(body.toByteArray());
    return out.toByteArray();
  }

  private static byte[] compress(Compressor c, byte[] stream) {
    switch (c) {
      case LZ4:
        return LZ4Factory.safeInstance().fastCompressor().compress(stream);
      case ZSTD:
        return Zstd.compress(stream, 3);
      case ZLIB:
        return deflate(stream);
      default:
        return null;
    }
  }

  static byte[] deflate(byte[] data) {
    Deflater d = new Deflater(6);
    d.setInput(data);
    d.finish();
    ByteArrayOutputStream out = new ByteArrayOutputStream();
    byte[] buf = new byte[4096];
    while (!d.finished()) {
      out.write(buf, 0, d.deflate(buf));
    }
    d.end();
    return out.toByteArray();
  }

  static byte[] shuffle(byte[] block, int typesize) {
    byte[] out = block.clone();
    int n = block.length / typesize;
    for (int i = 0; i < n; i++) {
      for (int j = 0; j < typesize; j++) {
        out[j * n + i] = block[i * typesize + j];
      }
    }
    return out;
  }

  /** c-blosc 1.x bit shuffle: whole blocks of a multiple of 8 elements, else stored as is. */
  static byte[] bitShuffle(byte[] block, int typesize) {
    int n = block.length / typesize;
    if (n % 8 != 0) {
      return block.clone();
    }
    byte[] out = block.clone();
    Arrays.fill(out, 0, n * typesize, (byte) 0);
    for (int i = 0; i < n; i++) {
      for (int j = 0; j < typesize; j++) {
        int v = block[i * typesize + j] & 0xFF;
        for (int b = 0; b < 8; b++) {
          if ((v & (1 << b)) != 0) {
            int bit = (8 * j + b) * n + i;
            out[bit >> 3] |= (byte) (1 << (bit & 7));
          }
        }
      }
    }
    return out;
  }

  static void put32(byte[] b, int at, int v) {
    b[at] = (byte) v;
    b[at + 1] = (byte) (v >> 8);
    b[at + 2] = (byte) (v >> 16);
    b[at + 3] = (byte) (v >> 24);
  }
}
