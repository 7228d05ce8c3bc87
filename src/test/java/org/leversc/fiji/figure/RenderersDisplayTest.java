package org.leversc.fiji.figure;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;

import java.net.ServerSocket;
import java.net.UnixDomainSocketAddress;
import java.nio.channels.ServerSocketChannel;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Whether DISPLAY names an X server that answers, asked before anything touches AWT. */
class RenderersDisplayTest {

  @TempDir Path sockets;

  @Test
  void anUnsetDisplayIsNamed() {
    assertEquals("DISPLAY is not set", Renderers.x11Problem(null, sockets));
    assertEquals("DISPLAY is not set", Renderers.x11Problem("", sockets));
  }

  @Test
  void aLocalDisplayWithoutAServerIsNamedAndOneThatListensAnswers() throws Exception {
    assertEquals(
        "DISPLAY ':77' names no X server that answers", Renderers.x11Problem(":77", sockets));
    Files.createFile(sockets.resolve("X78")); // a stale socket file nobody listens on
    assertEquals(
        "DISPLAY ':78.0' names no X server that answers", Renderers.x11Problem(":78.0", sockets));
    try (ServerSocketChannel server =
        ServerSocketChannel.open(java.net.StandardProtocolFamily.UNIX)) {
      server.bind(UnixDomainSocketAddress.of(sockets.resolve("X79")));
      assertNull(Renderers.x11Problem(":79", sockets));
      assertNull(Renderers.x11Problem("unix:79.0", sockets));
    }
  }

  @Test
  void aRemoteDisplayIsAskedOnItsTcpPort() throws Exception {
    try (ServerSocket server = new ServerSocket(0)) {
      int number = server.getLocalPort() - 6000; // ephemeral ports lie above 6000
      assertNull(Renderers.x11Problem("127.0.0.1:" + number + ".0", sockets));
    }
    int closed;
    try (ServerSocket s = new ServerSocket(0)) {
      closed = s.getLocalPort() - 6000;
    }
    String display = "127.0.0.1:" + closed;
    assertEquals(
        "DISPLAY '" + display + "' names no X server that answers",
        Renderers.x11Problem(display, sockets));
  }

  @Test
  void aValueOfAnotherFormIsLeftToX() {
    assertNull(Renderers.x11Problem("/private/tmp/launchd/org.xquartz:0", sockets));
  }
}
