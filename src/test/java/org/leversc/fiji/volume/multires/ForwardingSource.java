package org.leversc.fiji.volume.multires;

import java.io.IOException;
import java.util.List;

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
  public String title() {
    return inner.title();
  }

  @Override
  public int levels() {
    return inner.levels();
  }

  @Override
  public int[] dims(int level) {
    return inner.dims(level);
  }

  @Override
  public double[] voxelSize(int level) {
    return inner.voxelSize(level);
  }

  @Override
  public int channels() {
    return inner.channels();
  }

  @Override
  public int frames() {
    return inner.frames();
  }

  @Override
  public List<SourceChannel> channelInfo() {
    return inner.channelInfo();
  }

  @Override
  public boolean integer() {
    return inner.integer();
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
