package org.leversc.fiji.math;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

class TransferFunctionTest {

  @Test
  void passesThroughDarkMidpointAndBright() {
    for (double m = 0; m <= 1.0001; m += 0.05) {
      double dark = 0.2;
      double bright = 0.7;
      assertEquals(0, TransferFunction.intensity(dark, dark, m, bright), 1e-12);
      assertEquals(m, TransferFunction.intensity(0.45, dark, m, bright), 1e-12, "m=" + m);
      assertEquals(1, TransferFunction.intensity(bright, dark, m, bright), 1e-12);
    }
  }

  @Test
  void isMonotonicForEveryMediumInZeroOne() {
    for (double m = 0; m <= 1.0001; m += 0.01) {
      double prev = -1;
      for (double v = 0; v <= 1; v += 0.001) {
        double i = TransferFunction.intensity(v, 0.1, m, 0.9);
        assertTrue(i >= prev, "not monotonic at m=" + m + " v=" + v);
        assertTrue(i >= 0 && i <= 1);
        prev = i;
      }
    }
  }

  @Test
  void mediumHalfIsLinearAboveConcaveBelowConvex() {
    assertEquals(0.3, TransferFunction.intensity(0.3, 0, 0.5, 1), 1e-12);
    assertTrue(TransferFunction.intensity(0.3, 0, 0.8, 1) > 0.3);
    assertTrue(TransferFunction.intensity(0.3, 0, 0.2, 1) < 0.3);
    // i = (2 - 4m) u² + (4m - 1) u at m = 0.8, u = 0.3
    assertEquals(
        (2 - 3.2) * 0.09 + (3.2 - 1) * 0.3, TransferFunction.intensity(0.3, 0, 0.8, 1), 1e-12);
  }

  @Test
  void clampsOutsideDarkAndBright() {
    assertEquals(0, TransferFunction.intensity(0.1, 0.2, 0.5, 0.6));
    assertEquals(1, TransferFunction.intensity(0.9, 0.2, 0.5, 0.6));
  }

  @Test
  void equalDarkAndBrightIsAStepAtDark() {
    assertEquals(0, TransferFunction.intensity(0.4, 0.4, 0.5, 0.4));
    assertEquals(1, TransferFunction.intensity(0.41, 0.4, 0.5, 0.4));
    assertEquals(0, TransferFunction.intensity(0.39, 0.4, 0.5, 0.4));
  }

  /** The raycaster's branch-free form, evaluated in float as the shader does. */
  private static double branchFree(double v, double dark, double medium, double bright) {
    double[] q = TransferFunction.shaderCoefficients(dark, medium, bright);
    float u = Math.max(0f, Math.min(1f, (float) v * (float) q[0] + (float) q[1]));
    return Math.max(0f, Math.min(1f, u * ((float) q[2] * u + (float) q[3])));
  }

  @Test
  void theShaderCoefficientsGiveTheSameFunctionWithoutBranches() {
    double[][] levels = {
      {0, 0.5, 1}, {0.1, 0.9, 0.6}, {0.2, 0.05, 0.3}, {0.4, 0.5, 0.4}, {0, 0, 0}
    };
    for (double[] l : levels) {
      for (int k = 0; k <= 1000; k++) {
        double v = k / 1000.0;
        double expected = TransferFunction.intensity(v, l[0], l[1], l[2]);
        assertEquals(expected, branchFree(v, l[0], l[1], l[2]), 1e-5, v + " " + l[0] + "/" + l[2]);
      }
      // At and just below dark exactly 0 (empty-space skipping relies on it), just above a step 1.
      assertEquals(0, branchFree(l[0], l[0], l[1], l[2]));
      assertEquals(0, branchFree(Math.max(0, l[0] - 1e-6), l[0], l[1], l[2]));
    }
    assertEquals(1, branchFree(0.4 + 1e-6, 0.4, 0.5, 0.4));
  }
}
