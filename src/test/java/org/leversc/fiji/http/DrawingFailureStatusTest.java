package org.leversc.fiji.http;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.AWTError;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.function.Supplier;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;
import org.leversc.fiji.figure.Figure;
import org.leversc.fiji.render.CpuRenderer;
import org.leversc.fiji.render.DrawingUnavailableException;
import org.leversc.fiji.render.Frame;
import org.leversc.fiji.render.RenderLimits;
import org.leversc.fiji.render.Renderer;
import org.leversc.fiji.volume.SampleSpheroid;

/**
 * A frame the machine cannot draw (its display cannot be reached, OpenGL is unavailable or lost)
 * answers 503 with the cause, without a retry hint; a fault of the viewer while drawing stays a
 * 500. Either way the image shown stays and the next frame is drawn.
 */
class DrawingFailureStatusTest {

  private static final String NO_SERVER =
      "Can't connect to X11 window server using ':77' as the value of the DISPLAY variable.";

  /** The CPU renderer, throwing what {@code failure} makes for its first {@code failing} frames. */
  private static final class Failing implements Renderer {
    final CpuRenderer cpu = new CpuRenderer(1);
    final AtomicInteger failing;
    final Supplier<Throwable> failure;

    Failing(int failing, Supplier<Throwable> failure) {
      this.failing = new AtomicInteger(failing);
      this.failure = failure;
    }

    public String description() {
      return "failing cpu";
    }

    public RenderLimits limits() {
      return cpu.limits();
    }

    public Frame render(org.leversc.fiji.render.Scene scene) {
      if (failing.getAndDecrement() > 0) {
        Throwable t = failure.get();
        if (t instanceof Error e) {
          throw e;
        }
        throw (RuntimeException) t;
      }
      return cpu.render(scene);
    }

    public void close() {
      cpu.close();
    }
  }

  private Figure figure;
  private FigureServer server;

  private int serve(Renderer r) {
    figure = new Figure(8, "failing", r, 32, 24, m -> {});
    figure.show(new SampleSpheroid(24, 24, 12));
    server = FigureServer.start(figure, 0, ServerOptions.fromEnvironment().withToken(null));
    return server.port();
  }

  @AfterEach
  void stop() {
    if (server != null) {
      server.close();
    }
    if (figure != null) {
      figure.close();
    }
  }

  private static String error(RawHttp.Response r) throws Exception {
    assertTrue(r.headers().get("content-type").startsWith("application/json"), r.headers() + "");
    return ServerFixture.json(r).get("error").asText();
  }

  private static void assertStillDrawn(int port) throws Exception {
    assertEquals("[24,24,12]", ServerFixture.dimensions(port));
    RawHttp.Response cap = RawHttp.get(port, "/screenCap?width=40&height=30");
    assertEquals(200, cap.status(), cap.text());
    assertEquals("image/png", cap.headers().get("content-type"));
  }

  @Test
  void anUnreachableDisplayIs503NamingItWithoutARetryHint() throws Exception {
    int port = serve(new Failing(2, () -> new AWTError(NO_SERVER)));
    RawHttp.Response sized = RawHttp.get(port, "/screenCap?width=40&height=30");
    assertEquals(503, sized.status(), sized.text());
    String why = error(sized);
    assertTrue(why.contains("display cannot be reached") && why.contains(NO_SERVER), why);
    assertFalse(sized.headers().containsKey("retry-after"), "waiting does not bring a display");
    // The view's own frame fails through the render thread: the same answer.
    RawHttp.Response view = RawHttp.get(port, "/screenCap");
    assertEquals(503, view.status(), view.text());
    assertTrue(error(view).contains("display cannot be reached"), view.text());
    assertStillDrawn(port);
  }

  @Test
  void unavailableOpenGlIs503NamingIt() throws Exception {
    int port =
        serve(
            new Failing(
                1,
                () -> new DrawingUnavailableException("cannot make the GL context current", null)));
    RawHttp.Response r = RawHttp.get(port, "/frame?width=40&height=30");
    assertEquals(503, r.status(), r.text());
    assertTrue(error(r).contains("GL context"), r.text());
    assertStillDrawn(port);
  }

  @Test
  void aFaultOfTheViewerWhileDrawingStays500() throws Exception {
    int port = serve(new Failing(1, () -> new ArithmeticException("/ by zero")));
    RawHttp.Response r = RawHttp.get(port, "/screenCap?width=40&height=30");
    assertEquals(500, r.status(), r.text());
    String why = error(r);
    assertTrue(why.startsWith("internal error") && why.contains("/ by zero"), why);
    assertStillDrawn(port);
  }
}
