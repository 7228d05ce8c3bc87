package org.leversc.fiji.http;

import com.fasterxml.jackson.databind.JsonNode;
import java.io.IOException;
import java.io.InputStream;
import java.util.ArrayList;
import java.util.List;
import org.leversc.fiji.params.ParamsJson;
import org.leversc.fiji.volume.RawUint8Source;
import org.leversc.fiji.volume.Volume;
import org.leversc.fiji.volume.VolumeLoader;

/**
 * Decodes a {@code POST /loadfig} body (SPEC §6): a JSON {@code header} part, then {@code lbins}
 * parts, each an 8-byte header of four big-endian uint16 (channels in the part, X, Y, Z) and
 * X·Y·Z·channels bytes with the part's channels interleaved fastest. {@link Volume} keeps channels
 * in that layout, four to a group, so a part that holds exactly one group (as the LEVERSC clients
 * send them) is read from the request straight into the array the volume keeps, the length its
 * header declares, and the multipart delimiter is checked where the part should end; other splits
 * are spread into the groups voxel by voxel. Every disagreement is an {@link HttpError} 400 that
 * names it.
 */
final class LoadfigRequest {

  /** Largest side accepted (SPEC §2). */
  static final int MAX_DIMENSION = 65535;

  private LoadfigRequest() {}

  /**
   * @param body the request body
   * @param contentType the request's Content-Type, with the boundary
   * @param contentLength the request's Content-Length, or −1 where unknown
   * @param maxImageBytes the most voxel bytes accepted
   */
  static RawUint8Source read(
      InputStream body, String contentType, long contentLength, long maxImageBytes)
      throws IOException {
    String boundary = MultipartReader.boundaryOf(contentType);
    if (boundary == null) {
      throw HttpError.badRequest(
          "/loadfig needs Content-Type multipart/form-data with a boundary, got " + contentType);
    }
    MultipartReader reader = new MultipartReader(body, boundary);
    MultipartReader.Part first = reader.next();
    if (first == null || !"header".equals(first.name())) {
      throw HttpError.badRequest(
          "the first part must be \"header\" (JSON), got "
              + (first == null ? "no parts" : "\"" + first.name() + "\""));
    }
    Header h = parseHeader(first.body().readNBytes(1 << 20), maxImageBytes);
    long needed = (long) h.dims[0] * h.dims[1] * h.dims[2] * h.channels;
    if (contentLength >= 0 && needed > contentLength) {
      throw HttpError.badRequest(
          String.format(
              "header describes %d×%d×%d×%d = %d image bytes, the request has only %d",
              h.dims[0], h.dims[1], h.dims[2], h.channels, needed, contentLength));
    }
    List<byte[]> groups = new ArrayList<>();
    int voxels = h.dims[0] * h.dims[1] * h.dims[2];
    for (int g = 0; g < Volume.groupsOf(h.channels); g++) {
      groups.add(new byte[voxels * Volume.channelsInGroup(h.channels, g)]);
    }
    int filled = 0;
    int partIndex = 0;
    MultipartReader.Part part;
    while ((part = reader.next()) != null) {
      if (!"lbins".equals(part.name())) {
        continue; // other fields are ignored, as unknown JSON fields are
      }
      partIndex++;
      filled += readLbin(part.body(), partIndex, h, groups, filled);
    }
    if (partIndex == 0) {
      throw HttpError.badRequest("no \"lbins\" part: the image data is missing");
    }
    if (filled != h.channels) {
      throw HttpError.badRequest(
          "header says NumberOfChannels " + h.channels + ", the lbins parts carry " + filled);
    }
    return RawUint8Source.ofGroups(h.dims, h.voxelSize, h.names, groups);
  }

  private record Header(int[] dims, int channels, List<String> names, double[] voxelSize) {}

