package org.leversc.fiji.http;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;

class MultipartReaderTest {

  /** Serves a body in chunks of random size, as a socket does. */
  private static InputStream chunked(byte[] body, Random r, int largest) {
    return new ByteArrayInputStream(body) {
      @Override
      public synchronized int read(byte[] b, int off, int len) {
        return super.read(b, off, Math.min(len, 1 + r.nextInt(largest)));
      }
    };
  }

  /** Random data with pieces of the delimiter (up to all but its last byte) planted in it. */
  private static byte[] data(Random r, int length) {
    byte[] d = new byte[length];
    r.nextBytes(d);
    byte[] delimiter = ("\r\n--" + Multipart.BOUNDARY).getBytes(StandardCharsets.ISO_8859_1);
    for (int k = 0; k < length / 5000 + 2 && length > delimiter.length; k++) {
      int piece = 1 + r.nextInt(delimiter.length - 1);
      // Often right at the end, where a read may stop inside a would-be delimiter.
      int at = k == 0 ? length - piece : r.nextInt(length - piece);
      System.arraycopy(delimiter, 0, d, at, piece);
    }
    // A piece followed by the right random byte would be a real delimiter: break any such.
    for (int i = 0; i + delimiter.length <= length; i++) {
      if (Arrays.equals(d, i, i + delimiter.length, delimiter, 0, delimiter.length)) {
        d[i + delimiter.length - 1] ^= 1;
      }
    }
    return d;
  }

  @Test
  void everyPartReadsBackExactlyWhateverTheReadsAndChunksAre() throws Exception {
    Random r = new Random(3);
    for (int round = 0; round < 60; round++) {
      List<byte[]> parts = new ArrayList<>();
      Multipart m = new Multipart();
      int count = 1 + r.nextInt(4);
      for (int p = 0; p < count; p++) {
        int length = r.nextInt(4) == 0 ? r.nextInt(100) : r.nextInt(400_000);
        byte[] d = data(r, length);
        parts.add(d);
        m.lbin(p, d);
      }
      byte[] body = m.close();
      int largest = r.nextBoolean() ? 7 : 200_000;
      MultipartReader reader = new MultipartReader(chunked(body, r, largest), Multipart.BOUNDARY);
      for (int p = 0; p < count; p++) {
        MultipartReader.Part part = reader.next();
        byte[] want = parts.get(p);
        ByteArrayOutputStream got = new ByteArrayOutputStream();
        InputStream in = part.body();
        // Mix large bulk reads (which bypass the buffer), small ones and single bytes.
        while (true) {
          int how = r.nextInt(3);
          if (how == 0) {
            byte[] b = new byte[r.nextInt(2) == 0 ? want.length + 10 : 1 + r.nextInt(300_000)];
            int n = in.readNBytes(b, 0, b.length);
            got.write(b, 0, n);
            if (n < b.length) {
              break;
            }
          } else if (how == 1) {
            byte[] b = new byte[1 + r.nextInt(1000)];
            int n = in.read(b, 0, b.length);
            if (n < 0) {
              break;
            }
            got.write(b, 0, n);
          } else {
            int c = in.read();
            if (c < 0) {
              break;
            }
            got.write(c);
          }
        }
        assertArrayEquals(want, got.toByteArray(), "round " + round + ", part " + p);
        assertEquals(-1, in.read());
      }
      assertNull(reader.next(), "round " + round);
    }
  }

  @Test
  void aDeclaredLengthIsReadWholeAndWherePartsDisagreeTheyEndAsAStrictReaderEndsThem()
      throws Exception {
    Random r = new Random(5);
    for (int round = 0; round < 80; round++) {
      int actual = r.nextInt(3) == 0 ? r.nextInt(200) : r.nextInt(300_000);
      byte[] d = data(r, actual);
      byte[] next = data(r, 1 + r.nextInt(1000));
      byte[] body = new Multipart().lbin(0, d).lbin(1, next).close();
      // Declared as it is, or off by a little or a lot either way.
      int[] offs = {0, 1, -1, 3, -3, 40, -40, 70_000, -70_000};
      int declared = Math.max(0, actual + offs[r.nextInt(offs.length)]);
      MultipartReader reader =
          new MultipartReader(chunked(body, r, r.nextBoolean() ? 9 : 100_000), Multipart.BOUNDARY);
      MultipartReader.PartStream in = reader.next().body();
      byte[] got = new byte[declared];
      int n = in.readDeclared(got, 0, declared);
      String what = "round " + round + ": " + actual + " bytes declared as " + declared;
      assertEquals(Math.min(actual, declared), n, what);
      assertArrayEquals(
          Arrays.copyOf(d, n), Arrays.copyOf(got, n), what + ": the part's own bytes");
      if (declared <= actual) {
        // The rest of the part, then the next part, read as usual.
        assertArrayEquals(Arrays.copyOfRange(d, declared, actual), in.readAllBytes(), what);
        assertArrayEquals(next, reader.next().body().readAllBytes(), what + ": next part");
        assertNull(reader.next(), what);
      } else {
        assertEquals(-1, in.read(), what + ": the short part has ended");
      }
    }
  }

  @Test
  void aBodyCutOffInsideALargePartIsRefused() throws Exception {
    byte[] d = data(new Random(8), 300_000);
    byte[] body = new Multipart().lbin(0, d).close();
    byte[] cut = Arrays.copyOf(body, body.length - 1000);
    MultipartReader reader =
        new MultipartReader(chunked(cut, new Random(1), 100_000), Multipart.BOUNDARY);
    InputStream in = reader.next().body();
    HttpError e =
        assertThrows(HttpError.class, () -> in.readNBytes(new byte[d.length], 0, d.length));
    assertEquals(400, e.status());
  }
}
