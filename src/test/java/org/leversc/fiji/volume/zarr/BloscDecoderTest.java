package org.leversc.fiji.volume.zarr;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.util.Random;
import org.junit.jupiter.api.Test;
import org.leversc.fiji.volume.zarr.BloscTestEncoder.Compressor;

/** The Blosc1 chunk decoder: layouts c-blosc writes, BloscLZ streams, and damaged chunks. */
class BloscDecoderTest {

  private static byte[] data(int n) {
    byte[] raw = new byte[n];
    for (int i = 0; i < n; i++) {
      raw[i] = (byte) ((i * 31) ^ (i >> 7));
    }
    return raw;
  }

  @Test
  void everyTypesizeShuffleAndBlockLayoutRoundTrips() throws IOException {
    Random r = new Random(3);
    for (int typesize : new int[] {1, 2, 3, 4, 8, 16, 17}) {
      for (int shuffle = 0; shuffle <= 2; shuffle++) {
        for (Compressor c : Compressor.values()) {
          for (int n : new int[] {1, 100, 1000, 4096, 10007}) {
            int blocksize = Math.max(typesize, (1 + r.nextInt(4096)) / typesize * typesize);
            byte[] raw = data(n);
            for (boolean dontSplit : new boolean[] {false, true}) {
              byte[] chunk =
                  BloscTestEncoder.encode(raw, typesize, shuffle, c, blocksize, false, dontSplit);
              assertArrayEquals(
                  raw,
                  BloscDecoder.decode(chunk),
                  typesize + "/" + shuffle + "/" + c + "/" + n + "/" + blocksize);
            }
            assertArrayEquals(
                raw,
                BloscDecoder.decode(
                    BloscTestEncoder.encode(raw, typesize, shuffle, c, blocksize, true, false)),
                "memcpyed");
          }
        }
      }
    }
  }

  @Test
  void aBloscLzStreamWithLiteralsShortLongAndFarMatchesDecodes() throws IOException {
    // Expected output: "abcdefgh", then "abcdefgh" again x3 via a match, a run of 300 'z', then
    // 9000
    // bytes of noise and a match 9000 back (the 16-bit distance form).
    ByteArrayOutputStream want = new ByteArrayOutputStream();
    ByteArrayOutputStream s = new ByteArrayOutputStream();
    byte[] abc = "abcdefgh".getBytes();
    s.write(abc.length - 1);
    s.writeBytes(abc);
    want.writeBytes(abc);
    // Match length 24 at distance 8: len−2 = 22 ≥ 7 → ctrl top bits 7, extension 22−7 = 15... the
    // length is (7 − 1) + ext + 3 = 24 → ext = 15; distance 8 = ofs + 1 → ofs 7.
    s.write((7 << 5) | 0);
    s.write(15);
    s.write(7);
    for (int k = 0; k < 3; k++) {
      want.writeBytes(abc);
    }
    // A literal 'z' then a match of 299 at distance 1 (a run): (7−1) + ext + 3 = 299 → ext 290
    // = 255 + 35.
    s.write(0);
    s.write('z');
    s.write((7 << 5) | 0);
    s.write(255);
    s.write(35);
    s.write(0);
    want.writeBytes("z".repeat(300).getBytes());
    // 9000 bytes of noise as literal runs of 32.
    byte[] noise = new byte[9000];
    new Random(1).nextBytes(noise);
    for (int i = 0; i < noise.length; i += 32) {
      int len = Math.min(32, noise.length - i);
      s.write(len - 1);
      s.write(noise, i, len);
    }
    want.writeBytes(noise);
    // A short match (len 5: ctrl top bits 3) at distance 9000 + 8191... use distance 9001 in the
    // far form: ofs = 31<<8 | 255, then 16 bits = 9001 − 1 − 8191 = 809.
    s.write((3 << 5) | 31);
    s.write(255);
    s.write(809 >> 8);
    s.write(809 & 0xFF);
    byte[] so = want.toByteArray();
    int from = so.length - 9001;
    for (int k = 0; k < 5; k++) {
      want.write(so[from + k]);
    }
    // Streams end with a literal.
    s.write(0);
    s.write('!');
    want.write('!');
    byte[] expected = want.toByteArray();
    byte[] stream = s.toByteArray();
    byte[] out = new byte[expected.length];
    int n = BloscLz.decompress(stream, 0, stream.length, out, 0, out.length);
    assertArrayEquals(expected, java.util.Arrays.copyOf(out, n));
  }

  @Test
  void damagedChunksAreIoErrorsSayingWhat() {
    byte[] raw = data(5000);
    byte[] good = BloscTestEncoder.encode(raw, 2, 1, Compressor.LZ4, 2048, false, false);
    assertMessage(java.util.Arrays.copyOf(good, 10), "shorter than the 16-byte header");
    assertMessage(java.util.Arrays.copyOf(good, good.length - 5), "encoded bytes");
    byte[] future = good.clone();
    future[2] |= 0x08;
    assertMessage(future, "reserved flag");
    byte[] snappy = good.clone();
    snappy[2] = (byte) ((snappy[2] & 0x1F) | (2 << 5));
    assertMessage(snappy, "snappy");
    byte[] badStart = good.clone();
    BloscTestEncoder.put32(badStart, 16, good.length + 100);
    assertMessage(badStart, "starts outside");
    // The first stream's length (right after the three block offsets) made too long.
    byte[] badLength = good.clone();
    BloscTestEncoder.put32(badLength, 28, good.length);
    assertMessage(badLength, "runs past the end");
    // An LZ4 stream cut short inside: it cannot decode to its size (Blosc has no checksum, so
    // damage that still decodes to the right size goes unnoticed, as in c-blosc).
    byte[] lz4 = BloscTestEncoder.encode(new byte[4096], 2, 1, Compressor.LZ4, 4096, false, true);
    int len = BloscDecoder.int32(lz4, 20);
    assertTrue(len < 4096, "zeros compress");
    BloscTestEncoder.put32(lz4, 20, len - 3);
    assertMessage(lz4, "lz4");
  }

  private static void assertMessage(byte[] chunk, String part) {
    IOException e = assertThrows(IOException.class, () -> BloscDecoder.decode(chunk));
    assertTrue(e.getMessage().contains(part), e.getMessage());
  }
}
