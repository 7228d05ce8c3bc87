package org.leversc.fiji.http;

import java.io.ByteArrayOutputStream;
import java.nio.charset.StandardCharsets;
import java.util.List;

/** Builds multipart/form-data bodies as the LEVERSC Python client does. */
public final class Multipart {

  static final String BOUNDARY = "7c1f00d5e2b84d6b9a0c3e1f2a4b5c6d";
  public static final String CONTENT_TYPE = "multipart/form-data; boundary=" + BOUNDARY;

  private final ByteArrayOutputStream out = new ByteArrayOutputStream();

  Multipart part(String name, String filename, String type, byte[] data) {
    write("--" + BOUNDARY + "\r\n");
    write(
        "Content-Disposition: form-data; name=\""
            + name
            + "\""
            + (filename != null ? "; filename=\"" + filename + "\"" : "")
            + "\r\n");
    write("Content-Type: " + type + "\r\n\r\n");
    out.writeBytes(data);
    write("\r\n");
    return this;
  }

  Multipart header(String json) {
    return part("header", null, "application/json", json.getBytes(StandardCharsets.UTF_8));
  }

  Multipart lbin(int index, byte[] data) {
    return part("lbins", "lbin" + index, "application/octet-stream", data);
  }

  byte[] close() {
    write("--" + BOUNDARY + "--\r\n");
    return out.toByteArray();
  }

  private void write(String s) {
    out.writeBytes(s.getBytes(StandardCharsets.ISO_8859_1));
  }

  /** An lbin part: 8-byte big-endian header, channels interleaved fastest. */
  static byte[] lbin(int[] dims, List<byte[]> channels) {
    int n = channels.size();
    int voxels = dims[0] * dims[1] * dims[2];
    byte[] b = new byte[8 + voxels * n];
    int[] head = {n, dims[0], dims[1], dims[2]};
    for (int i = 0; i < 4; i++) {
      b[2 * i] = (byte) (head[i] >> 8);
      b[2 * i + 1] = (byte) head[i];
    }
    for (int v = 0; v < voxels; v++) {
      for (int c = 0; c < n; c++) {
        b[8 + v * n + c] = channels.get(c)[v];
      }
    }
    return b;
  }

  /** A whole /loadfig body for channels packed four to a part. */
  public static byte[] loadfig(int[] dims, List<byte[]> channels, double[] voxelSize) {
    int[] packs = new int[(channels.size() + 3) / 4];
    for (int p = 0; p < packs.length; p++) {
      packs[p] = Math.min(4, channels.size() - 4 * p);
    }
    return loadfig(dims, channels, voxelSize, packs);
  }

  /** A whole /loadfig body with the channels split into parts of the given sizes. */
  static byte[] loadfig(int[] dims, List<byte[]> channels, double[] voxelSize, int... packs) {
    StringBuilder names = new StringBuilder();
    for (int c = 0; c < channels.size(); c++) {
      names.append(c > 0 ? ", " : "").append("\"ch").append(c).append("\"");
    }
    String header =
        String.format(
            java.util.Locale.ROOT,
            "{\"Dimensions\": [%d, %d, %d], \"NumberOfChannels\": %d, \"ChannelNames\": [%s],"
                + " \"PixelPhysicalSize\": [%s, %s, %s], \"PixelFormat\": \"uint8\"}",
            dims[0],
            dims[1],
            dims[2],
            channels.size(),
            names,
            voxelSize[0],
            voxelSize[1],
            voxelSize[2]);
    Multipart m = new Multipart().header(header);
    int first = 0;
    for (int p = 0; p < packs.length; p++) {
      m.lbin(p, lbin(dims, channels.subList(first, first + packs[p])));
      first += packs[p];
    }
    return m.close();
  }
}
