package org.leversc.fiji.http;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import java.io.ByteArrayInputStream;
import java.util.Locale;
import org.junit.jupiter.api.Test;
import org.leversc.fiji.math.Vec3;
import org.leversc.fiji.volume.Volume;
import org.leversc.fiji.volume.VolumeLoader;

/**
 * The lbin header's {@code RawScale} and {@code PhysicalUnit} (SPEC §6, §2 "Units"): what a client
 * sends for int16 and float data comes back in the array's own values, in its unit.
 */
class RawScaleUploadTest {

  private static final int[] DIMS = {6, 5, 4};

  /** A one-channel uint16 upload of {@code codes} with extra header fields. */
  private static byte[] body(int[] codes, String extra) {
    String header =
        String.format(
            Locale.ROOT,
            "{\"Dimensions\": [%d, %d, %d], \"NumberOfChannels\": 1, \"ChannelNames\": [\"a\"],"
                + " \"PixelPhysicalSize\": [1, 1, 2], \"PixelFormat\": \"uint16\"%s}",
            DIMS[0],
            DIMS[1],
            DIMS[2],
            extra);
    byte[] lbin = new byte[8 + 2 * codes.length];
    int[] head = {1, DIMS[0], DIMS[1], DIMS[2]};
    for (int i = 0; i < 4; i++) {
      lbin[2 * i] = (byte) (head[i] >> 8);
      lbin[2 * i + 1] = (byte) head[i];
    }
    for (int i = 0; i < codes.length; i++) {
      lbin[8 + 2 * i] = (byte) codes[i];
      lbin[9 + 2 * i] = (byte) (codes[i] >> 8);
    }
    return new Multipart().header(header).lbin(0, lbin).close();
  }

  private static int voxels() {
    return DIMS[0] * DIMS[1] * DIMS[2];
  }

  private static Volume load(byte[] body) throws Exception {
    return VolumeLoader.load(
        LoadfigRequest.read(
            new ByteArrayInputStream(body), Multipart.CONTENT_TYPE, body.length, 1 << 30));
  }

  private static double rawAt(Volume v, int i) {
    int x = i % DIMS[0];
    int y = (i / DIMS[0]) % DIMS[1];
    int z = i / (DIMS[0] * DIMS[1]);
    return v.rawAtSource(0, new Vec3(x, y, z))[0];
  }

  @Test
  void int16SentShiftedReadsBackAsTheArraysValues() throws Exception {
    int[] codes = new int[voxels()];
    double[] want = new double[codes.length];
    for (int i = 0; i < codes.length; i++) {
      want[i] = -100 + 7 * i; // int16 values −100 … 733
      codes[i] = (int) want[i] + 32768;
    }
    Volume v = load(body(codes, ", \"RawScale\": [[-32768, 1]]"));
    assertTrue(v.channelInfo().get(0).exact(), "int16 in a 16-bit range is stored exactly");
    assertEquals(-100, v.channelInfo().get(0).min());
    assertEquals(want[codes.length - 1], v.channelInfo().get(0).max());
    for (int i = 0; i < codes.length; i++) {
      assertEquals(want[i], rawAt(v, i), 0, "voxel " + i);
    }
  }

  @Test
  void floatCodesReadBackWithinOneStep() throws Exception {
    double lo = -2.5;
    double hi = 3.75;
    double step = (hi - lo) / 65535;
    int[] codes = new int[voxels()];
    double[] want = new double[codes.length];
    java.util.Random r = new java.util.Random(3);
    for (int i = 0; i < codes.length; i++) {
      want[i] = i == 0 ? lo : i == 1 ? hi : lo + r.nextDouble() * (hi - lo);
      codes[i] = (int) Math.round((want[i] - lo) / step);
    }
    String extra =
        String.format(
            Locale.ROOT,
            ", \"RawScale\": [[%s, %s]], \"ValueRange\": [[%s, %s]]",
            lo,
            step,
            lo,
            hi);
    Volume v = load(body(codes, extra));
    assertEquals(lo, v.channelInfo().get(0).min(), 1e-12);
    assertEquals(hi, v.channelInfo().get(0).max(), 1e-12);
    for (int i = 0; i < codes.length; i++) {
      assertEquals(want[i], rawAt(v, i), step, "voxel " + i);
    }
  }

