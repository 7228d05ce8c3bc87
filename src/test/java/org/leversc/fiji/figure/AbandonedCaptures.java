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

  /**
   * Trials of {@link #measure} until one shows the next capture taking about its usual time, at
   * most {@code trials}: a machine busy with other work slows a trial now and then, while captures
   * that kept being drawn would slow every one.
   *
   * @return the first trial about its usual time, else the last
   */
  public static double[] measureTrials(
      Figure f, int trials, int n, int bigSide, int w, int h, String label) throws Exception {
    double[] t = null;
    for (int i = 0; i < trials && (t == null || !aboutUsual(t)); i++) {
      t = measure(f, n, bigSide, w, h);
      System.out.printf(
          "%s: usual %.0f ms, after %d abandoned captures %.0f ms%n", label, t[0], n, t[1]);
    }
    return t;
  }

  /**
   * Whether the capture after the abandoned ones took about its usual time: twice it, and the two
   * polls (of {@value RenderQueue#CLIENT_POLL_MS} ms) in which the clients' going is noticed and
   * the capture being drawn stops. Captures drawn on for clients gone cost a large capture's time
   * each (many times the usual one).
   */
  public static boolean aboutUsual(double[] t) {
    return t[1] <= 2 * t[0] + 2 * RenderQueue.CLIENT_POLL_MS;
  }

  /** Offscreen captures waiting or being drawn. */
  public static int capturesQueued(Figure f) {
    return f.capturesQueued();
  }

  /** Offscreen captures being drawn now. */
  public static int capturesDrawing(Figure f) {
    return f.capturesDrawing();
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
