package org.leversc.fiji.volume;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.HashSet;
import java.util.List;
import java.util.Set;
import org.junit.jupiter.api.Test;

/**
 * The generated nuclei visit only the voxels each nucleus reaches, and give every voxel the value
 * the search over all nuclei gives: the nearest nucleus's id inside it, 0 outside, and an interior
 * that fades to the background's 10.
 */
class SampleNucleiTest {

  /** Both channels of one voxel by the search over every nucleus, as the sample defines them. */
  private static float[] everyNucleus(SampleNuclei n, int x, int y, int z) {
    List<double[]> centres = n.centres();
    int best = -1;
    double bestD = Double.POSITIVE_INFINITY;
    for (int k = 0; k < centres.size(); k++) {
      double[] p = centres.get(k);
      double dx = (x - p[0]) / p[3];
      double dy = (y - p[1]) / p[3];
      double dz = (z - p[2]) * 2 / p[3];
      double d = dx * dx + dy * dy + dz * dz;
      if (d < bestD) {
        bestD = d;
        best = k;
      }
    }
    double texture = 0.8 + 0.2 * Math.sin(0.9 * x + 0.5 * y + 1.3 * z + best);
    return new float[] {
      (float) (10 + 200 * Math.exp(-bestD * bestD * 1.5) * texture), bestD < 1 ? best + 1 : 0
    };
  }

  @Test
  void everyVoxelHasTheValueOfTheSearchOverAllNuclei() {
    SampleNuclei n = new SampleNuclei(64, 48, 20);
    float[][] plane = new float[2][64 * 48];
    Set<Float> ids = new HashSet<>();
    for (int z = 0; z < 20; z++) {
      n.readPlane(0, 0, z, plane[0]);
      n.readPlane(0, 1, z, plane[1]);
      for (int y = 0; y < 48; y++) {
        for (int x = 0; x < 64; x++) {
          float[] want = everyNucleus(n, x, y, z);
          assertEquals(want[0], plane[0][x + 64 * y], 0f, "intensity at " + x + "," + y + "," + z);
          assertEquals(want[1], plane[1][x + 64 * y], 0f, "id at " + x + "," + y + "," + z);
          ids.add(plane[1][x + 64 * y]);
        }
      }
    }
    assertTrue(ids.size() > 10, "many nuclei are labelled: " + ids.size());
    assertTrue(ids.contains(0f), "and the background between them");
  }
}
