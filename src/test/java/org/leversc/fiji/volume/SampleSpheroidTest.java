package org.leversc.fiji.volume;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

class SampleSpheroidTest {

  @Test
  void isDeterministic() {
    Volume a = VolumeLoader.load(new SampleSpheroid(48, 48, 24));
    Volume b = VolumeLoader.load(new SampleSpheroid(48, 48, 24));
    assertArrayEquals(a.groupShorts(0, 0), b.groupShorts(0, 0));
  }

  @Test
  void hasPositiveCoresAndNegativeRimsInsideASphere() {
    Volume v = VolumeLoader.load(new SampleSpheroid(64, 64, 32));
    assertEquals(2, v.channels());
    long pos = 0;
    long neg = 0;
    long both = 0;
    long outside = 0;
    for (int z = 0; z < 32; z++) {
      for (int y = 0; y < 64; y++) {
        for (int x = 0; x < 64; x++) {
          double p = v.value(0, 0, x, y, z);
          double n = v.value(0, 1, x, y, z);
          pos += p > 0.1 ? 1 : 0;
          neg += n > 0.1 ? 1 : 0;
          both += p > 0 && n > 0 ? 1 : 0;
          double dx = (x + 0.5) / 64 - 0.5;
          double dy = (y + 0.5) / 64 - 0.5;
          double dz = (z + 0.5) / 32 - 0.5;
          if (Math.sqrt(dx * dx + dy * dy + dz * dz) > 0.49 && p + n > 0.05) {
            outside++;
          }
        }
      }
    }
    long total = 64L * 64 * 32;
    assertTrue(pos > total / 50, "nucleus cores present: " + pos);
    assertTrue(neg > total / 50, "rims present: " + neg);
    assertEquals(0, both, "a voxel is either a positive or a negative response");
    assertEquals(0, outside, "nothing outside the spheroid");
  }
}
