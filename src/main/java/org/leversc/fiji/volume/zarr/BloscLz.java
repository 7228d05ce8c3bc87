package org.leversc.fiji.volume.zarr;

import java.io.IOException;

/**
 * The decoder of BloscLZ, Blosc's own LZ77 codec (compressor code 0, numcodecs' {@code
 * cname="blosclz"}). A stream is a sequence of instructions, each starting with a control byte:
 * below 32 it is a literal run of {@code ctrl + 1} bytes that follow; otherwise a match of length
 * {@code (ctrl >> 5) + 2} (where {@code ctrl >> 5 == 7}, extension bytes follow, added while they
 * are 255), then a distance byte: distance {@code ((ctrl & 31) << 8) + byte + 1} back from the
 * output position, or, where that is {@code (31 << 8) + 255 + 1}, two more bytes (big-endian) plus
 * 8191 give it (the distance is that plus one). The first control byte's top three bits are a
 * marker and ignored. A match as the very last instruction is not copied (the encoder always ends
 * with a literal).
 */
final class BloscLz {

  private static final int MAX_DISTANCE = 8191;

  private BloscLz() {}

  /**
   * Decodes {@code length} bytes at {@code offset} into {@code out[at…at+maxout)}.
   *
   * @return the number of bytes written
   * @throws IOException where the stream is damaged
   */
  static int decompress(byte[] in, int offset, int length, byte[] out, int at, int maxout)
      throws IOException {
    if (length <= 0) {
      throw new IOException("blosclz: empty stream");
    }
    int ip = offset;
    int ipLimit = offset + length;
    int op = at;
    int opLimit = at + maxout;
    int ctrl = in[ip++] & 31;
    while (true) {
      if (ctrl >= 32) {
        int len = (ctrl >>> 5) - 1;
        int ofs = (ctrl & 31) << 8;
        if (len == 6) {
          int code;
          do {
            if (ipLimit - ip < 2) {
              throw new IOException("blosclz: truncated match length");
            }
            code = in[ip++] & 0xFF;
            len += code;
          } while (code == 255);
        } else if (ipLimit - ip < 2) {
          throw new IOException("blosclz: truncated match");
        }
        int code = in[ip++] & 0xFF;
        len += 3;
        ofs += code;
        if (code == 255 && ofs == (31 << 8) + 255) {
          if (ipLimit - ip < 2) {
            throw new IOException("blosclz: truncated long distance");
          }
          ofs = (in[ip++] & 0xFF) << 8;
          ofs += in[ip++] & 0xFF;
          ofs += MAX_DISTANCE;
        }
        if (len > opLimit - op) {
          throw new IOException("blosclz: match runs past the output");
        }
        if (ofs >= op - at) {
          throw new IOException("blosclz: match distance before the output's start");
        }
        if (ip >= ipLimit) {
          break;
        }
        ctrl = in[ip++] & 0xFF;
        int ref = op - ofs - 1;
        for (int k = 0; k < len; k++) {
          out[op++] = out[ref++];
        }
      } else {
        int run = ctrl + 1;
        if (run > opLimit - op) {
          throw new IOException("blosclz: literal runs past the output");
        }
        if (run > ipLimit - ip) {
          throw new IOException("blosclz: truncated literal");
        }
        System.arraycopy(in, ip, out, op, run);
        op += run;
        ip += run;
        if (ip >= ipLimit) {
          break;
        }
        ctrl = in[ip++] & 0xFF;
      }
    }
    return op - at;
  }
}
