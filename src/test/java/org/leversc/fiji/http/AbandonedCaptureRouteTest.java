package org.leversc.fiji.http;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.net.Socket;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.leversc.fiji.Awaiting;
import org.leversc.fiji.figure.AbandonedCaptures;

/**
 * SPEC §6 and §8 over real sockets: captures whose clients closed their connections are dropped
 * (the one being drawn stops), so the next capture is answered as usual, not after theirs.
 */
class AbandonedCaptureRouteTest {

  @Test
  void fourAbandonedLargeCapturesDoNotHoldUpTheNext() throws Exception {
    try (ServerFixture f = new ServerFixture()) {
      assertEquals(200, f.postFixture("two").status());
      List<Socket> clients = new ArrayList<>();
      try {
        for (int i = 0; i < 4; i++) {
          Socket s = new Socket("127.0.0.1", f.port);
          int side = 4096 - i;
          s.getOutputStream()
              .write(
                  ("GET /screenCap?width="
                          + side
                          + "&height="
                          + side
                          + " HTTP/1.1\r\nHost: localhost\r\n\r\n")
                      .getBytes(StandardCharsets.ISO_8859_1));
          clients.add(s);
        }
        Awaiting.until(
            "the four captures start",
            () ->
                AbandonedCaptures.capturesQueued(f.figure) >= 4
                    && AbandonedCaptures.capturesDrawing(f.figure) >= 1);
      } finally {
        for (Socket s : clients) {
          s.close(); // the clients give up
        }
      }
      long t0 = System.nanoTime();
      RawHttp.Response r = RawHttp.get(f.port, "/screenCap?width=80&height=60");
      double ms = (System.nanoTime() - t0) / 1e6;
      assertEquals(200, r.status(), r.text());
      // One 4096² frame of this image takes the CPU renderer tens of seconds; the clients' going
      // is noticed within a tenth of a second, and the frame being drawn stops within a row.
      assertTrue(ms < 5_000, "answered in " + ms + " ms");
      assertEquals(0, AbandonedCaptures.capturesQueued(f.figure), "all four were dropped");
    }
  }
}
