package org.leversc.fiji.figure;

import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicReference;
import javax.swing.SwingUtilities;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;
import org.leversc.fiji.params.FigureState;
import org.leversc.fiji.render.CpuRenderer;
import org.leversc.fiji.render.TestScenes;
import org.leversc.fiji.volume.multires.CacheBudgets;
import org.leversc.fiji.volume.multires.ForwardingSource;
import org.leversc.fiji.volume.multires.InMemoryLevels;
import org.leversc.fiji.volume.multires.MultiResolutionImage;

/**
 * The figure owns the multiresolution image it shows and closes a replaced one on its own worker:
 * replacing it from a request thread or the event thread never waits for a brick loader, even one
 * stuck in I/O that ignores interrupts.
 */
class FigureImageClosingTest {

  private static final int[] DIMS = {64, 64, 32};

  private Figure figure;
  private final CountDownLatch release = new CountDownLatch(1);

  @AfterEach
  void close() {
    release.countDown();
    if (figure != null) {
      figure.close();
    }
  }

  /**
   * A source whose reads finer than its coarsest level block, deaf to interrupts, until released,
   * once armed (opening reads a sample of level 0 for the first look, before it is armed).
   */
  private final class Stuck extends ForwardingSource {
    volatile boolean armed;
    final CountDownLatch reading = new CountDownLatch(1);
    final CountDownLatch closed = new CountDownLatch(1);
    final AtomicReference<Thread> closedOn = new AtomicReference<>();

    Stuck() {
      super(pyramid());
    }

    @Override
    public void read(int level, int time, int channel, int[] min, int[] size, float[] out)
        throws IOException {
      if (armed && level < inner.levels() - 1) {
        reading.countDown();
        boolean interrupted = false;
        while (true) {
          try {
            if (release.await(60, TimeUnit.SECONDS)) {
              break;
            }
          } catch (InterruptedException e) {
            interrupted = true; // a read stuck in I/O does not answer interrupts
          }
        }
        if (interrupted) {
          Thread.currentThread().interrupt();
        }
      }
      inner.read(level, time, channel, min, size, out);
    }

    @Override
    public void close() {
      closedOn.set(Thread.currentThread());
      closed.countDown();
      super.close();
    }
  }

  private static InMemoryLevels pyramid() {
    int n = DIMS[0] * DIMS[1] * DIMS[2];
    float[][] level0 = new float[1][n];
    for (int i = 0; i < n; i++) {
      level0[0][i] = (i * 7919) % 1000;
    }
    return InMemoryLevels.pyramid(
        "stuck", DIMS, new double[] {1, 1, 1}, 1, 1, level0, 3, true, null);
  }

  private static MultiResolutionImage open(Stuck s) throws IOException {
    return MultiResolutionImage.open(s, new CacheBudgets(16L << 20, 16L << 20));
  }

  /** Shows a stuck image and waits until its loaders are stuck reading its bricks. */
  private Stuck showStuck() throws Exception {
    Stuck s = new Stuck();
    MultiResolutionImage image = open(s);
    s.armed = true;
    figure.show(image, FigureState.ImageLink.NONE);
    figure.model().update(st -> st.withView(st.view().withLevel(0).withZoom(0.3)));
    assertSame(image, figure.multiResolution());
    assertFalse(figure.drawComplete(), "the finer bricks cannot come");
    assertTrue(s.reading.await(30, TimeUnit.SECONDS), "a loader is stuck in a read");
    return s;
  }

  /** Runs a call on a thread and says whether it returned within the time. */
  private static boolean returnsWithin(long ms, Runnable call) throws InterruptedException {
    CountDownLatch done = new CountDownLatch(1);
    Thread t =
        new Thread(
            () -> {
              call.run();
              done.countDown();
            },
            "request-thread");
    t.setDaemon(true);
    t.start();
    return done.await(ms, TimeUnit.MILLISECONDS);
  }

  @Test
  void replacingAnImageFromARequestThreadOrTheEventThreadNeverWaitsForItsLoaders()
      throws Exception {
    figure = new Figure(1, "figure 1", new CpuRenderer(1), 32, 24, msg -> {});
    Stuck first = showStuck();
    Stuck second = new Stuck();
    MultiResolutionImage secondImage = open(second);
    second.armed = true;
    AtomicReference<Thread> requestThread = new AtomicReference<>();
    assertTrue(
        returnsWithin(
            3_000,
            () -> {
              requestThread.set(Thread.currentThread());
              figure.show(secondImage, FigureState.ImageLink.NONE);
            }),
        "a request replacing the image returns while the old loaders are stuck");
    figure.model().update(st -> st.withView(st.view().withLevel(0).withZoom(0.3)));
    assertFalse(figure.drawComplete());
    assertTrue(second.reading.await(30, TimeUnit.SECONDS));

    org.leversc.fiji.volume.Volume inCore = TestScenes.blobs(1, 16);
    AtomicReference<Thread> eventThread = new AtomicReference<>();
    assertTrue(
        returnsWithin(
            3_000,
            () -> {
              try {
                SwingUtilities.invokeAndWait(
                    () -> {
                      eventThread.set(Thread.currentThread());
                      figure.model().update(st -> st.withImage(inCore, FigureState.ImageLink.NONE));
                    });
              } catch (Exception e) {
                throw new IllegalStateException(e);
              }
            }),
        "the event thread replacing the image returns while the old loaders are stuck");
    assertNull(figure.multiResolution(), "an in-core image is shown now");

    release.countDown();
    assertTrue(first.closed.await(60, TimeUnit.SECONDS), "the first image is closed");
    assertTrue(second.closed.await(60, TimeUnit.SECONDS), "the second image is closed");
    for (Stuck s : new Stuck[] {first, second}) {
      Thread on = s.closedOn.get();
      assertNotNull(on);
      assertTrue(on != requestThread.get() && on != eventThread.get(), on.getName());
      assertTrue(on.getName().contains("image-closer"), on.getName());
    }
  }

  @Test
  void closingTheFigureClosesItsImageOffTheCallersThread() throws Exception {
    figure = new Figure(1, "figure 1", new CpuRenderer(1), 32, 24, msg -> {});
    Stuck s = showStuck();
    assertTrue(returnsWithin(3_000, figure::close), "closing the figure does not wait either");
    release.countDown();
    assertTrue(s.closed.await(60, TimeUnit.SECONDS));
    assertTrue(s.closedOn.get().getName().contains("image-closer"), s.closedOn.get().getName());
  }
}
