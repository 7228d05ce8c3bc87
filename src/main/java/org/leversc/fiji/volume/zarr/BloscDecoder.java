package org.leversc.fiji.volume.zarr;

import java.io.IOException;
import net.jpountz.lz4.LZ4Exception;
import net.jpountz.lz4.LZ4Factory;
import net.jpountz.lz4.LZ4SafeDecompressor;

/**
 * Decodes one Blosc1 chunk, the format numcodecs' {@code blosc} compressor writes. No library on
 * Maven Central decodes it in Java, so this is written from the c-blosc chunk format:
 *
 * <ul>
 *   <li>A 16-byte little-endian header: version (2 for c-blosc 1.x), the compressor's own format
 *       version, flags, typesize, nbytes (decoded size), blocksize, cbytes (encoded size, header
 *       included). Flags: bit 0 byte shuffle, bit 1 memcpyed, bit 2 bit shuffle, bit 3 reserved
 *       (must be 0), bit 4 "blocks not split", bits 5–7 the compressor: 0 blosclz, 1 lz4 or lz4hc,
 *       2 snappy, 3 zlib, 4 zstd.
 *   <li>Memcpyed: the nbytes raw bytes follow the header, nothing else (no filter applied).
 *   <li>Otherwise {@code ceil(nbytes / blocksize)} 32-bit offsets (from the chunk's start), one per
 *       block; the last block holds the {@code nbytes % blocksize} leftover when that is not 0.
 *   <li>A block is {@code typesize} streams of {@code blocksize / typesize} bytes each ("split")
 *       when bit 4 is clear, typesize ≤ 16, {@code blocksize / typesize ≥ 128} and it is not the
 *       leftover block; else one stream. Each stream is a 32-bit compressed length and that many
 *       bytes; a length equal to the stream's decoded size means the bytes are stored raw.
 *   <li>Then the block is unshuffled: byte shuffle (typesize > 1) stores byte j of every element
 *       together; bit shuffle (c-blosc 1.x) stores bit b of byte j of every element together, where
 *       the block's element count is a multiple of 8 (else the block is stored as it is), the bytes
 *       past the last whole element left in place.
 * </ul>
 *
 * Everything read is bounds-checked: a damaged chunk gives an IOException saying what is wrong.
 */
public final class BloscDecoder {

  static final int HEADER = 16;
  static final int MAX_SPLITS = 16;
  static final int MIN_BUFFERSIZE = 128;
  static final int MAX_TYPESIZE = 255;

  static final int DOSHUFFLE = 0x1;
  static final int MEMCPYED = 0x2;
  static final int DOBITSHUFFLE = 0x4;
  static final int RESERVED = 0x8;
  static final int DONT_SPLIT = 0x10;

  static final int BLOSCLZ = 0;
  static final int LZ4 = 1;
  static final int SNAPPY = 2;
  static final int ZLIB = 3;
  static final int ZSTD = 4;

  private static final LZ4SafeDecompressor LZ4_DECOMPRESSOR =
      LZ4Factory.safeInstance().safeDecompressor();

  private BloscDecoder() {}

  /**
   * Decodes a Blosc1 chunk.
   *
   * @return the nbytes decoded bytes
   * @throws IOException where the chunk is truncated, inconsistent, uses a compressor not supported
   *     (snappy) or a stream does not decode to its size
   */
  public static byte[] decode(byte[] src) throws IOException {
    return decode(src, -1);
  }

