package org.leversc.fiji.http;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import java.io.IOException;
import java.util.Random;
import org.junit.jupiter.api.Test;
import org.leversc.fiji.params.ChannelParams;
import org.leversc.fiji.volume.Volume;

/**
 * SPEC §6: uint16 lbin parts, {@code NumberOfFrames}, {@code POST /loadfig?time=t} and {@code
 * ValueRange}, on a real server.
 */
class TimeLapseUploadTest {

  static final int[] DIMS = {6, 5, 4};
  static final int VOXELS = 6 * 5 * 4;

  /** Values [t][c][voxel]: uint16 in lo…hi. */
  static int[][][] values(int frames, int channels, int lo, int hi, long seed) {
    Random r = new Random(seed);
    int[][][] v = new int[frames][channels][VOXELS];
    for (int t = 0; t < frames; t++) {
      for (int c = 0; c < channels; c++) {
        for (int i = 0; i < VOXELS; i++) {
          v[t][c][i] = lo + r.nextInt(hi - lo + 1);
        }
      }
    }
    return v;
  }

  /** One uint16 lbin part of channels [c0, c0+n) of one time point. */
  static byte[] lbin16(int[][] channels, int c0, int n, int[] dims) {
    int voxels = dims[0] * dims[1] * dims[2];
    byte[] b = new byte[8 + 2 * voxels * n];
    int[] head = {n, dims[0], dims[1], dims[2]};
    for (int i = 0; i < 4; i++) {
      b[2 * i] = (byte) (head[i] >> 8);
      b[2 * i + 1] = (byte) head[i];
    }
    for (int v = 0; v < voxels; v++) {
      for (int k = 0; k < n; k++) {
        int x = channels[c0 + k][v];
        int at = 8 + 2 * (k + n * v);
        b[at] = (byte) x; // little-endian
        b[at + 1] = (byte) (x >> 8);
      }
    }
    return b;
  }

  static String header(int channels, int frames, String extra) {
    StringBuilder names = new StringBuilder();
    for (int c = 0; c < channels; c++) {
      names.append(c > 0 ? ", " : "").append("\"ch").append(c).append('"');
    }
    return String.format(
        "{\"Dimensions\": [6, 5, 4], \"NumberOfChannels\": %d, \"ChannelNames\": [%s],"
            + " \"PixelPhysicalSize\": [1, 1, 2], \"PixelFormat\": \"uint16\","
            + " \"NumberOfFrames\": %d%s}",
        channels, names, frames, extra);
  }

  /** A body of all time points, each split into parts of at most {@code per} channels. */
  static byte[] body(String header, int[][][] v, int per) {
    Multipart m = new Multipart().header(header);
    int k = 0;
    for (int[][] point : v) {
      for (int c0 = 0; c0 < point.length; c0 += per) {
        m.lbin(k++, lbin16(point, c0, Math.min(per, point.length - c0), DIMS));
      }
    }
    return m.close();
  }

  static java.util.Map<String, String> chunkedHeaders() {
    java.util.Map<String, String> h = new java.util.LinkedHashMap<>();
    h.put("Content-Type", Multipart.CONTENT_TYPE);
    h.put("Transfer-Encoding", "chunked");
    h.put("Content-Length", null); // none: the body is chunked
    return h;
  }

  /** A body in one chunk and the last, as Transfer-Encoding: chunked sends it. */
  static byte[] chunk(byte[] body) {
    java.io.ByteArrayOutputStream out = new java.io.ByteArrayOutputStream();
    out.writeBytes((Integer.toHexString(body.length) + "\r\n").getBytes());
    out.writeBytes(body);
    out.writeBytes("\r\n0\r\n\r\n".getBytes());
    return out.toByteArray();
  }

  static void assertRaw(Volume vol, int t, int[][] want) {
    for (int c = 0; c < want.length; c++) {
      for (int i = 0; i < VOXELS; i++) {
        int x = i % 6;
        int y = (i / 6) % 5;
        int z = i / 30;
        assertEquals(want[c][i], vol.sourceValue(t, c, x, y, z), "t " + t + " c " + c + " @" + i);
      }
    }
  }

