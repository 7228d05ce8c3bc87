package org.leversc.fiji.http;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.OutputStream;
import java.net.Socket;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.leversc.fiji.Awaiting;
import org.leversc.fiji.Heap;

/**
 * SPEC §6 (issue 12, item 2): a {@code /loadfig} commits memory as its data arrives, so uploads
 * that declare a huge volume and then stall hold about what they sent, not what they declared.
 */
class StalledUploadMemoryTest {

  /** Heap growth allowed for four stalled uploads that sent 1 MiB each (stated in SPEC-NOTES). */
  static final long BOUND = 32L << 20;

  /** Request head and the body's first bytes: a header declaring 1024³ uint8, then 1 MiB. */
  private static byte[] stalledStart() {
    ByteArrayOutputStream body = new ByteArrayOutputStream();
    String b = Multipart.BOUNDARY;
    String header = "{\"Dimensions\": [1024, 1024, 1024], \"NumberOfChannels\": 1}";
    body.writeBytes(
        ("--"
                + b
                + "\r\nContent-Disposition: form-data; name=\"header\"\r\n"
                + "Content-Type: application/json\r\n\r\n"
                + header
                + "\r\n"
                + "--"
                + b
                + "\r\nContent-Disposition: form-data; name=\"lbins\";"
                + " filename=\"lbin0\"\r\nContent-Type: application/octet-stream\r\n\r\n")
            .getBytes(StandardCharsets.ISO_8859_1));
    body.writeBytes(new byte[] {0, 1, 4, 0, 4, 0, 4, 0}); // 1 channel, 1024³
    body.writeBytes(new byte[1 << 20]);
    byte[] data = body.toByteArray();
    ByteArrayOutputStream out = new ByteArrayOutputStream();
    out.writeBytes(
        ("POST /loadfig HTTP/1.1\r\nHost: localhost\r\nContent-Type: "
                + Multipart.CONTENT_TYPE
                + "\r\nTransfer-Encoding: chunked\r\n\r\n"
                + Integer.toHexString(data.length)
                + "\r\n")
            .getBytes(StandardCharsets.ISO_8859_1));
    out.writeBytes(data);
    out.writeBytes("\r\n".getBytes(StandardCharsets.ISO_8859_1));
    return out.toByteArray();
  }

  @Test
  void fourStalledUploadsDeclaringAGibibyteEachHoldOnlyWhatTheySent() throws Exception {
    try (ServerFixture f = new ServerFixture()) {
      long before = Heap.usedAfterCollection();
      List<Socket> stalled = new ArrayList<>();
      try {
        for (int i = 0; i < 4; i++) {
          Socket s = new Socket("127.0.0.1", f.port);
          OutputStream out = s.getOutputStream();
          out.write(stalledStart());
          out.flush();
          stalled.add(s);
        }
        // Each upload reserves what it stages before reading into it, so once the four hold what
        // they sent the server has read it (or is reading it) and waits for more.
        Awaiting.until(
            "the server reads what the four uploads sent",
            () -> f.server.uploadBytesHeld() >= 4L << 20);
        long grown = Heap.usedAfterCollection() - before;
        assertTrue(
            grown < BOUND, "four stalled 1 GiB uploads grew the heap by " + (grown >> 20) + " MiB");
        // The figure still answers, and a normal upload goes through meanwhile.
        assertEquals(200, RawHttp.get(f.port, "/info").status());
        byte[] small =
            Multipart.loadfig(
                new int[] {8, 8, 8},
                ServerFixture.randomChannels(2, 512, 1),
                new double[] {1, 1, 1});
        assertEquals(200, RawHttp.post(f.port, "/loadfig", Multipart.CONTENT_TYPE, small).status());
      } finally {
        for (Socket s : stalled) {
          s.close();
        }
      }
      // Once they are gone, their memory is given back.
      Awaiting.until("the uploads' memory is given back", () -> f.server.uploadBytesHeld() == 0);
      assertTrue(Heap.usedAfterCollection() - before < BOUND);
      assertEquals(8, f.figure.volume().sizeX());
    }
  }

  @Test
  void theBudgetRefusesWhatWouldExceedItsCapAndGivesBackOnClose() {
    UploadBudget budget = new UploadBudget(100 << 20);
    UploadBudget.Lease a = budget.lease();
    a.reserve(60 << 20);
    try (UploadBudget.Lease b = budget.lease()) {
      HttpError e = assertThrows(HttpError.class, () -> b.reserve(50 << 20));
      assertEquals(503, e.status());
      assertTrue(e.getMessage().contains("holds 60 MiB for unfinished uploads"), e.getMessage());
      b.reserve(40 << 20);
      assertEquals(100 << 20, budget.held());
    }
    assertEquals(60 << 20, budget.held());
    a.release(10 << 20);
    a.close();
    assertEquals(0, budget.held());
  }
}
