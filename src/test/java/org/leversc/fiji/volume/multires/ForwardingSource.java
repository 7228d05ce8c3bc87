package org.leversc.fiji.volume.multires;

import java.io.IOException;

/**
 * A source that forwards everything to another, for tests that change how some reads behave (hold
 * them, count them, fail them) by overriding {@link #read}.
 */
public abstract class ForwardingSource implements MultiResolutionSource {

  /** The source forwarded to. */
  protected final MultiResolutionSource inner;

  protected ForwardingSource(MultiResolutionSource inner) {
    this.inner = inner;
  }

  @Override
  public SourceMetadata sourceMetadata() {
    return inner.sourceMetadata();
  }

  @Override
  public void read(int level, int time, int channel, int[] min, int[] size, float[] out)
      throws IOException {
    inner.read(level, time, channel, min, size, out);
  }

  @Override
  public void close() {
    inner.close();
  }
}
