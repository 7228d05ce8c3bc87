package org.leversc.fiji.http;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.InputStream;
import java.io.OutputStream;
import java.net.Socket;
import java.nio.charset.StandardCharsets;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;
import org.leversc.fiji.Awaiting;
import org.leversc.fiji.figure.AbandonedCaptures;

/**
 * A capture's route reads its connection while it waits, to see whether the client went away; where
 * that read takes the bytes of a following (pipelined) request, the answer closes the connection,
 * so that the client sends that request again instead of waiting for an answer that never comes.
 * {@code /screenCap} and the browser view's {@code /frame?preview=1} alike.
 */
class PipelinedCaptureTest {

  @AfterEach
  void unhook() {
    ClientConnection.onPipelined = () -> {};
  }

  @Test
  void aSizedScreenCapClosesAConnectionWhoseNextRequestItRead() throws Exception {
    answerClosesAfterThePipelinedRequestWasRead("/screenCap?width=40&height=30");
  }

  @Test
  void aPreviewFrameClosesAConnectionWhoseNextRequestItRead() throws Exception {
    answerClosesAfterThePipelinedRequestWasRead("/frame?width=40&height=30&preview=1");
  }

  private static void send(Socket s, String request) throws Exception {
    OutputStream out = s.getOutputStream();
    out.write(request.getBytes(StandardCharsets.ISO_8859_1));
    out.flush();
  }

  private static void answerClosesAfterThePipelinedRequestWasRead(String path) throws Exception {
    try (ServerFixture f = new ServerFixture()) {
      assertEquals(200, f.postFixture("two").status());
      CountDownLatch read = new CountDownLatch(1);
      ClientConnection.onPipelined = read::countDown;
      String host = "Host: localhost:" + f.port + "\r\n\r\n";
      try (Socket big = new Socket("127.0.0.1", f.port);
          Socket client = new Socket("127.0.0.1", f.port)) {
        // A large capture holds the render thread, so that the one asked for waits its turn and
        // reads its connection meanwhile.
        send(big, "GET /screenCap?width=4000&height=4000 HTTP/1.1\r\n" + host);
        Awaiting.until(
            "the large capture is drawn", () -> AbandonedCaptures.capturesDrawing(f.figure) == 1);
        send(client, "GET " + path + " HTTP/1.1\r\n" + host);
        Awaiting.until(
            "the capture waits its turn", () -> AbandonedCaptures.capturesQueued(f.figure) == 2);
        send(client, "GET /info HTTP/1.1\r\n" + host);
        assertTrue(read.await(30, TimeUnit.SECONDS), "the waiting route read the next request");
        big.close(); // its capture stops, and the waiting one is drawn

        client.setSoTimeout(30_000);
        InputStream in = client.getInputStream();
        RawHttp.Response r = RawHttp.read(in);
        assertEquals(200, r.status(), r.text());
        assertEquals("close", r.headers().get("connection"), "the answer closes the connection");
        assertEquals(-1, in.read(), "nothing follows: the client sends /info again");
      }
    }
  }
}
