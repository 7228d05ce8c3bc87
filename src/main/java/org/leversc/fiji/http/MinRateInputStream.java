package org.leversc.fiji.http;

import java.io.FilterInputStream;
import java.io.IOException;
import java.io.InputStream;

/**
 * Refuses (408) a body that arrives slower than a rate, so a client trickling bytes cannot hold a
 * server thread and a body permit for long. A body gets a one-second grace, then must keep up with
 * the rate on average; the check runs only while the body is still arriving (a small body that came
 * whole never fails it, however long it waited for a thread).
 */
final class MinRateInputStream extends FilterInputStream {

  private static final long GRACE_NANOS = 1_000_000_000L;

  private final long bytesPerSecond;
  private final long start = System.nanoTime();
  private long count;

  /**
   * @param bytesPerSecond the least average rate, or 0 for none
   */
  MinRateInputStream(InputStream in, long bytesPerSecond) {
    super(in);
    this.bytesPerSecond = bytesPerSecond;
  }

  @Override
  public int read() throws IOException {
    check();
    int b = super.read();
    if (b >= 0) {
      count++;
    }
    return b;
  }

  @Override
  public int read(byte[] b, int off, int len) throws IOException {
    check();
    int n = super.read(b, off, len);
    if (n > 0) {
      count += n;
    }
    return n;
  }

  private void check() {
    if (bytesPerSecond <= 0) {
      return;
    }
    long elapsed = System.nanoTime() - start;
    if (elapsed > GRACE_NANOS && count < (double) bytesPerSecond * (elapsed - GRACE_NANOS) / 1e9) {
      throw new HttpError(
          408,
          "the request body arrives slower than "
              + bytesPerSecond
              + " bytes/s ("
              + count
              + " bytes in "
              + Math.round(elapsed / 1e6)
              + " ms)");
    }
  }
}
