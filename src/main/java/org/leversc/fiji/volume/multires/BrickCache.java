package org.leversc.fiji.volume.multires;

import java.util.List;
import java.util.function.Consumer;

/** PROVISIONAL stand-in for engineer B's class, replaced at merge. */
public final class BrickCache {
  public Brick peek(BrickKey k) {
    throw new UnsupportedOperationException();
  }

  public void request(List<BrickKey> nearestFirst) {}

  public boolean failed(BrickKey k) {
    return false;
  }

  public void addListener(Consumer<BrickKey> l) {}

  public void removeListener(Consumer<BrickKey> l) {}
}
