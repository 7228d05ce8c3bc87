package org.leversc.fiji.http;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.net.Socket;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.leversc.fiji.Awaiting;

/** Slow uploads fill the uploads' lane only: small JSON requests keep a lane of their own. */
class RequestLanesTest {

  private static final String BOUNDARY = "lanes";

  /** Sends the head of a large upload and part of its first part, then stalls. */
  private static Socket stalledUpload(int port) throws IOException {
    Socket s = new Socket("127.0.0.1", port);
    String head =
        "POST /loadfig HTTP/1.1\r\nHost: localhost\r\nContent-Type: multipart/form-data;"
            + " boundary="
            + BOUNDARY
            + "\r\nContent-Length: 67108864\r\n\r\n--"
            + BOUNDARY
            + "\r\nContent-Disposition: form-data; name=\"header\"\r\n\r\n";
    s.getOutputStream().write(head.getBytes(StandardCharsets.US_ASCII));
    s.getOutputStream().flush();
    return s;
  }

  @Test
  void stalledUploadsDoNotStarveParameterRequests() throws Exception {
    int lanes = 2;
    try (ServerFixture t =
        new ServerFixture(
            ServerOptions.fromEnvironment().withToken(null).withBodyLimits(lanes, 20_000, 0))) {
      List<Socket> slow = new ArrayList<>();
      try {
        for (int i = 0; i < lanes; i++) {
          slow.add(stalledUpload(t.port));
        }
        // Both stalled uploads hold their lane before another is sent: an extra one sent
        // earlier would take the lane of a stalled one not read yet.
        Awaiting.until(
            "the stalled uploads hold the lane", () -> t.server.uploadsReading() == lanes);
        RawHttp.Response extra =
            RawHttp.post(
                t.port,
                "/loadfig",
                "multipart/form-data; boundary=" + BOUNDARY,
                ("--" + BOUNDARY + "--\r\n").getBytes(StandardCharsets.US_ASCII));
        assertEquals(503, extra.status(), extra.text());
        assertTrue(extra.text().contains("uploads"), extra.text());
        for (int i = 0; i < 20; i++) {
          RawHttp.Response r = RawHttp.postJson(t.port, "/viewParams", "{\"zoom\": 0.2}");
          assertEquals(200, r.status(), r.text());
        }
      } finally {
        for (Socket s : slow) {
          s.close();
        }
      }
    }
  }
}
