package org.leversc.fiji.launcher;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.BufferedReader;
import java.io.File;
import java.io.InputStream;
import java.io.InputStreamReader;
import java.net.HttpURLConnection;
import java.net.ServerSocket;
import java.net.URI;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;

/**
 * {@code leverjs} started where DISPLAY names an X server that does not exist: it says so and
 * serves headless with the CPU renderer, and captures answer at once (before, AWT's error ended the
 * render thread and every capture waited out its timeout).
 */
class LeverjsNoDisplayTest {

  private Process process;

  @AfterEach
  void stop() throws InterruptedException {
    if (process != null) {
      process.destroy();
      if (!process.waitFor(20, TimeUnit.SECONDS)) {
        process.destroyForcibly();
      }
    }
  }

  /** A display number no local X server has a socket for. */
  private static int deadDisplay() {
    for (int n = 731; ; n++) {
      if (!Files.exists(Path.of("/tmp/.X11-unix/X" + n))) {
        return n;
      }
    }
  }

  @Test
  void aDisplayNamingNoServerIsNamedAndTheFigureIsServedHeadless() throws Exception {
    int port;
    try (ServerSocket s = new ServerSocket(0)) {
      port = s.getLocalPort();
    }
    String java = Path.of(System.getProperty("java.home"), "bin", "java").toString();
    ProcessBuilder pb =
        new ProcessBuilder(
            java,
            "-cp",
            System.getProperty("java.class.path"),
            Leverjs.class.getName(),
            "--port=" + port,
            "--sample",
            "--size=48x36");
    String display = ":" + deadDisplay();
    pb.environment().put("DISPLAY", display);
    pb.redirectErrorStream(true);
    process = pb.start();
    BufferedReader out =
        new BufferedReader(new InputStreamReader(process.getInputStream(), StandardCharsets.UTF_8));
    StringBuilder said = new StringBuilder();
    String line;
    while ((line = out.readLine()) != null) {
      said.append(line).append('\n');
      if (line.contains(" on http://")) {
        break;
      }
    }
    assertNotNull(line, "leverjs serves the figure; it said:\n" + said);
    assertTrue(
        said.toString().contains("DISPLAY '" + display + "' names no X server that answers"),
        said.toString());
    assertTrue(line.contains("(cpu, offscreen 48×36)"), line);
    Thread drain = new Thread(() -> out.lines().forEach(l -> {}), "drain");
    drain.setDaemon(true);
    drain.start();

    long t0 = System.nanoTime();
    HttpURLConnection c =
        (HttpURLConnection)
            URI.create("http://127.0.0.1:" + port + "/screenCap?width=40&height=30")
                .toURL()
                .openConnection();
    c.setConnectTimeout(10_000);
    c.setReadTimeout(60_000);
    assertEquals(200, c.getResponseCode());
    byte[] png;
    try (InputStream in = c.getInputStream()) {
      png = in.readAllBytes();
    }
    assertEquals((byte) 0x89, png[0]);
    assertEquals('P', png[1]);
    double seconds = (System.nanoTime() - t0) / 1e9;
    assertTrue(seconds < 30, "the capture took " + seconds + " s");
    assertTrue(new File(java).canExecute());
  }
}
