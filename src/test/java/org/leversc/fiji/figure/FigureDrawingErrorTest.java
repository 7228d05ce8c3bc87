package org.leversc.fiji.figure;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTimeoutPreemptively;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.AWTError;
import java.time.Duration;
import java.util.concurrent.atomic.AtomicInteger;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;
import org.leversc.fiji.render.CpuRenderer;
import org.leversc.fiji.render.Frame;
import org.leversc.fiji.render.RenderLimits;
import org.leversc.fiji.render.Renderer;
import org.leversc.fiji.render.Scene;
import org.leversc.fiji.volume.SampleSpheroid;

/**
 * An error while drawing, such as the {@link AWTError} AWT throws where DISPLAY names no X server,
 * fails that frame at once with a message naming the cause; the render thread goes on, so later
 * frames are drawn and no capture waits out its timeout.
 */
class FigureDrawingErrorTest {

  private static final String NO_SERVER =
      "Can't connect to X11 window server using ':77' as the value of the DISPLAY variable.";

  /** The CPU renderer, throwing {@code error} for its first {@code failing} frames. */
  private static final class Failing implements Renderer {
    final CpuRenderer cpu = new CpuRenderer(1);
    final AtomicInteger failing;
    final Error error;

    Failing(int failing, Error error) {
      this.failing = new AtomicInteger(failing);
      this.error = error;
    }

    public String description() {
      return "failing cpu";
    }

    public RenderLimits limits() {
      return cpu.limits();
    }

    public Frame render(Scene scene) {
      if (failing.getAndDecrement() > 0) {
        throw error;
      }
      return cpu.render(scene);
    }

    public void close() {
      cpu.close();
    }
  }

  private Figure figure;

  @AfterEach
  void close() {
    if (figure != null) {
      figure.close();
    }
  }

  @Test
  void anUnreachableDisplayFailsTheCaptureAtOnceNamingItAndLaterFramesAreDrawn() {
    figure = new Figure(1, "figure 1", new Failing(2, new AWTError(NO_SERVER)), 32, 24, m -> {});
    figure.setCaptureTimeout(60_000);
    figure.show(new SampleSpheroid(24, 24, 12));
    assertTimeoutPreemptively(
        Duration.ofSeconds(20),
        () -> {
          IllegalStateException offscreen =
              assertThrows(IllegalStateException.class, () -> figure.capture(40, 30));
          assertTrue(
              offscreen.getMessage().contains("display cannot be reached"), offscreen.getMessage());
          assertTrue(offscreen.getMessage().contains(NO_SERVER), offscreen.getMessage());
          IllegalStateException view =
              assertThrows(IllegalStateException.class, () -> figure.capture());
          assertTrue(view.getMessage().contains("display cannot be reached"), view.getMessage());
          // The render thread lives on: the next frames are drawn.
          assertEquals(40, figure.capture(40, 30).width());
          figure.model().updateView(v -> v.withZoom(0.3));
          assertEquals(32, figure.capture().width());
        },
        "answered within seconds, not after the capture timeout");
  }

  @Test
  void anotherErrorWhileDrawingIsNamedAsItIs() {
    figure =
        new Figure(
            1, "figure 1", new Failing(1, new NoSuchMethodError("Foo.bar()")), 32, 24, m -> {});
    figure.show(new SampleSpheroid(24, 24, 12));
    assertTimeoutPreemptively(
        Duration.ofSeconds(20),
        () -> {
          IllegalStateException e =
              assertThrows(IllegalStateException.class, () -> figure.capture(40, 30));
          assertTrue(e.getMessage().contains("Foo.bar()"), e.getMessage());
          assertEquals(40, figure.capture(40, 30).width());
        });
  }

  @Test
  void runningOutOfMemoryOrStackFailsTheFrameAndTheThreadGoesOn() {
    for (Error error :
        new Error[] {new OutOfMemoryError("Java heap space"), new StackOverflowError()}) {
      figure = new Figure(1, "figure 1", new Failing(2, error), 32, 24, m -> {});
      figure.setCaptureTimeout(60_000);
      figure.show(new SampleSpheroid(24, 24, 12));
      assertTimeoutPreemptively(
          Duration.ofSeconds(20),
          () -> {
            IllegalStateException offscreen =
                assertThrows(IllegalStateException.class, () -> figure.capture(40, 30));
            assertTrue(
                offscreen.getMessage().contains(error.getClass().getSimpleName()),
                offscreen.getMessage());
            assertTrue(
                !offscreen.getMessage().contains("display"), "not a display problem: " + offscreen);
            assertThrows(IllegalStateException.class, () -> figure.capture());
            assertEquals(40, figure.capture(40, 30).width());
            figure.model().updateView(v -> v.withZoom(0.3));
            assertEquals(32, figure.capture().width());
          },
          error + ": answered within seconds, not after the capture timeout");
      figure.close();
      figure = null;
    }
  }
}
