package org.leversc.fiji.http;

import io.javalin.http.Context;
import java.io.IOException;
import java.nio.ByteBuffer;
import java.util.function.BooleanSupplier;
import org.eclipse.jetty.io.EndPoint;
import org.eclipse.jetty.server.Request;
import org.eclipse.jetty.util.BufferUtil;

/**
 * Whether the client of a request is still connected, for work that its answer waits for (a
 * capture): SPEC §6 drops captures that nobody waits for any more. While a request is handled the
 * server reads nothing from its connection, so a client that closed it is seen only by reading:
 * each ask makes one non-blocking read, which finds the end of the stream once the client has gone.
 * A client that sends the bytes of another request meanwhile (pipelining) is taken to be there;
 * those bytes are read by then, so the answer closes the connection ({@link #closeIfPipelined}),
 * and the client sends the request again, as HTTP/1.1 lets it for an unanswered request.
 */
final class ClientConnection implements BooleanSupplier {

  private final EndPoint endPoint; // null where the request is not Jetty's (tests)
  private boolean gone;
  private boolean pipelined;

  /** Tests: told on the request's thread when a following request's bytes were read. */
  static volatile Runnable onPipelined = () -> {};

  private ClientConnection(EndPoint endPoint) {
    this.endPoint = endPoint;
  }

  /** The connection of a request; asked on the request's own thread only. */
  static ClientConnection of(Context ctx) {
    Request base = Request.getBaseRequest(ctx.req());
    return new ClientConnection(
        base == null || base.getHttpChannel() == null ? null : base.getHttpChannel().getEndPoint());
  }

  /** True while the client may still read the answer. */
  @Override
  public boolean getAsBoolean() {
    if (gone) {
      return false;
    }
    if (endPoint == null || pipelined) {
      return true;
    }
    if (!endPoint.isOpen() || endPoint.isInputShutdown()) {
      gone = true;
      return false;
    }
    try {
      ByteBuffer b = BufferUtil.allocate(256);
      int n = endPoint.fill(b);
      if (n < 0) {
        gone = true;
      } else if (n > 0) {
        pipelined = true;
        onPipelined.run();
      }
    } catch (IOException e) {
      gone = true; // reset by the peer
    }
    return !gone;
  }

  /**
   * Makes the answer close the connection where a following request's bytes were read: they are
   * gone from it, and the client sends that request again once the connection closes. Every route
   * that asks this connection whether its client is there calls it before answering.
   */
  void closeIfPipelined(Context ctx) {
    if (pipelined) {
      ctx.header("Connection", "close");
    }
  }
}