  @Test
  void aFourDimensionalUint16UploadKeepsEveryRawValue() throws IOException {
    int[][][] v = values(3, 5, 100, 40000, 1);
    v[1][2][7] = 65535; // a hot pixel
    try (ServerFixture f = new ServerFixture()) {
      for (int per : new int[] {4, 3, 1}) {
        RawHttp.Response r =
            RawHttp.post(
                f.port, "/loadfig", Multipart.CONTENT_TYPE, body(header(5, 3, ""), v, per));
        assertEquals(200, r.status(), r.text());
        JsonNode info = ServerFixture.json(r);
        assertEquals(3, info.get("NumberOfFrames").asInt());
        assertEquals(16, info.get("StoredBits").asInt());
        assertTrue(info.get("ExactValues").get(2).asBoolean());
        Volume vol = f.figure.volume();
        assertEquals(16, vol.bitDepth());
        for (int t = 0; t < 3; t++) {
          assertRaw(vol, t, v[t]);
        }
      }
      // /pick at time 2 reports the raw values of that time point.
      RawHttp.postJson(f.port, "/viewParams", "{\"time\": 2, \"zoom\": 0.3}");
      JsonNode p = ServerFixture.json(RawHttp.get(f.port, "/pick?x=32&y=24"));
      assertEquals(2, p.get("time").asInt());
      JsonNode vox = p.get("voxel");
      int i = vox.get(0).asInt() + 6 * (vox.get(1).asInt() + 5 * vox.get(2).asInt());
      for (int c = 0; c < 5; c++) {
        assertEquals(v[2][c][i], p.get("raw").get(c).asInt(), "channel " + c);
        assertTrue(p.get("raw").get(c).isIntegralNumber(), "integers read back as integers");
      }
    }
  }

  @Test
  void timeStepsAndReplacingOnePointKeepTheOthers() throws IOException {
    int[][][] v = values(3, 2, 1000, 2000, 2);
    try (ServerFixture f = new ServerFixture()) {
      assertEquals(
          200,
          RawHttp.post(f.port, "/loadfig", Multipart.CONTENT_TYPE, body(header(2, 3, ""), v, 4))
              .status());
      Volume before = f.figure.volume();
      // Levels over raw 1200…1800 of channel 0.
      double min = before.channelInfo().get(0).min();
      double max = before.channelInfo().get(0).max();
      f.figure
          .model()
          .update(
              s ->
                  s.withChannel(
                      0,
                      s.render()
                          .get(0)
                          .withLevels(
                              (1200 - min) / (max - min), 0.5, (1800 - min) / (max - min))));
      // Time point 1 replaced by wider data: min and max widen.
      int[][][] one = values(1, 2, 10, 30000, 3);
      RawHttp.Response r =
          RawHttp.post(
              f.port, "/loadfig?time=1", Multipart.CONTENT_TYPE, body(header(2, 3, ""), one, 4));
      assertEquals(200, r.status(), r.text());
      Volume after = f.figure.volume();
      assertEquals(3, after.frames());
      assertRaw(after, 0, v[0]);
      assertRaw(after, 1, one[0]);
      assertRaw(after, 2, v[2]);
      assertSame(before.groupShorts(0, 0), before.groupShorts(0, 0));
      double nmin = after.channelInfo().get(0).min();
      double nmax = after.channelInfo().get(0).max();
      assertTrue(nmin < min && nmax > max, "range widened");
      ChannelParams now = f.figure.state().render().get(0);
      assertEquals(1200, nmin + now.dark() * (nmax - nmin), 1e-6, "dark keeps its raw value");
      assertEquals(1800, nmin + now.bright() * (nmax - nmin), 1e-6, "bright keeps its raw value");
      // Stepping time renders each point.
      for (int t = 0; t < 3; t++) {
        RawHttp.postJson(f.port, "/viewParams", "{\"time\": " + t + "}");
        assertEquals(200, RawHttp.get(f.port, "/screenCap").status());
      }
      // A point that disagrees is refused, naming what, and nothing changes.
      String wrong = header(2, 3, "").replace("[6, 5, 4]", "[6, 5, 3]");
      Multipart m = new Multipart().header(wrong);
      m.lbin(0, lbin16(one[0], 0, 2, new int[] {6, 5, 3}));
      RawHttp.Response bad =
          RawHttp.post(f.port, "/loadfig?time=2", Multipart.CONTENT_TYPE, m.close());
      assertEquals(400, bad.status());
      assertTrue(bad.text().contains("6×5×4, this one's 6×5×3"), bad.text());
      assertSame(after, f.figure.volume());
      RawHttp.Response late =
          RawHttp.post(
              f.port, "/loadfig?time=3", Multipart.CONTENT_TYPE, body(header(2, 3, ""), one, 4));
      assertEquals(400, late.status());
      assertTrue(late.text().contains("outside the header's NumberOfFrames 3"), late.text());
      RawHttp.Response frames =
          RawHttp.post(
              f.port, "/loadfig?time=1", Multipart.CONTENT_TYPE, body(header(2, 4, ""), one, 4));
      assertEquals(400, frames.status());
      assertTrue(frames.text().contains("3 time points"), frames.text());
      assertSame(after, f.figure.volume());
    }
  }

