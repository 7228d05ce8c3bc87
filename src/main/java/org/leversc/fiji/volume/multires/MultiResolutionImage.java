package org.leversc.fiji.volume.multires;

import java.util.List;
import org.leversc.fiji.volume.Volume;

/** PROVISIONAL stand-in for engineer B's class, replaced at merge. */
public final class MultiResolutionImage implements AutoCloseable {
  public MultiResolutionSource source() {
    throw new UnsupportedOperationException();
  }

  public BrickGrid grid() {
    throw new UnsupportedOperationException();
  }

  public Volume volume() {
    throw new UnsupportedOperationException();
  }

  public BrickCache cache() {
    throw new UnsupportedOperationException();
  }

  public List<int[]> resolutionLevels() {
    throw new UnsupportedOperationException();
  }

  public double raw(int time, int channel, int x, int y, int z) {
    throw new UnsupportedOperationException();
  }

  public List<String> errors() {
    throw new UnsupportedOperationException();
  }

  public CacheBudgets budgets() {
    throw new UnsupportedOperationException();
  }

  @Override
  public void close() {}
}