  @Test
  void badRawScalesAre400sNamingTheField() {
    int[] codes = new int[voxels()];
    for (String bad :
        new String[] {
          "[[0, 1], [0, 1]]", "[[0]]", "[[0, 0]]", "[[0, -1]]", "[[1e400, 1]]", "[[0, \"1\"]]", "3"
        }) {
      byte[] body = body(codes, ", \"RawScale\": " + bad);
      HttpError e =
          org.junit.jupiter.api.Assertions.assertThrows(HttpError.class, () -> load(body), bad);
      assertEquals(400, e.status(), bad);
      assertTrue(e.getMessage().contains("header.RawScale"), bad + ": " + e.getMessage());
    }
  }

  @Test
  void physicalUnitIsReadInItsCommonSpellingsAndRefusedWhenNotAName() throws Exception {
    int[] codes = new int[voxels()];
    assertEquals("µm", load(body(codes, "")).unit());
    assertEquals("mm", load(body(codes, ", \"PhysicalUnit\": \"millimeter\"")).unit());
    assertEquals("µm", load(body(codes, ", \"PhysicalUnit\": \"um\"")).unit());
    assertEquals("nm", load(body(codes, ", \"PhysicalUnit\": \"nm\"")).unit());
    byte[] bad = body(codes, ", \"PhysicalUnit\": 5");
    HttpError e = org.junit.jupiter.api.Assertions.assertThrows(HttpError.class, () -> load(bad));
    assertTrue(e.getMessage().contains("header.PhysicalUnit"), e.getMessage());
  }

  @Test
  void infoAndPickAnswerInTheImagesUnitsAndValues() throws Exception {
    int[] codes = new int[voxels()];
    for (int i = 0; i < codes.length; i++) {
      codes[i] = 32768 - 100 + 3 * i;
    }
    try (ServerFixture f = new ServerFixture()) {
      RawHttp.Response r =
          RawHttp.post(
              f.port,
              "/loadfig",
              Multipart.CONTENT_TYPE,
              body(codes, ", \"RawScale\": [[-32768, 1]], \"PhysicalUnit\": \"mm\""));
      assertEquals(200, r.status(), r.text());
      JsonNode img = ServerFixture.json(RawHttp.get(f.port, "/info")).get("image");
      assertEquals("mm", img.get("PhysicalUnit").asText());
      assertEquals(-100, img.get("ValueRange").get(0).get(0).asDouble());
      assertEquals(-100 + 3 * (codes.length - 1), img.get("ValueRange").get(0).get(1).asDouble());
      // the centre pixel of the default view meets the plane through the volume's centre
      JsonNode pick = ServerFixture.json(RawHttp.get(f.port, "/pick?x=32&y=24"));
      JsonNode voxel = pick.get("voxel");
      int i =
          voxel.get(0).asInt() + DIMS[0] * (voxel.get(1).asInt() + DIMS[1] * voxel.get(2).asInt());
      assertEquals(-100 + 3 * i, pick.get("raw").get(0).asDouble(), 0, pick.toString());
    }
  }

  @Test
  void aStreamedSeriesWithAnotherValueRangeStartsANewImage() throws Exception {
    int[] codes = new int[voxels()];
    for (int i = 0; i < codes.length; i++) {
      codes[i] = 100 + i;
    }
    try (ServerFixture f = new ServerFixture()) {
      assertEquals(
          200, RawHttp.post(f.port, "/loadfig", Multipart.CONTENT_TYPE, body(codes, "")).status());
      // the same shape and format, streamed as floats over [-1, 1]
      String extra = ", \"RawScale\": [[-1, " + 2.0 / 65535 + "]], \"ValueRange\": [[-1, 1]]";
      RawHttp.Response r =
          RawHttp.post(f.port, "/loadfig?time=0", Multipart.CONTENT_TYPE, body(codes, extra));
      assertEquals(200, r.status(), r.text());
      JsonNode range =
          ServerFixture.json(RawHttp.get(f.port, "/info")).get("image").get("ValueRange");
      assertEquals(-1, range.get(0).get(0).asDouble());
      assertEquals(1, range.get(0).get(1).asDouble(), "not widened by the image before");
    }
  }
}
