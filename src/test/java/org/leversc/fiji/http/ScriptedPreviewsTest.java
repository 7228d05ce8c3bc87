package org.leversc.fiji.http;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.nio.charset.StandardCharsets;
import java.util.concurrent.atomic.AtomicInteger;
import org.junit.jupiter.api.Test;
import org.leversc.fiji.figure.Figure;
import org.leversc.fiji.render.CpuRenderer;
import org.leversc.fiji.render.Frame;
import org.leversc.fiji.render.FrameControl;
import org.leversc.fiji.render.RenderLimits;
import org.leversc.fiji.render.Renderer;
import org.leversc.fiji.render.Scene;
import org.leversc.fiji.volume.SampleSpheroid;

/**
 * A script's loop of changes, each followed by its preview ({@code POST /viewParams}, then {@code
 * GET /frame?preview=1}): the server draws the previews asked for and nothing else, no frame of the
 * view, for the event stream or for history that nobody looks at.
 */
class ScriptedPreviewsTest {

  /** The CPU renderer, counting the frames it draws. */
  private static final class CountingRenderer implements Renderer {
    final CpuRenderer cpu = new CpuRenderer(2);
    final AtomicInteger frames = new AtomicInteger();

    @Override
    public String description() {
      return "counting cpu";
    }

    @Override
    public RenderLimits limits() {
      return cpu.limits();
    }

    @Override
    public Frame render(Scene scene) {
      return render(scene, FrameControl.NEVER);
    }

    @Override
    public Frame render(Scene scene, FrameControl control) {
      frames.incrementAndGet();
      return cpu.render(scene, control);
    }

    @Override
    public void close() {
      cpu.close();
    }
  }

  @Test
  void eachChangeAndItsPreviewDrawOneFrame() throws Exception {
    CountingRenderer renderer = new CountingRenderer();
    Figure figure = new Figure(7, "test figure", renderer, 64, 48, msg -> {});
    try (FigureServer server =
        FigureServer.start(figure, 0, ServerOptions.fromEnvironment().withToken(null))) {
      figure.show(new SampleSpheroid(24, 24, 12));
      int before = renderer.frames.get();
      int rounds = 6;
      for (int k = 0; k < rounds; k++) {
        byte[] change = ("{\"zoom\": " + (0.05 * (k + 1)) + "}").getBytes(StandardCharsets.UTF_8);
        RawHttp.Response posted =
            RawHttp.post(server.port(), "/viewParams", "application/json", change);
        assertEquals(200, posted.status(), posted.text());
        RawHttp.Response preview =
            RawHttp.get(server.port(), "/frame?width=48&height=40&preview=1");
        assertEquals(200, preview.status(), preview.text());
      }
      assertEquals(rounds, renderer.frames.get() - before, "one frame for each change's preview");
      // A frame of the view the changes had queued would be drawn before this capture's turn.
      figure.offscreenCap(20, 16);
      assertEquals(rounds + 1, renderer.frames.get() - before, "only the capture was drawn then");
    } finally {
      figure.close();
    }
  }
}
