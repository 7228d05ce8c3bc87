package org.leversc.fiji.figure;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.concurrent.CancellationException;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.concurrent.atomic.AtomicBoolean;
import org.leversc.fiji.Awaiting;

/**
 * Measures what abandoned captures cost the next one (SPEC §8), for the tests of both renderers:
 * the usual time of a capture, then that of the same capture asked for right after several large
 * captures, one of them being drawn, were abandoned by their clients.
 */
public final class AbandonedCaptures {

  private AbandonedCaptures() {}

  /** Offscreen captures waiting or being drawn. */
  public static int capturesQueued(Figure f) {
    return f.capturesQueued();
  }

  /** Offscreen captures being drawn now. */
  public static int capturesDrawing(Figure f) {
    return f.capturesDrawing();
  }

  /**
   * Measures up to {@code tries} times and returns the first trial where the capture after the
   * abandoned ones took at most twice its usual time, or else the last. The machine is shared: one
   * trial can be slowed by other work, while abandoned work that runs on slows every trial.
   */
  public static double[] withinTwiceUsual(Figure f, int tries, int n, int bigSide, int w, int h)
      throws Exception {
    double[] t = null;
    for (int i = 0; i < tries; i++) {
      t = measure(f, n, bigSide, w, h);
      if (t[1] <= 2 * t[0]) {
        break;
      }
    }
    return t;
  }

  /**
   * @param n abandoned captures, at most {@link Figure#MAX_QUEUED_CAPTURES}
   * @return {usual ms (the median of three), ms from the abandonment to the end of the next
   *     capture}
   */
  public static double[] measure(Figure f, int n, int bigSide, int w, int h) throws Exception {
    f.screenCap(w, h); // warm: programs, textures
    double[] usual = new double[3];
    for (int i = 0; i < usual.length; i++) {
      long t0 = System.nanoTime();
      f.screenCap(w, h);
      usual[i] = (System.nanoTime() - t0) / 1e6;
    }
    Arrays.sort(usual);
    AtomicBoolean gone = new AtomicBoolean();
    List<Long> ends = new java.util.concurrent.CopyOnWriteArrayList<>();
    ExecutorService clients = Executors.newFixedThreadPool(n);
    try {
      List<Future<Capture>> abandoned = new ArrayList<>();
      for (int i = 0; i < n; i++) {
        int side = bigSide - i; // distinct sizes: none shares another's rendering
        abandoned.add(
            clients.submit(
                () -> {
                  try {
                    return f.screenCap(side, side, () -> !gone.get());
                  } finally {
                    ends.add(System.nanoTime());
                  }
                }));
      }
      Awaiting.until(
          "the large captures start", () -> f.capturesQueued() >= n && f.capturesDrawing() >= 1);
      long t0 = System.nanoTime();
      gone.set(true);
      f.screenCap(w, h);
      double after = (System.nanoTime() - t0) / 1e6;
      for (long e : ends) {
        System.out.printf("abandoned capture left after %.0f ms%n", (e - t0) / 1e6);
      }
      for (Future<Capture> a : abandoned) {
        try {
          a.get();
          throw new AssertionError("an abandoned capture answered");
        } catch (ExecutionException e) {
          if (!(e.getCause() instanceof CancellationException)) {
            throw e;
          }
        }
      }
      return new double[] {usual[1], after};
    } finally {
      clients.shutdownNow();
    }
  }
}
