package org.leversc.fiji.math;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Random;
import org.junit.jupiter.api.Test;

class OpacityCorrectionTest {

  @Test
  void theRatioTimesTheOpacityIsSpecSection4sCorrectedOpacity() {
    for (double k : new double[] {0.8, 0.4, 2.5, 1 / 64.0, 7}) {
      for (double a : new double[] {1e-6, 0.01, 0.3, 0.75, 0.999, 1}) {
        double corrected = 1 - Math.pow(1 - a, k);
        assertEquals(corrected, a * OpacityCorrection.ratio(k, a), 1e-12 * Math.max(1, k));
      }
      // A transparent sample: the limit k.
      assertEquals(k, OpacityCorrection.ratio(k, 0));
      assertEquals(k, OpacityCorrection.ratio(k, 1e-12), 1e-9 * k);
    }
  }

  @Test
  void aFitMatchesTheCorrectionToFloatPrecisionWhereverItIsUsed() {
    // Checked at points of its own (not those the fit was checked at), in float as the shader
    // evaluates it: the corrected opacity A' = A·g(A) and the weight g(A) both.
    Random rnd = new Random(3);
    int fits = 0;
    for (double rate : new double[] {1.25, 2.5, 0.4, 1.6, 8, 0.9}) {
      double k = 1 / rate;
      for (double aMax : new double[] {0.001, 0.04, 0.15, 0.3, 0.5, 0.7}) {
        float[] c = OpacityCorrection.fit(k, aMax);
        if (c == null) {
          continue;
        }
        fits++;
        for (int i = 0; i < 2000; i++) {
          double a = aMax * rnd.nextDouble();
          double g = OpacityCorrection.ratio(k, a);
          double fitted = OpacityCorrection.evaluate(c, (float) a);
          assertEquals(g, fitted, 1e-6 * g, "rate " + rate + ", aMax " + aMax + ", a " + a);
          assertEquals(1 - Math.pow(1 - a, k), a * fitted, 1e-6, "A' at " + a);
        }
      }
    }
    assertTrue(fits >= 30, "most of these frames get a fit: " + fits);
  }

  @Test
  void nearlyOpaqueSamplesKeepThePower() {
    // g has its singularity at A = 1: no polynomial of these degrees follows it there.
    assertNull(OpacityCorrection.fit(0.8, 1));
    assertNull(OpacityCorrection.fit(0.8, 0.99));
    assertNull(OpacityCorrection.fit(0.8, Double.NaN));
    assertNotNull(OpacityCorrection.fit(0.8, 0.3));
  }

  @Test
  void theDegreeGrowsWithTheRangeOfOpacities() {
    int previous = 0;
    for (double aMax : new double[] {0.01, 0.1, 0.3, 0.5, 0.7}) {
      float[] c = OpacityCorrection.fit(0.8, aMax);
      assertNotNull(c, "aMax " + aMax);
      assertTrue(c.length - 1 >= previous, "aMax " + aMax + ": degree " + (c.length - 1));
      previous = c.length - 1;
    }
    assertTrue(previous > OpacityCorrection.DEGREES[0], "a wide range needs more than the least");
  }

  @Test
  void anIntegerExponentIsItsOwnPolynomial() {
    // sampleRate 0.5: A' = 1 − (1 − A)² = A·(2 − A).
    float[] c = OpacityCorrection.fit(2, 0.9);
    assertNotNull(c);
    assertEquals(OpacityCorrection.DEGREES[0] + 1, c.length);
    float[] expected = new float[c.length];
    expected[0] = 2;
    expected[1] = -1;
    assertArrayEquals(expected, c, 1e-5f);
  }
}
