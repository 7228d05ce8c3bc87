package org.leversc.fiji.figure;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.HashSet;
import java.util.Set;
import org.junit.jupiter.api.Test;
import org.leversc.fiji.params.FigureState;
import org.leversc.fiji.render.TestScenes;
import org.leversc.fiji.volume.Volume;

/** /pick on a label channel gives the id at the voxel (SPEC §4 "Label channels"). */
class PickLabelsTest {

  private static FigureState labelled(Volume v) {
    FigureState s = FigureState.of(v);
    return s.withChannel(1, s.render().get(1).withLabels(true));
  }

  @Test
  void aPickGivesTheExactIdFromEitherStorage() {
    // The same ids (up to 210), stored exactly at 16 bits and quantized at 8.
    Volume exact = TestScenes.labelled(16, true);
    Volume quantized = TestScenes.labelled(8, true);
    assertTrue(exact.isExact(1) && !quantized.isExact(1));
    FigureState a = labelled(exact);
    FigureState b = labelled(quantized);
    Set<Double> ids = new HashSet<>();
    for (int j = 0; j < 48; j += 3) {
      for (int i = 0; i < 64; i += 3) {
        PickResult p = PickResult.of(a, null, 64, 48, i + 0.5, j + 0.5);
        PickResult q = PickResult.of(b, null, 64, 48, i + 0.5, j + 0.5);
        if (p.raw() == null) {
          continue;
        }
        int[] v = p.voxel();
        double id = exact.sourceValue(0, 1, v[0], v[1], v[2]);
        assertEquals(id, Math.rint(id), "stored exactly");
        assertEquals(id, p.raw()[1], 0.0, "pixel " + i + ", " + j);
        assertEquals(id, q.raw()[1], 0.0, "pixel " + i + ", " + j + " from 8 bits");
        ids.add(id);
      }
    }
    assertTrue(ids.size() > 5, ids + " ids picked");
  }
}
