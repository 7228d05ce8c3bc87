package org.leversc.fiji.http;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Random;
import org.junit.jupiter.api.Test;
import org.leversc.fiji.Heap;
import org.leversc.fiji.volume.Volume;

/** A 16-bit upload costs its bytes once: the arrays it arrives in are the ones the volume keeps. */
class UploadMemoryTest {

  @Test
  void aSixteenBitUploadHoldsAtMostATenthMoreThanItsBytes() throws Exception {
    int[] dims = {256, 256, 256};
    int channels = 2;
    int voxels = dims[0] * dims[1] * dims[2];
    long bytes = 2L * voxels * channels;
    byte[] part = new byte[8 + (int) bytes];
    int[] head = {channels, dims[0], dims[1], dims[2]};
    for (int i = 0; i < 4; i++) {
      part[2 * i] = (byte) (head[i] >> 8);
      part[2 * i + 1] = (byte) head[i];
    }
    Random r = new Random(1);
    for (int i = 8; i < part.length; i += 2) {
      int v = 100 + r.nextInt(3000);
      part[i] = (byte) v;
      part[i + 1] = (byte) (v >> 8);
    }
    String header =
        "{\"Dimensions\": [256, 256, 256], \"NumberOfChannels\": 2, \"PixelFormat\": \"uint16\"}";
    byte[] body = new Multipart().header(header).lbin(0, part).close();
    part = null;
    try (ServerFixture f = new ServerFixture()) {
      long before = Heap.usedAfterCollection();
      RawHttp.Response resp = RawHttp.post(f.port, "/loadfig", Multipart.CONTENT_TYPE, body);
      assertEquals(200, resp.status(), resp.text());
      long grown = Heap.usedAfterCollection() - before;
      Volume v = f.figure.volume();
      assertEquals(16, v.bitDepth());
      assertTrue(
          grown <= 1.1 * bytes,
          String.format(
              "heap grew by %.1f MiB for %.1f MiB of data", grown / 1048576.0, bytes / 1048576.0));
      System.out.printf(
          "16-bit upload of %.0f MiB: heap grew by %.1f MiB (%.3f×)%n",
          bytes / 1048576.0, grown / 1048576.0, grown / (double) bytes);
    }
    assertTrue(body.length > bytes);
  }
}
