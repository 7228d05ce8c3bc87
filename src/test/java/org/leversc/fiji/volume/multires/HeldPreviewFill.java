package org.leversc.fiji.volume.multires;

import java.io.IOException;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.Semaphore;
import java.util.concurrent.atomic.AtomicInteger;

/**
 * A source whose reads on the preview fill's workers wait for permits, counted; other reads (the
 * level-0 sample, bricks) pass. Tests hold the fill this way to see what is drawn before it ends.
 */
public class HeldPreviewFill extends ForwardingSource {

  /** One per fill read let through. */
  public final Semaphore permits = new Semaphore(0);

  /** Fill reads asked for so far. */
  public final AtomicInteger fillReads = new AtomicInteger();

  /** Counted down by each fill read as it starts waiting: zero once every worker waits. */
  public final CountDownLatch reading = new CountDownLatch(MultiResolutionImage.FILL_THREADS);

  public HeldPreviewFill(MultiResolutionSource inner) {
    super(inner);
  }

  @Override
  public void read(int level, int time, int channel, int[] min, int[] size, float[] out)
      throws IOException {
    if (Thread.currentThread().getName().startsWith(PreviewFill.WORKER_PREFIX)) {
      fillReads.incrementAndGet();
      reading.countDown();
      try {
        permits.acquire();
      } catch (InterruptedException e) {
        throw new IOException("interrupted", e);
      }
    }
    inner.read(level, time, channel, min, size, out);
  }
}
