package org.leversc.fiji.bench;

import java.io.BufferedOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Random;

/** A /loadfig body as the Python client sends it: channels packed four to an lbin part. */
final class LoadfigBody {

  static final String BOUNDARY = "bench0123456789abcdef";
  static final String CONTENT_TYPE = "multipart/form-data; boundary=" + BOUNDARY;

  private LoadfigBody() {}

  /** Writes the body of a side×side×depth image of random channels to a file, in pieces. */
  static void write(Path file, int side, int depth, int channels) throws IOException {
    try (OutputStream out = new BufferedOutputStream(Files.newOutputStream(file), 1 << 20)) {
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
      byte[] plane = new byte[side * side];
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
        for (int k = 0; k < depth * n; k++) {
          rnd.nextBytes(plane);
          out.write(plane);
        }
        write(out, "\r\n");
      }
      write(out, "--" + BOUNDARY + "--\r\n");
    }
  }

  private static void write(OutputStream out, String s) throws IOException {
    out.write(s.getBytes(StandardCharsets.ISO_8859_1));
  }
}