  private static Header parseHeader(byte[] json, long maxImageBytes) {
    JsonNode n;
    try {
      n = ParamsJson.parse(json);
    } catch (IllegalArgumentException e) {
      throw HttpError.badRequest("header is " + e.getMessage());
    }
    if (n == null || !n.isObject()) {
      throw HttpError.badRequest("header must be a JSON object");
    }
    JsonNode d = n.get("Dimensions");
    if (d == null || !d.isArray() || d.size() != 3) {
      throw HttpError.badRequest("header.Dimensions must be [X, Y, Z]");
    }
    int[] dims = new int[3];
    for (int a = 0; a < 3; a++) {
      JsonNode v = d.get(a);
      if (!v.isNumber() || v.asDouble() != Math.rint(v.asDouble())) {
        throw HttpError.badRequest("header.Dimensions[" + a + "] must be an integer, got " + v);
      }
      double x = v.asDouble();
      if (x < 1 || x > MAX_DIMENSION) {
        throw HttpError.badRequest(
            "header.Dimensions[" + a + "] must be 1…" + MAX_DIMENSION + ", got " + v);
      }
      dims[a] = (int) x;
    }
    JsonNode nc = n.get("NumberOfChannels");
    if (nc == null || !nc.isNumber() || nc.asDouble() != Math.rint(nc.asDouble())) {
      throw HttpError.badRequest("header.NumberOfChannels must be an integer, got " + nc);
    }
    if (nc.asDouble() < 1 || nc.asDouble() > 256) {
      throw HttpError.badRequest("header.NumberOfChannels must be 1…256, got " + nc);
    }
    int channels = nc.asInt();
    long voxels = (long) dims[0] * dims[1] * dims[2];
    long bytes = voxels * channels;
    if (bytes > maxImageBytes) {
      throw new HttpError(
          413,
          String.format(
              "image of %d×%d×%d×%d bytes exceeds the upload limit of %d bytes",
              dims[0], dims[1], dims[2], channels, maxImageBytes));
    }
    // A group of up to four channels is one Java array.
    long groupBytes = voxels * Volume.channelsInGroup(channels, 0);
    if (groupBytes > Integer.MAX_VALUE - 64) {
      throw new HttpError(
          413,
          String.format(
              "image of %d×%d×%d voxels is too large to hold in one array per %d channels"
                  + " (at most %d bytes); send it downsampled",
              dims[0], dims[1], dims[2], Volume.GROUP, Integer.MAX_VALUE - 64));
    }
    List<String> names = new ArrayList<>();
    JsonNode cn = n.get("ChannelNames");
    if (cn != null && !cn.isNull()) {
      if (!cn.isArray()) {
        throw HttpError.badRequest("header.ChannelNames must be a list of strings");
      }
      if (cn.size() != channels) {
        throw HttpError.badRequest(
            "header.ChannelNames has " + cn.size() + " names for " + channels + " channels");
      }
      cn.forEach(x -> names.add(x.asText()));
    } else {
      for (int c = 0; c < channels; c++) {
        names.add("Channel " + (c + 1));
      }
    }
    double[] size = {1, 1, 1};
    JsonNode ps = n.get("PixelPhysicalSize");
    if (ps != null && !ps.isNull()) {
      if (!ps.isArray() || ps.size() != 3) {
        throw HttpError.badRequest("header.PixelPhysicalSize must be [sx, sy, sz]");
      }
      for (int a = 0; a < 3; a++) {
        JsonNode v = ps.get(a);
        if (!v.isNumber() || !(v.asDouble() > 0) || Double.isInfinite(v.asDouble())) {
          throw HttpError.badRequest(
              "header.PixelPhysicalSize[" + a + "] must be a number > 0, got " + v);
        }
        size[a] = v.asDouble();
      }
      try {
        VolumeLoader.checkVoxelSize(size); // before any voxel array is allocated
      } catch (IllegalArgumentException e) {
        throw HttpError.badRequest("header." + e.getMessage());
      }
    }
    JsonNode pf = n.get("PixelFormat");
    if (pf != null && !pf.isNull() && !"uint8".equals(pf.asText())) {
      throw HttpError.badRequest("header.PixelFormat must be \"uint8\", got " + pf);
    }
    return new Header(dims, channels, names, size);
  }

