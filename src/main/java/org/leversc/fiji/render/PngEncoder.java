package org.leversc.fiji.render;

import java.io.ByteArrayOutputStream;
import java.nio.charset.StandardCharsets;
import java.util.stream.IntStream;
import java.util.zip.Adler32;
import java.util.zip.CRC32;
import java.util.zip.Deflater;

/**
 * PNG encoding of frames tuned for scripted captures: 8-bit RGB, every row with the "Sub" filter
 * (renders are mostly flat background and smooth shading, which it turns into runs of zeros), and
 * the fastest deflate level. Bands of rows are compressed in parallel as independent raw deflate
 * streams, each but the last ended by a sync flush on a byte boundary, then joined into one zlib
 * stream. Several times faster than ImageIO's writer (which tries five filters a row and compresses
 * harder) on one core, for files about as small on rendered frames.
 */
public final class PngEncoder {

  private static final byte[] SIGNATURE = {(byte) 0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};

  /** Fewest rows a band gets: below this, splitting costs more than it saves. */
  private static final int MIN_BAND_ROWS = 64;

  /** Adler-32's modulus. */
  private static final int ADLER_BASE = 65521;

  private PngEncoder() {}

  /** One band's compressed rows and the Adler-32 of its filtered bytes. */
  private record Band(byte[] deflated, int length, long adler, long filteredBytes) {}

  /** The frame as a complete PNG file. */
  public static byte[] encode(Frame f) {
    int cores = Runtime.getRuntime().availableProcessors();
    return encode(f, Math.max(1, Math.min(cores, f.height() / MIN_BAND_ROWS)));
  }

  /** As {@link #encode(Frame)}, compressed in {@code bands} bands (1…height). */
  static byte[] encode(Frame f, int bands) {
    int w = f.width();
    int h = f.height();
    if (bands < 1 || bands > h) {
      throw new IllegalArgumentException("bands must be 1…" + h + ", got " + bands);
    }
    Band[] parts = new Band[bands];
    IntStream.range(0, bands)
        .parallel()
        .forEach(
            b ->
                parts[b] =
                    deflateRows(
                        f.rgb(),
                        w,
                        (int) ((long) h * b / bands),
                        (int) ((long) h * (b + 1) / bands),
                        b == bands - 1));
    ByteArrayOutputStream idat = new ByteArrayOutputStream();
    idat.write(0x78); // zlib header: deflate, 32 KiB window,
    idat.write(0x01); // fastest compression, no dictionary (0x7801 is a multiple of 31)
    long adler = 1;
    for (Band band : parts) {
      idat.write(band.deflated, 0, band.length);
      adler = adlerConcat(adler, band.adler, band.filteredBytes);
    }
    byte[] sum = new byte[4];
    putInt(sum, 0, (int) adler);
    idat.writeBytes(sum);
    ByteArrayOutputStream png = new ByteArrayOutputStream(idat.size() + 64);
    png.writeBytes(SIGNATURE);
    byte[] ihdr = new byte[13];
    putInt(ihdr, 0, w);
    putInt(ihdr, 4, h);
    ihdr[8] = 8; // bits per sample
    ihdr[9] = 2; // RGB
    // compression 0, filter method 0, no interlace
    chunk(png, "IHDR", ihdr, ihdr.length);
    chunk(png, "IDAT", idat.toByteArray(), idat.size());
    chunk(png, "IEND", new byte[0], 0);
    return png.toByteArray();
  }

  /** Filters and compresses rows [y0, y1) as raw deflate; only the last band finishes. */
  private static Band deflateRows(int[] px, int w, int y0, int y1, boolean last) {
    // One filtered row at a time: filter byte 1 ("Sub"), then each byte minus the byte 3 before.
    byte[] row = new byte[1 + 3 * w];
    row[0] = 1;
    Deflater deflater = new Deflater(Deflater.BEST_SPEED, true);
    Adler32 adler = new Adler32();
    ByteArrayOutputStream out = new ByteArrayOutputStream(w * (y1 - y0) / 2 + 1024);
    byte[] buf = new byte[1 << 16];
    try {
      for (int y = y0; y < y1; y++) {
        int prev = 0;
        for (int x = 0, i = y * w, o = 1; x < w; x++, i++, o += 3) {
          int p = px[i];
          row[o] = (byte) ((p >> 16) - (prev >> 16));
          row[o + 1] = (byte) ((p >> 8) - (prev >> 8));
          row[o + 2] = (byte) (p - prev);
          prev = p;
        }
        adler.update(row);
        deflater.setInput(row);
        while (!deflater.needsInput()) {
          out.write(buf, 0, deflater.deflate(buf));
        }
      }
      if (last) {
        deflater.finish();
        while (!deflater.finished()) {
          out.write(buf, 0, deflater.deflate(buf));
        }
      } else {
        int n;
        do {
          n = deflater.deflate(buf, 0, buf.length, Deflater.SYNC_FLUSH);
          out.write(buf, 0, n);
        } while (n == buf.length);
      }
    } finally {
      deflater.end();
    }
    return new Band(out.toByteArray(), out.size(), adler.getValue(), (long) (y1 - y0) * row.length);
  }

  /**
   * The Adler-32 of A followed by B from theirs and B's length: with a = 1 + Σ bytes and b = Σ of
   * the running a's, B's running a's are each larger by a(A) − 1 when it follows A.
   */
  static long adlerConcat(long adlerA, long adlerB, long lengthB) {
    long aA = adlerA & 0xffff;
    long bA = adlerA >>> 16;
    long aB = adlerB & 0xffff;
    long bB = adlerB >>> 16;
    long a = Math.floorMod(aA + aB - 1, ADLER_BASE);
    long b = Math.floorMod(bA + bB + (lengthB % ADLER_BASE) * (aA - 1 + ADLER_BASE), ADLER_BASE);
    return b << 16 | a;
  }

  private static void chunk(ByteArrayOutputStream png, String type, byte[] data, int length) {
    byte[] head = new byte[8];
    putInt(head, 0, length);
    byte[] t = type.getBytes(StandardCharsets.US_ASCII);
    System.arraycopy(t, 0, head, 4, 4);
    png.write(head, 0, 8);
    png.write(data, 0, length);
    CRC32 crc = new CRC32();
    crc.update(t);
    crc.update(data, 0, length);
    byte[] tail = new byte[4];
    putInt(tail, 0, (int) crc.getValue());
    png.write(tail, 0, 4);
  }

  private static void putInt(byte[] b, int off, int v) {
    b[off] = (byte) (v >>> 24);
    b[off + 1] = (byte) (v >>> 16);
    b[off + 2] = (byte) (v >>> 8);
    b[off + 3] = (byte) v;
  }
}