  @Test
  void aTimeLapseStreamedOnePointAtATime() throws IOException {
    int[][][] v = values(4, 3, 0, 65535, 4);
    try (ServerFixture f = new ServerFixture()) {
      String h = header(3, 4, ", \"ValueRange\": [[0, 65535], [0, 65535], [0, 65535]]");
      for (int t = 0; t < 4; t++) {
        int[][][] point = {v[t]};
        RawHttp.Response r =
            RawHttp.post(f.port, "/loadfig?time=" + t, Multipart.CONTENT_TYPE, body(h, point, 4));
        assertEquals(200, r.status(), r.text());
      }
      Volume vol = f.figure.volume();
      assertEquals(4, vol.frames());
      for (int t = 0; t < 4; t++) {
        assertRaw(vol, t, v[t]);
      }
      assertEquals(0, vol.channelInfo().get(1).min());
      assertEquals(65535, vol.channelInfo().get(1).max());
    }
  }

  @Test
  void valueRangeClampsAndIsChecked() throws IOException {
    int[][][] v = values(1, 1, 0, 5000, 5);
    try (ServerFixture f = new ServerFixture()) {
      RawHttp.Response r =
          RawHttp.post(
              f.port,
              "/loadfig",
              Multipart.CONTENT_TYPE,
              body(header(1, 1, ", \"ValueRange\": [[1000, 3000]]"), v, 4));
      assertEquals(200, r.status(), r.text());
      Volume vol = f.figure.volume();
      int[][] clamped = new int[1][VOXELS];
      for (int i = 0; i < VOXELS; i++) {
        clamped[0][i] = Math.max(1000, Math.min(3000, v[0][0][i]));
      }
      assertRaw(vol, 0, clamped);
      for (String range :
          new String[] {"[[3000, 1000]]", "[[0, 70000]]", "[1, 2]", "[[1, 2], [3, 4]]"}) {
        RawHttp.Response bad =
            RawHttp.post(
                f.port,
                "/loadfig",
                Multipart.CONTENT_TYPE,
                body(header(1, 1, ", \"ValueRange\": " + range), v, 4));
        assertEquals(400, bad.status(), range);
        assertTrue(bad.text().contains("ValueRange"), bad.text());
      }
      assertSame(vol, f.figure.volume());
    }
  }

  @Test
  void uint16PartsOfTheWrongSizeAreRefusedWithAMessage() throws IOException {
    int[][][] v = values(2, 2, 0, 100, 6);
    try (ServerFixture f = new ServerFixture()) {
      byte[] good = lbin16(v[0], 0, 2, DIMS);
      // Sent as if uint8: half the bytes.
      byte[] half = java.util.Arrays.copyOf(good, 8 + VOXELS * 2);
      String msg =
          RawHttp.post(
                  f.port,
                  "/loadfig",
                  Multipart.CONTENT_TYPE,
                  new Multipart().header(header(2, 1, "")).lbin(0, half).close())
              .text();
      assertTrue(msg.contains("240 data bytes, 480 expected") && msg.contains("uint16"), msg);
      byte[] odd = java.util.Arrays.copyOf(good, good.length + 1);
      msg =
          RawHttp.post(
                  f.port,
                  "/loadfig",
                  Multipart.CONTENT_TYPE,
                  new Multipart().header(header(2, 1, "")).lbin(0, odd).close())
              .text();
      assertTrue(msg.contains("1 bytes more"), msg);
      // Two time points declared, one sent.
      msg =
          RawHttp.post(
                  f.port,
                  "/loadfig",
                  Multipart.CONTENT_TYPE,
                  new Multipart().header(header(2, 2, "")).lbin(0, good).close())
              .text();
      assertTrue(msg.contains("6×5×4×2 × 2 time points × 2 bytes (uint16) = 960 image bytes"), msg);
      // The same without a length to check first (chunked): the parts are counted.
      RawHttp.Response chunked =
          RawHttp.request(
              f.port,
              "POST",
              "/loadfig",
              chunkedHeaders(),
              chunk(new Multipart().header(header(2, 2, "")).lbin(0, good).close()));
      assertTrue(
          chunked.text().contains("× 2 time points = 4 channel volumes, the lbins parts carry 2"),
          chunked.text());
      // A part that straddles two time points.
      byte[] three = lbin16(new int[][] {v[0][0], v[0][1], v[1][0]}, 0, 3, DIMS);
      msg =
          RawHttp.post(
                  f.port,
                  "/loadfig",
                  Multipart.CONTENT_TYPE,
                  new Multipart()
                      .header(header(2, 2, ""))
                      .lbin(0, lbin16(v[0], 0, 1, DIMS))
                      .lbin(1, three)
                      .close())
              .text();
      assertTrue(msg.contains("brings channels 2…4 of time point 0"), msg);
      msg =
          RawHttp.post(
                  f.port,
                  "/loadfig",
                  Multipart.CONTENT_TYPE,
                  new Multipart()
                      .header(header(2, 1, "").replace("uint16", "int16"))
                      .lbin(0, good)
                      .close())
              .text();
      assertTrue(msg.contains("PixelFormat must be \\\"uint8\\\" or \\\"uint16\\\""), msg);
      assertEquals(null, f.figure.volume(), "nothing was shown");
    }
  }
}