  /**
   * Decodes a Blosc1 chunk that must hold {@code expected} bytes (checked before anything is
   * allocated; −1: any size).
   *
   * @throws IOException as {@link #decode(byte[])}, and where the header's size is not {@code
   *     expected}
   */
  public static byte[] decode(byte[] src, int expected) throws IOException {
    if (src.length < HEADER) {
      throw new IOException("blosc: " + src.length + " bytes, shorter than the 16-byte header");
    }
    int version = src[0] & 0xFF;
    int flags = src[2] & 0xFF;
    int typesize = src[3] & 0xFF;
    int nbytes = int32(src, 4);
    int blocksize = int32(src, 8);
    int cbytes = int32(src, 12);
    if (version < 1 || version > 5) {
      throw new IOException("blosc: header version " + version + " is not a Blosc1 chunk");
    }
    if ((flags & RESERVED) != 0) {
      throw new IOException("blosc: reserved flag bit 3 is set (flags 0x" + hex(flags) + ")");
    }
    if (nbytes < 0 || cbytes < HEADER || cbytes > src.length) {
      throw new IOException(
          "blosc: header says "
              + cbytes
              + " encoded bytes for "
              + nbytes
              + " decoded, but the chunk holds "
              + src.length);
    }
    if (expected >= 0 && nbytes != expected) {
      throw new IOException("blosc: header says " + nbytes + " bytes, the chunk holds " + expected);
    }
    byte[] out = new byte[nbytes];
    if (nbytes == 0) {
      return out;
    }
    if ((flags & MEMCPYED) != 0) {
      if (cbytes != nbytes + HEADER) {
        throw new IOException("blosc: memcpyed chunk of " + nbytes + " bytes has cbytes " + cbytes);
      }
      System.arraycopy(src, HEADER, out, 0, nbytes);
      return out;
    }
    if (typesize < 1 || blocksize <= 0 || blocksize > nbytes) {
      throw new IOException("blosc: typesize " + typesize + ", blocksize " + blocksize);
    }
    int compressor = flags >>> 5;
    if (compressor == SNAPPY) {
      throw new IOException("blosc: the snappy compressor is not supported");
    }
    if (compressor > ZSTD) {
      throw new IOException("blosc: unknown compressor code " + compressor);
    }
    int nblocks = nbytes / blocksize;
    int leftover = nbytes % blocksize;
    if (leftover > 0) {
      nblocks++;
    }
    if ((long) HEADER + 4L * nblocks > cbytes) {
      throw new IOException("blosc: " + nblocks + " block offsets do not fit in " + cbytes);
    }
    byte[] tmp = new byte[blocksize];
    byte[] tmp2 = new byte[blocksize];
    for (int b = 0; b < nblocks; b++) {
      boolean leftoverBlock = b == nblocks - 1 && leftover > 0;
      int bsize = leftoverBlock ? leftover : blocksize;
      int start = int32(src, HEADER + 4 * b);
      decodeBlock(
          src,
          cbytes,
          start,
          b,
          bsize,
          leftoverBlock,
          flags,
          typesize,
          compressor,
          version,
          out,
          b * blocksize,
          tmp,
          tmp2);
    }
    return out;
  }

  private static void decodeBlock(
      byte[] src,
      int cbytes,
      int start,
      int block,
      int bsize,
      boolean leftoverBlock,
      int flags,
      int typesize,
      int compressor,
      int version,
      byte[] out,
      int outOffset,
      byte[] tmp,
      byte[] tmp2)
      throws IOException {
    boolean byteShuffle = (flags & DOSHUFFLE) != 0 && typesize > 1;
    boolean bitShuffle = !byteShuffle && (flags & DOBITSHUFFLE) != 0 && bsize >= typesize;
    boolean split =
        (flags & DONT_SPLIT) == 0
            && typesize <= MAX_SPLITS
            && bsize / typesize >= MIN_BUFFERSIZE
            && !leftoverBlock;
    int nsplits = split ? typesize : 1;
    int neblock = bsize / nsplits;
    byte[] dest = byteShuffle || bitShuffle ? tmp : out;
    int destOffset = byteShuffle || bitShuffle ? 0 : outOffset;
    int pos = start;
    for (int j = 0; j < nsplits; j++) {
      if (pos < HEADER || pos > cbytes - 4) {
        throw new IOException("blosc: block " + block + " stream " + j + " starts outside");
      }
      int len = int32(src, pos);
      pos += 4;
      if (len < 0 || len > cbytes - pos) {
        throw new IOException(
            "blosc: block " + block + " stream " + j + " length " + len + " runs past the end");
      }
      int at = destOffset + j * neblock;
      if (len == neblock) {
        System.arraycopy(src, pos, dest, at, neblock);
      } else {
        decompress(compressor, src, pos, len, dest, at, neblock, block, j);
      }
      pos += len;
    }
    // Bytes past nsplits * neblock (bsize not a multiple of typesize when split) cannot occur:
    // split blocks hold a whole number of elements.
    if (byteShuffle) {
      unshuffle(typesize, bsize, tmp, out, outOffset);
    } else if (bitShuffle) {
      bitUnshuffle(typesize, bsize, tmp, out, outOffset, tmp2, version);
    }
  }

