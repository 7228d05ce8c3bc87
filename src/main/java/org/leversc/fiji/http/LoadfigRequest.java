package org.leversc.fiji.http;

import com.fasterxml.jackson.databind.JsonNode;
import java.io.IOException;
import java.io.InputStream;
import java.util.ArrayList;
import java.util.List;
import org.leversc.fiji.math.LengthUnit;
import org.leversc.fiji.params.ParamsJson;
import org.leversc.fiji.volume.ChannelLayout;
import org.leversc.fiji.volume.UploadSource;
import org.leversc.fiji.volume.Volume;
import org.leversc.fiji.volume.VolumeLoader;

/**
 * Decodes a {@code POST /loadfig} body (SPEC §6): a JSON {@code header} part, then {@code lbins}
 * parts, each an 8-byte header of four big-endian uint16 (channels in the part, X, Y, Z) and
 * X·Y·Z·channels values (uint8, or uint16 little-endian) with the part's channels interleaved
 * fastest, time point after time point. {@link Volume} keeps channels in that layout, four to a
 * group, so a uint8 part that holds exactly one group (as the LEVERSC clients send them) is read
 * from the request straight into the array the volume keeps, the length its header declares, and
 * the multipart delimiter is checked where the part should end; other parts are spread into the
 * groups as they arrive. Every disagreement is an {@link HttpError} 400 that names it.
 *
 * <p>Memory is committed as data arrives (SPEC §6): a large part's arrays are allocated only once
 * {@link #STAGE_BYTES} (or half the part, if less) have arrived (until then they wait in small
 * slabs), and everything allocated is reserved from the server's {@link UploadBudget} first, so a
 * stalled upload holds what it sent until it has sent that much, and all unfinished uploads
 * together never more than the budget.
 */
final class LoadfigRequest {

  /** Largest side accepted (SPEC §2). */
  static final int MAX_DIMENSION = 65535;

  /** Parts up to this size are allocated at once: their staging would cost more than it saves. */
  static final int DIRECT_BYTES = 16 << 20;

  /**
   * Bytes of a large part staged before its arrays are committed. Staging more would tie a stalled
   * upload's memory closer to what it sent, but costs a copy and heap: staging half of a 268 MB
   * part peaked at 1.7× its bytes, 32 MiB at 1.2×.
   */
  static final int STAGE_BYTES = 32 << 20;

  private static final int CHUNK = 3 << 16; // a multiple of 1…4 channels of 1 or 2 bytes
  private static final int SLAB = 16 * CHUNK;

  private LoadfigRequest() {}

  /**
   * The decoded upload.
   *
   * @param source the image (one time point where the request replaces one)
   * @param frames the header's NumberOfFrames: of the whole image, also where the parts hold one
   */
  record Upload(UploadSource source, int frames) {}

  /** Reads a whole image, with no budget beyond the JVM's own (tests and tools). */
  static UploadSource read(InputStream body, String contentType, long contentLength, long max)
      throws IOException {
    try (UploadBudget.Lease lease = new UploadBudget(Long.MAX_VALUE).lease()) {
      return read(body, contentType, contentLength, max, lease, false).source();
    }
  }

