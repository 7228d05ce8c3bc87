package org.leversc.fiji.http;

import java.util.concurrent.atomic.AtomicLong;

/**
 * The memory a server lets unfinished uploads hold (SPEC §6: memory is committed only as data
 * arrives). Each upload reserves what it allocates before allocating it and gives it back when it
 * ends, whether it became the image shown or was refused; a reservation beyond the cap is refused
 * with 503, so a few stalled uploads cannot take the heap that the figure needs.
 */
final class UploadBudget {

  private final long cap;
  private final AtomicLong held = new AtomicLong();

  UploadBudget(long cap) {
    if (cap < 1) {
      throw new IllegalArgumentException("cap must be ≥ 1");
    }
    this.cap = cap;
  }

  /** Half of the JVM's heap limit. */
  static UploadBudget ofHeapShare() {
    return new UploadBudget(Math.max(64L << 20, Runtime.getRuntime().maxMemory() / 2));
  }

  /** Bytes held now by unfinished uploads. */
  long held() {
    return held.get();
  }

  /** One upload's reservations, released together. */
  final class Lease implements AutoCloseable {
    private long mine;

    /**
     * Reserves {@code bytes} before they are allocated.
     *
     * @throws HttpError 503 where the cap would be exceeded
     */
    void reserve(long bytes) {
      while (true) {
        long h = held.get();
        if (h + bytes > cap) {
          throw new HttpError(
              503,
              String.format(
                  "the server holds %d MiB for unfinished uploads and allows %d MiB; this one"
                      + " needs %d MiB more: retry when other uploads have finished",
                  h >> 20, cap >> 20, (bytes + (1 << 20) - 1) >> 20));
        }
        if (held.compareAndSet(h, h + bytes)) {
          mine += bytes;
          return;
        }
      }
    }

    /** Gives back part of what this lease holds (staging freed as data moves on). */
    void release(long bytes) {
      long b = Math.min(bytes, mine);
      mine -= b;
      held.addAndGet(-b);
    }

    @Override
    public void close() {
      held.addAndGet(-mine);
      mine = 0;
    }
  }

  Lease lease() {
    return new Lease();
  }
}