  private static void decompress(
      int compressor,
      byte[] src,
      int offset,
      int length,
      byte[] dest,
      int at,
      int size,
      int block,
      int stream)
      throws IOException {
    int n;
    try {
      switch (compressor) {
        case LZ4:
          n = LZ4_DECOMPRESSOR.decompress(src, offset, length, dest, at, size);
          break;
        case ZLIB:
          {
            byte[] raw =
                ChunkCodec.inflate(
                    java.util.Arrays.copyOfRange(src, offset, offset + length), size, false);
            System.arraycopy(raw, 0, dest, at, size);
            n = size;
            break;
          }
        case ZSTD:
          {
            byte[] raw = ChunkCodec.ZstdFrames.decompress(src, offset, length, size);
            System.arraycopy(raw, 0, dest, at, size);
            n = size;
            break;
          }
        default:
          n = BloscLz.decompress(src, offset, length, dest, at, size);
          break;
      }
    } catch (LZ4Exception e) {
      throw new IOException(
          "blosc: block " + block + " stream " + stream + ": lz4: " + e.getMessage(), e);
    } catch (IOException e) {
      throw new IOException(
          "blosc: block " + block + " stream " + stream + ": " + e.getMessage(), e);
    }
    if (n != size) {
      throw new IOException(
          "blosc: block "
              + block
              + " stream "
              + stream
              + " decodes to "
              + n
              + " bytes, expected "
              + size);
    }
  }

  /** Byte unshuffle: byte j of element i is at {@code src[j·n + i]}, n = elements. */
  static void unshuffle(int typesize, int size, byte[] src, byte[] out, int outOffset) {
    int n = size / typesize;
    for (int j = 0; j < typesize; j++) {
      int from = j * n;
      for (int i = 0; i < n; i++) {
        out[outOffset + i * typesize + j] = src[from + i];
      }
    }
    int tail = n * typesize;
    System.arraycopy(src, tail, out, outOffset + tail, size - tail);
  }

  /**
   * Bit unshuffle: bit b of byte j of element i is bit {@code (8j + b)·n + i} of the block (bits
   * counted from each byte's least significant one), n = elements. c-blosc 1.x chunks (version 2)
   * store a block whose element count is not a multiple of 8 unshuffled; later versions shuffle the
   * largest multiple of 8 elements and leave the rest in place.
   */
  static void bitUnshuffle(
      int typesize, int size, byte[] src, byte[] out, int outOffset, byte[] scratch, int version) {
    int n = size / typesize;
    if (n % 8 != 0) {
      if (version <= 2) {
        System.arraycopy(src, 0, out, outOffset, size);
        return;
      }
      n -= n % 8;
    }
    java.util.Arrays.fill(scratch, 0, n * typesize, (byte) 0);
    int rowBytes = n / 8;
    for (int j = 0; j < typesize; j++) {
      for (int b = 0; b < 8; b++) {
        int row = (8 * j + b) * rowBytes;
        int mask = 1 << b;
        for (int i8 = 0; i8 < rowBytes; i8++) {
          int bits = src[row + i8] & 0xFF;
          if (bits == 0) {
            continue;
          }
          int base = i8 * 8 * typesize + j;
          for (int k = 0; k < 8; k++) {
            if ((bits & (1 << k)) != 0) {
              scratch[base + k * typesize] |= (byte) mask;
            }
          }
        }
      }
    }
    int whole = n * typesize;
    System.arraycopy(scratch, 0, out, outOffset, whole);
    System.arraycopy(src, whole, out, outOffset + whole, size - whole);
  }

  static int int32(byte[] b, int at) {
    return (b[at] & 0xFF)
        | (b[at + 1] & 0xFF) << 8
        | (b[at + 2] & 0xFF) << 16
        | (b[at + 3] & 0xFF) << 24;
  }

  private static String hex(int v) {
    return Integer.toHexString(v);
  }
}