  /**
   * Reads one lbins part into the group arrays from channel {@code first}; returns its channels.
   */
  private static int readLbin(
      MultipartReader.PartStream in, int partIndex, Header h, List<byte[]> groups, int first)
      throws IOException {
    String part = "lbins part " + partIndex;
    byte[] head = in.readNBytes(8);
    if (head.length < 8) {
      throw HttpError.badRequest(part + " has " + head.length + " bytes, less than its header");
    }
    int n = u16(head, 0);
    int[] dims = {u16(head, 2), u16(head, 4), u16(head, 6)};
    if (n < 1 || n > 4) {
      throw HttpError.badRequest(part + " says it holds " + n + " channels; 1…4 are allowed");
    }
    for (int a = 0; a < 3; a++) {
      if (dims[a] != h.dims[a]) {
        throw HttpError.badRequest(
            String.format(
                "%s is %d×%d×%d, the header's Dimensions are %d×%d×%d",
                part, dims[0], dims[1], dims[2], h.dims[0], h.dims[1], h.dims[2]));
      }
    }
    if (first + n > h.channels) {
      throw HttpError.badRequest(
          part
              + " brings channels "
              + (first + 1)
              + "…"
              + (first + n)
              + ", the header's NumberOfChannels is "
              + h.channels);
    }
    int voxels = dims[0] * dims[1] * dims[2];
    int expected = voxels * n;
    int g = first / Volume.GROUP;
    boolean wholeGroup = first % Volume.GROUP == 0 && n == Volume.channelsInGroup(h.channels, g);
    int done;
    if (wholeGroup) {
      done = in.readDeclared(groups.get(g), 0, expected);
    } else {
      byte[] chunk = new byte[3 << 16]; // a multiple of 1, 2, 3 and 4
      done = 0;
      while (done < expected) {
        int want = Math.min(chunk.length, expected - done);
        int got = in.readNBytes(chunk, 0, want);
        spread(chunk, got - got % n, n, first, h.channels, groups, done / n);
        done += got;
        if (got < want) {
          break;
        }
      }
    }
    if (done < expected) {
      throw HttpError.badRequest(
          String.format(
              "%s has %d data bytes, %d expected (%d channels of %d×%d×%d)",
              part, done, expected, n, dims[0], dims[1], dims[2]));
    }
    if (in.read() >= 0) {
      long extra = 1;
      byte[] sink = new byte[8192];
      int r;
      while ((r = in.read(sink)) > 0) {
        extra += r;
      }
      throw HttpError.badRequest(
          part
              + " has "
              + extra
              + " bytes more than its "
              + n
              + " channels of "
              + dims[0]
              + "×"
              + dims[1]
              + "×"
              + dims[2]
              + " need");
    }
    return n;
  }

  /**
   * Spreads {@code bytes} bytes of whole voxels, {@code n} channels from {@code first} interleaved,
   * into their groups from voxel {@code voxel} on.
   */
  private static void spread(
      byte[] chunk, int bytes, int n, int first, int channels, List<byte[]> groups, int voxel) {
    for (int k = 0; k < n; k++) {
      int c = first + k;
      int g = c / Volume.GROUP;
      int stride = Volume.channelsInGroup(channels, g);
      byte[] dst = groups.get(g);
      for (int i = k, j = c % Volume.GROUP + stride * voxel; i < bytes; i += n, j += stride) {
        dst[j] = chunk[i];
      }
    }
  }

  private static int u16(byte[] b, int off) {
    return (b[off] & 0xff) << 8 | (b[off + 1] & 0xff);
  }
}
