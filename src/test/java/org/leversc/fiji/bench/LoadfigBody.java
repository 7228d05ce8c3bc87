package org.leversc.fiji.bench;

import java.io.ByteArrayOutputStream;
import java.nio.charset.StandardCharsets;
import java.util.Random;

/** A /loadfig body as the Python client sends it: channels packed four to an lbin part. */
final class LoadfigBody {

  static final String BOUNDARY = "bench0123456789abcdef";
  static final String CONTENT_TYPE = "multipart/form-data; boundary=" + BOUNDARY;

  private LoadfigBody() {}

  static byte[] build(int side, int depth, int channels) {
    ByteArrayOutputStream out = new ByteArrayOutputStream();
    String header =
        String.format(
            "{\"Dimensions\": [%d, %d, %d], \"NumberOfChannels\": %d}",
            side, side, depth, channels);
    write(
        out,
        "--"
            + BOUNDARY
            + "\r\nContent-Disposition: form-data; name=\"header\"\r\n"
            + "Content-Type: application/json\r\n\r\n"
            + header
            + "\r\n");
    Random rnd = new Random(1);
    for (int first = 0; first < channels; first += 4) {
      int n = Math.min(4, channels - first);
      write(
          out,
          "--"
              + BOUNDARY
              + "\r\nContent-Disposition: form-data; name=\"lbins\";"
              + " filename=\"lbin\"\r\nContent-Type: application/octet-stream\r\n\r\n");
      int[] head = {n, side, side, depth};
      for (int h : head) {
        out.write(h >> 8);
        out.write(h);
      }
      byte[] data = new byte[side * side * depth * n];
      rnd.nextBytes(data);
      out.writeBytes(data);
      write(out, "\r\n");
    }
    write(out, "--" + BOUNDARY + "--\r\n");
    return out.toByteArray();
  }

  private static void write(ByteArrayOutputStream out, String s) {
    out.writeBytes(s.getBytes(StandardCharsets.ISO_8859_1));
  }
}
