package org.leversc.fiji.render;

import java.util.List;
import org.leversc.fiji.volume.multires.BrickGrid;
import org.leversc.fiji.volume.multires.BrickKey;

/** PROVISIONAL stand-in for engineer C's class, replaced at merge. */
public final class BrickSelection {
  public record Result(List<BrickKey> keys, int samplingLevel) {}

  public static Result select(Scene scene, BrickGrid grid, long gpuBudget) {
    throw new UnsupportedOperationException();
  }
}
