package org.leversc.fiji.http;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.io.InputStream;
import java.util.Arrays;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.leversc.fiji.volume.UploadSource;
import org.leversc.fiji.volume.Volume;
import org.leversc.fiji.volume.VolumeLoader;

class LoadfigRequestTest {

  private static final int[] DIMS = {5, 4, 3};
  private static final String HEADER =
      "{\"Dimensions\": [5, 4, 3], \"NumberOfChannels\": 2, \"ChannelNames\": [\"a\", \"b\"],"
          + " \"PixelPhysicalSize\": [1, 1, 1], \"PixelFormat\": \"uint8\"}";

  private static UploadSource read(byte[] body) throws IOException {
    return LoadfigRequest.read(
        new ByteArrayInputStream(body), Multipart.CONTENT_TYPE, body.length, 1 << 30);
  }

  private static String error(byte[] body) {
    HttpError e = assertThrows(HttpError.class, () -> read(body));
    return e.status() + " " + e.getMessage();
  }

  /** Serves a body a few bytes at a time, as a slow network does. */
  private static InputStream trickle(byte[] body) {
    return new ByteArrayInputStream(body) {
      private int call;

      @Override
      public synchronized int read(byte[] b, int off, int len) {
        return super.read(b, off, Math.min(len, 1 + (call++ % 7)));
      }
    };
  }

  @Test
  void decodesInterleavedChannelsEvenWhenTheBodyTrickles() throws Exception {
    List<byte[]> ch = ServerFixture.randomChannels(2, 60, 1);
    byte[] body = Multipart.loadfig(DIMS, ch, new double[] {0.5, 0.5, 2});
    UploadSource src = LoadfigRequest.read(trickle(body), Multipart.CONTENT_TYPE, -1, 1 << 20);
    Volume v = VolumeLoader.load(src);
    assertArrayEquals(ch.get(0), v.channelBytes(0, 0));
    assertArrayEquals(ch.get(1), v.channelBytes(0, 1));
    assertArrayEquals(new double[] {0.5, 0.5, 2}, src.voxelSize());
    assertEquals("ch1", src.channelName(1));
  }

  @Test
  void everyChannelCountDecodesAcrossManyChunks() throws Exception {
    // Larger than the decoder's chunk and buffer, with delimiter prefixes strewn in the data.
    int[] dims = {70, 60, 50};
    int voxels = dims[0] * dims[1] * dims[2];
    byte[] fake = ("\r\n--" + Multipart.BOUNDARY.substring(0, 12)).getBytes();
    for (int n = 1; n <= 7; n++) {
      List<byte[]> ch = ServerFixture.randomChannels(n, voxels, n);
      for (int k = 0; k < 40; k++) {
        byte[] c = ch.get(k % n);
        System.arraycopy(fake, 0, c, (k * 7919) % (voxels - fake.length), fake.length);
      }
      byte[] body = Multipart.loadfig(dims, ch, new double[] {1, 1, 1});
      Volume v = VolumeLoader.load(read(body));
      for (int c = 0; c < n; c++) {
        assertArrayEquals(ch.get(c), v.channelBytes(0, c), n + " channels, channel " + c);
      }
    }
  }

  @Test
  void partsThatSplitTheStoredGroupsDifferentlyDecodeAlike() throws Exception {
    // The volume keeps channels four to a group; parts of other sizes are spread into them.
    int[] dims = {40, 30, 20};
    List<byte[]> ch = ServerFixture.randomChannels(7, 40 * 30 * 20, 11);
    for (int[] packs : new int[][] {{4, 3}, {2, 3, 2}, {1, 1, 1, 1, 1, 1, 1}, {3, 4}, {1, 4, 2}}) {
      byte[] body = Multipart.loadfig(dims, ch, new double[] {1, 1, 1}, packs);
      Volume v = VolumeLoader.load(read(body));
      assertEquals(2, v.groups());
      for (int c = 0; c < 7; c++) {
        assertArrayEquals(
            ch.get(c), v.channelBytes(0, c), Arrays.toString(packs) + ", channel " + c);
      }
    }
  }