  /**
   * @param body the request body
   * @param contentType the request's Content-Type, with the boundary
   * @param contentLength the request's Content-Length, or −1 where unknown
   * @param maxImageBytes the most voxel bytes accepted
   * @param lease where the arrays' memory is reserved before they are allocated
   * @param onePoint whether the parts hold one time point ({@code ?time=}) rather than all
   */
  static Upload read(
      InputStream body,
      String contentType,
      long contentLength,
      long maxImageBytes,
      UploadBudget.Lease lease,
      boolean onePoint)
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
    int points = onePoint ? 1 : h.frames;
    long needed = (long) h.dims[0] * h.dims[1] * h.dims[2] * h.channels * points * h.bytes();
    if (contentLength >= 0 && needed > contentLength) {
      throw HttpError.badRequest(
          String.format(
              "header describes %d×%d×%d×%d%s%s = %d image bytes, the request has only %d",
              h.dims[0],
              h.dims[1],
              h.dims[2],
              h.channels,
              points > 1 ? " × " + points + " time points" : "",
              h.bits == 16 ? " × 2 bytes (uint16)" : "",
              needed,
              contentLength));
    }
    Object[][] groups = new Object[points][Volume.groupsOf(h.channels)];
    Parts state = new Parts(h, groups, lease);
    int partIndex = 0;
    MultipartReader.Part part;
    while ((part = reader.next()) != null) {
      if (!"lbins".equals(part.name())) {
        continue; // other fields are ignored, as unknown JSON fields are
      }
      partIndex++;
      state.readLbin(part.body(), partIndex);
    }
    if (partIndex == 0) {
      throw HttpError.badRequest("no \"lbins\" part: the image data is missing");
    }
    if (state.filled != h.channels * points) {
      throw HttpError.badRequest(
          points == 1
              ? "header says NumberOfChannels "
                  + h.channels
                  + ", the lbins parts carry "
                  + state.filled
              : String.format(
                  "header says NumberOfChannels %d × %d time points = %d channel volumes, the"
                      + " lbins parts carry %d",
                  h.channels, points, h.channels * points, state.filled));
    }
    double[][] known = null;
    if (h.bits == 16) {
      known = new double[h.channels][];
      for (int c = 0; c < h.channels; c++) {
        known[c] = new double[] {state.min[c], state.max[c]};
      }
    }
    UploadSource src =
        new UploadSource(
                h.dims, h.voxelSize, h.names, h.bits, groups, known, h.valueRange, h.rawScale)
            .withUnit(h.unit);
    return new Upload(src, h.frames);
  }

  private record Header(
      int[] dims,
      int channels,
      List<String> names,
      double[] voxelSize,
      int bits,
      int frames,
      double[][] valueRange,
      double[][] rawScale,
      String unit) {

    int bytes() {
      return bits / 8;
    }
  }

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
    int bits = 8;
    if (pf != null && !pf.isNull()) {
      if ("uint16".equals(pf.asText()) && pf.isTextual()) {
        bits = 16;
      } else if (!"uint8".equals(pf.asText()) || !pf.isTextual()) {
        throw HttpError.badRequest("header.PixelFormat must be \"uint8\" or \"uint16\", got " + pf);
      }
    }
    int frames = 1;
    JsonNode nf = n.get("NumberOfFrames");
    if (nf != null && !nf.isNull()) {
      if (!nf.isNumber() || nf.asDouble() != Math.rint(nf.asDouble())) {
        throw HttpError.badRequest("header.NumberOfFrames must be an integer, got " + nf);
      }
      if (nf.asDouble() < 1 || nf.asDouble() > MAX_DIMENSION) {
        throw HttpError.badRequest(
            "header.NumberOfFrames must be 1…" + MAX_DIMENSION + ", got " + nf);
      }
      frames = nf.asInt();
    }
    long all = voxels * channels * frames * (bits / 8);
    if (all > maxImageBytes) {
      throw new HttpError(
          413,
          String.format(
              "image of %d×%d×%d×%d × %d time points%s = %d bytes exceeds the upload limit of"
                  + " %d bytes",
              dims[0],
              dims[1],
              dims[2],
              channels,
              frames,
              bits == 16 ? " × 2 bytes (uint16)" : "",
              all,
              maxImageBytes));
    }
    double[][] scale = rawScale(n.get("RawScale"), channels);
    double[][] range = valueRange(n.get("ValueRange"), channels, bits, scale != null);
    String unit = LengthUnit.MICROMETRE;
    JsonNode pu = n.get("PhysicalUnit");
    if (pu != null && !pu.isNull()) {
      if (!pu.isTextual() || pu.asText().isBlank() || pu.asText().length() > 32) {
        throw HttpError.badRequest(
            "header.PhysicalUnit must be a unit name such as \"µm\", \"nm\", \"mm\" or"
                + " \"voxels\", got "
                + abbreviate(pu.toString()));
      }
      unit = LengthUnit.canonical(pu.asText());
    }
    return new Header(dims, channels, names, size, bits, frames, range, scale, unit);
  }

  /**
   * The header's {@code RawScale} (SPEC §6): per channel [offset, step], wire value q meaning
   * {@code offset + step·q}; null where absent.
   */
  private static double[][] rawScale(JsonNode rs, int channels) {
    if (rs == null || rs.isNull()) {
      return null;
    }
    if (!rs.isArray() || rs.size() != channels) {
      throw HttpError.badRequest(
          "header.RawScale must be [[offset, step], …], one pair per channel ("
              + channels
              + "), got "
              + abbreviate(rs.toString()));
    }
    double[][] scale = new double[channels][];
    for (int c = 0; c < channels; c++) {
      JsonNode r = rs.get(c);
      if (!r.isArray()
          || r.size() != 2
          || !r.get(0).isNumber()
          || !r.get(1).isNumber()
          || !Double.isFinite(r.get(0).asDouble())
          || !Double.isFinite(r.get(1).asDouble())
          || !(r.get(1).asDouble() > 0)) {
        throw HttpError.badRequest(
            "header.RawScale["
                + c
                + "] must be [offset, step] with a finite offset and a finite step > 0, got "
                + abbreviate(r.toString()));
      }
      scale[c] = new double[] {r.get(0).asDouble(), r.get(1).asDouble()};
    }
    return scale;
  }

  /**
   * The header's {@code ValueRange}: in wire values (within the format's range) without a raw
   * scale, in the image's own units with one; null where absent.
   */
  private static double[][] valueRange(JsonNode vr, int channels, int bits, boolean scaled) {
    if (vr == null || vr.isNull()) {
      return null;
    }
    if (!vr.isArray() || vr.size() != channels) {
      throw HttpError.badRequest(
          "header.ValueRange must be [[min, max], …], one pair per channel ("
              + channels
              + "), got "
              + abbreviate(vr.toString()));
    }
    double top = bits == 16 ? 65535 : 255;
    double[][] range = new double[channels][];
    for (int c = 0; c < channels; c++) {
      JsonNode r = vr.get(c);
      boolean pair =
          r.isArray()
              && r.size() == 2
              && r.get(0).isNumber()
              && r.get(1).isNumber()
              && Double.isFinite(r.get(0).asDouble())
              && Double.isFinite(r.get(1).asDouble())
              && r.get(0).asDouble() <= r.get(1).asDouble();
      if (scaled && !pair) {
        throw HttpError.badRequest(
            "header.ValueRange["
                + c
                + "] must be [min, max] with finite min ≤ max (in RawScale's units), got "
                + abbreviate(r.toString()));
      }
      if (!scaled && (!pair || r.get(0).asDouble() < 0 || r.get(1).asDouble() > top)) {
        throw HttpError.badRequest(
            "header.ValueRange["
                + c
                + "] must be [min, max] with 0 ≤ min ≤ max ≤ "
                + (int) top
                + " ("
                + (bits == 16 ? "uint16" : "uint8")
                + "), got "
                + abbreviate(r.toString()));
      }
      range[c] = new double[] {r.get(0).asDouble(), r.get(1).asDouble()};
    }
    return range;
  }

  private static String abbreviate(String s) {
    return s.length() > 80 ? s.substring(0, 80) + "…" : s;
  }

  /** The parts read so far: where the next goes, and the arrays they fill. */
  private static final class Parts {
    private final Header h;
    private final Object[][] groups; // [t][g], allocated as their data arrives
    private final UploadBudget.Lease lease;
    private final int[] min;
    private final int[] max;
    int filled; // channel volumes read: time point filled / C, channel filled % C

    Parts(Header h, Object[][] groups, UploadBudget.Lease lease) {
      this.h = h;
      this.groups = groups;
      this.lease = lease;
      min = new int[h.channels];
      max = new int[h.channels];
      java.util.Arrays.fill(min, 65535);
    }

    /** Reads one lbins part into the group arrays. */
    void readLbin(MultipartReader.PartStream in, int partIndex) throws IOException {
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
      int points = groups.length;
      if (filled >= h.channels * points && points > 1) {
        throw HttpError.badRequest(
            part
                + " is more than the header's NumberOfChannels "
                + h.channels
                + (points > 1 ? " × " + points + " time points" : "")
                + " need");
      }
      int t = Math.min(points - 1, filled / h.channels);
      int first = filled - h.channels * t;
      if (first + n > h.channels) {
        throw HttpError.badRequest(
            part
                + " brings channels "
                + (first + 1)
                + "…"
                + (first + n)
                + (points > 1 ? " of time point " + t : "")
                + ", the header's NumberOfChannels is "
                + h.channels);
      }
      int voxels = dims[0] * dims[1] * dims[2];
      long expected = (long) voxels * n * h.bytes();
      int g = ChannelLayout.group(first);
      boolean wholeGroup =
          h.bits == 8
              && ChannelLayout.slot(first) == 0
              && n == new ChannelLayout(h.channels).groupChannels(g);
      long done =
          wholeGroup
              ? readWholeGroup(in, t, g, (int) expected)
              : readSpread(in, t, first, n, expected);
      if (done < expected) {
        throw HttpError.badRequest(
            String.format(
                "%s has %d data bytes, %d expected (%d channels of %d×%d×%d%s)",
                part,
                done,
                expected,
                n,
                dims[0],
                dims[1],
                dims[2],
                h.bits == 16 ? ", 2 bytes each (uint16)" : ""));
      }
      if (in.read() >= 0) {
        long extra = 1;
        byte[] sink = new byte[8192];
        int r;
        while ((r = in.read(sink)) > 0) {
          extra += r;
        }
        throw HttpError.badRequest(
            String.format(
                "%s has %d bytes more than its %d channels of %d×%d×%d%s need",
                part, extra, n, dims[0], dims[1], dims[2], h.bits == 16 ? " (uint16)" : ""));
      }
      filled += n;
    }

    /**
     * A uint8 part that is one whole group, read into the array the volume will keep; from its
     * declared length where it is small, else once its staged bytes have arrived.
     */
    private long readWholeGroup(MultipartReader.PartStream in, int t, int g, int expected)
        throws IOException {
      if (expected <= DIRECT_BYTES) {
        lease.reserve(expected);
        byte[] dst = new byte[expected];
        groups[t][g] = dst;
        return in.readDeclared(dst, 0, expected);
      }
      int half = Math.min(expected / 2, STAGE_BYTES);
      Staging st = new Staging();
      long got = st.fill(in, half);
      if (got < half) {
        st.free();
        return got;
      }
      lease.reserve(expected);
      byte[] dst = new byte[expected];
      st.drainInto((chunk, len, at) -> System.arraycopy(chunk, 0, dst, (int) at, len));
      groups[t][g] = dst;
      return half + in.readDeclared(dst, half, expected - half);
    }

    /**
     * Any other part: read in chunks and spread into the groups of its channels, decoding uint16;
     * the groups are allocated once its staged bytes have arrived (at once for small parts).
     */
    private long readSpread(MultipartReader.PartStream in, int t, int first, int n, long expected)
        throws IOException {
      int voxelBytes = n * h.bytes();
      long commitAt =
          expected <= DIRECT_BYTES
              ? 0
              : Math.min(expected / 2, STAGE_BYTES) / voxelBytes * voxelBytes;
      Staging st = new Staging();
      long staged = st.fill(in, commitAt);
      if (staged < commitAt) {
        st.free();
        return staged;
      }
      allocate(t, first, n);
      Sink sink = (chunk, len, at) -> spread(chunk, len - len % voxelBytes, n, t, first, at);
      st.drainInto(sink);
      long done = staged;
      byte[] chunk = new byte[CHUNK];
      while (done < expected) {
        int want = (int) Math.min(chunk.length, expected - done);
        int got = in.readNBytes(chunk, 0, want);
        sink.accept(chunk, got, done);
        done += got;
        if (got < want) {
          break;
        }
      }
      return done;
    }

    private void allocate(int t, int first, int n) {
      for (int g = ChannelLayout.group(first); g <= ChannelLayout.group(first + n - 1); g++) {
        if (groups[t][g] == null) {
          long len =
              (long) h.dims[0] * h.dims[1] * h.dims[2] * Volume.channelsInGroup(h.channels, g);
          lease.reserve(len * h.bytes());
          groups[t][g] = h.bits == 8 ? new byte[(int) len] : (Object) new short[(int) len];
        }
      }
    }

    /**
     * Spreads {@code bytes} bytes of whole voxels, {@code n} channels from {@code first}
     * interleaved, into their groups of time point t, from the part's byte {@code at} on.
     */
    private void spread(byte[] chunk, int bytes, int n, int t, int first, long at) {
      int voxel = (int) (at / (n * h.bytes()));
      for (int k = 0; k < n; k++) {
        int c = first + k;
        ChannelLayout layout = new ChannelLayout(h.channels);
        int g = ChannelLayout.group(c);
        int stride = layout.stride(c);
        if (h.bits == 8) {
          byte[] dst = (byte[]) groups[t][g];
          for (int i = k, j = layout.index(c, voxel); i < bytes; i += n, j += stride) {
            dst[j] = chunk[i];
          }
        } else {
          short[] dst = (short[]) groups[t][g];
          int lo = min[c];
          int hi = max[c];
          int step = 2 * n;
          for (int i = 2 * k, j = layout.index(c, voxel); i < bytes; i += step, j += stride) {
            int v = (chunk[i] & 0xff) | (chunk[i + 1] & 0xff) << 8; // little-endian
            dst[j] = (short) v;
            if (v < lo) {
              lo = v;
            }
            if (v > hi) {
              hi = v;
            }
          }
          min[c] = lo;
          max[c] = hi;
        }
      }
    }

    /** Part bytes held until the part's arrays are committed, in slabs reserved as they fill. */
    private final class Staging {
      private final List<byte[]> slabs = new ArrayList<>();
      private long bytes;
      private long reserved;

      /** Reads up to {@code len} bytes of the part; returns how many there were. */
      long fill(MultipartReader.PartStream in, long len) throws IOException {
        while (bytes < len) {
          int size = (int) Math.min(SLAB, len - bytes);
          lease.reserve(size);
          reserved += size;
          byte[] slab = new byte[size];
          int got = in.readNBytes(slab, 0, size);
          slabs.add(slab);
          bytes += got;
          if (got < size) {
            break;
          }
        }
        return bytes;
      }

      /** Hands the staged bytes to {@code sink} in order and frees them. */
      void drainInto(Sink sink) {
        long at = 0;
        for (int i = 0; i < slabs.size(); i++) {
          byte[] slab = slabs.get(i);
          int len = (int) Math.min(slab.length, bytes - at);
          sink.accept(slab, len, at);
          at += len;
          slabs.set(i, null);
        }
        free();
      }

      void free() {
        slabs.clear();
        lease.release(reserved);
        reserved = 0;
      }
    }
  }

  /** Takes {@code len} bytes of a part that start at the part's byte {@code at}. */
  @FunctionalInterface
  private interface Sink {
    void accept(byte[] chunk, int len, long at);
  }

  private static int u16(byte[] b, int off) {
    return (b[off] & 0xff) << 8 | (b[off + 1] & 0xff);
  }
}