  @Test
  void aLargePartCutShortIsNamedAndWhatFollowsIsNotTakenForData() throws Exception {
    // Large parts are read straight into the volume's array; the delimiter is found there.
    int[] dims = {70, 60, 50};
    int voxels = 70 * 60 * 50;
    List<byte[]> ch = ServerFixture.randomChannels(4, voxels, 5);
    byte[] full = Multipart.lbin(dims, ch);
    for (int cut : new int[] {1, 37, 70_000, 4 * voxels - 100}) {
      byte[] part = Arrays.copyOf(full, full.length - cut);
      String header =
          HEADER
              .replace("\"NumberOfChannels\": 2", "\"NumberOfChannels\": 4")
              .replace("[5, 4, 3]", "[70, 60, 50]")
              .replace("[\"a\", \"b\"]", "[\"a\", \"b\", \"c\", \"d\"]");
      byte[] body = new Multipart().header(header).lbin(0, part).lbin(1, full).close();
      String e = error(body);
      assertTrue(
          e.contains("lbins part 1 has " + (4 * voxels - cut) + " data bytes, " + 4 * voxels),
          cut + ": " + e);
    }
  }

  @Test
  void dataThatLooksLikeABoundaryPrefixStaysData() throws Exception {
    byte[] data = new byte[60];
    byte[] fake = ("\r\n--" + Multipart.BOUNDARY.substring(0, 10)).getBytes();
    System.arraycopy(fake, 0, data, 10, fake.length);
    byte[] body =
        new Multipart()
            .header(
                HEADER.replace(
                    "2, \"ChannelNames\": [\"a\", \"b\"]", "1, \"ChannelNames\": [\"a\"]"))
            .lbin(0, Multipart.lbin(DIMS, List.of(data)))
            .close();
    UploadSource src = LoadfigRequest.read(trickle(body), Multipart.CONTENT_TYPE, -1, 1 << 20);
    assertArrayEquals(data, VolumeLoader.load(src).channelBytes(0, 0));
  }

  @Test
  void everyMismatchIsNamed() {
    List<byte[]> two = ServerFixture.randomChannels(2, 60, 2);
    byte[] good = Multipart.lbin(DIMS, two);
    byte[] wrongDims = Multipart.lbin(new int[] {5, 4, 2}, List.of(new byte[40], new byte[40]));
    byte[] short1 = Arrays.copyOf(good, good.length - 3);
    byte[] long1 = Arrays.copyOf(good, good.length + 5);
    byte[] five = Multipart.lbin(DIMS, ServerFixture.randomChannels(5, 60, 3));
    assertTrue(error(new Multipart().lbin(0, good).close()).contains("first part must be"));
    assertTrue(error(new Multipart().header(HEADER).close()).contains("no \"lbins\" part"));
    assertTrue(
        error(new Multipart().header(HEADER).lbin(0, wrongDims).close())
            .contains("5×4×2, the header's Dimensions are 5×4×3"));
    assertTrue(
        error(new Multipart().header(HEADER).lbin(0, short1).close())
            .contains("117 data bytes, 120 expected"));
    assertTrue(
        error(new Multipart().header(HEADER).lbin(0, long1).close()).contains("5 bytes more"));
    assertTrue(
        error(new Multipart().header(HEADER).lbin(0, five).close()).contains("1…4 are allowed"));
    byte[] one = Multipart.lbin(DIMS, two.subList(0, 1));
    assertTrue(
        error(new Multipart().header(HEADER).lbin(0, one).close())
            .contains("NumberOfChannels 2, the lbins parts carry 1"));
    assertTrue(
        error(new Multipart().header(HEADER).lbin(0, good).lbin(1, one).close())
            .contains("brings channels 3…3"));
    assertTrue(
        error(new Multipart().header("{nope").lbin(0, good).close()).contains("not valid JSON"));
    assertTrue(
        error(
                new Multipart()
                    .header(HEADER.replace("[5, 4, 3]", "[5, 0, 3]"))
                    .lbin(0, good)
                    .close())
            .contains("Dimensions[1] must be 1…65535"));
    assertTrue(
        error(new Multipart().header(HEADER.replace("[5, 4, 3]", "[5, 4]")).lbin(0, good).close())
            .contains("Dimensions must be [X, Y, Z]"));
    assertTrue(
        error(
                new Multipart()
                    .header(HEADER.replace("\"uint8\"", "\"float32\""))
                    .lbin(0, good)
                    .close())
            .contains("PixelFormat"));
    assertTrue(
        error(
                new Multipart()
                    .header(HEADER.replace("[\"a\", \"b\"]", "[\"a\"]"))
                    .lbin(0, good)
                    .close())
            .contains("1 names for 2 channels"));
    assertTrue(
        error(
                new Multipart()
                    .header(HEADER.replace("[1, 1, 1]", "[1, -1, 1]"))
                    .lbin(0, good)
                    .close())
            .contains("PixelPhysicalSize[1]"));
    assertTrue(
        error(
                new Multipart()
                    .header(HEADER.replace("[5, 4, 3]", "[60000, 60000, 60000]"))
                    .lbin(0, good)
                    .close())
            .startsWith("413"));
  }

  @Test
  void truncatedAndMalformedBodiesAre400() throws Exception {
    byte[] body =
        Multipart.loadfig(DIMS, ServerFixture.randomChannels(2, 60, 4), new double[] {1, 1, 1});
    for (int cut : new int[] {10, 200, body.length - 40, body.length - 10}) {
      byte[] truncated = Arrays.copyOf(body, cut);
      HttpError e =
          assertThrows(
              HttpError.class,
              () ->
                  LoadfigRequest.read(
                      new ByteArrayInputStream(truncated), Multipart.CONTENT_TYPE, -1, 1 << 20));
      assertEquals(400, e.status(), "cut at " + cut + ": " + e.getMessage());
    }
    HttpError e =
        assertThrows(
            HttpError.class,
            () ->
                LoadfigRequest.read(
                    new ByteArrayInputStream(body), "application/json", -1, 1 << 20));
    assertTrue(e.getMessage().contains("multipart/form-data"));
    e =
        assertThrows(
            HttpError.class,
            () ->
                LoadfigRequest.read(
                    new ByteArrayInputStream(body), Multipart.CONTENT_TYPE, 100, 1 << 20));
    assertTrue(e.getMessage().contains("the request has only 100"), e.getMessage());
  }

  @Test
  void quotedBoundariesAndPreamblesAreUnderstood() throws Exception {
    assertEquals("abc", MultipartReader.boundaryOf("multipart/form-data; boundary=\"abc\""));
    assertEquals("x", MultipartReader.boundaryOf("Multipart/Form-Data; charset=utf-8; boundary=x"));
    byte[] body =
        Multipart.loadfig(DIMS, ServerFixture.randomChannels(2, 60, 5), new double[] {1, 1, 1});
    // A preamble ends with the CRLF that starts the first delimiter.
    byte[] preamble = "ignored preamble\r\n".getBytes(java.nio.charset.StandardCharsets.US_ASCII);
    byte[] withPreamble = new byte[preamble.length + body.length];
    System.arraycopy(preamble, 0, withPreamble, 0, preamble.length);
    System.arraycopy(body, 0, withPreamble, preamble.length, body.length);
    UploadSource src =
        LoadfigRequest.read(
            new ByteArrayInputStream(withPreamble), Multipart.CONTENT_TYPE, -1, 1 << 20);
    assertEquals(2, src.channels());
  }
}
