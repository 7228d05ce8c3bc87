package org.leversc.fiji.figure;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

/** The preview budget as pure logic: given each preview's time, the next preview's size. */
class PreviewBudgetTest {

  /** A machine where the full frame's work takes {@code fullMs}: a preview's time for its work. */
  private static double time(PreviewBudget b, double fullMs) {
    return fullMs * b.scale() * b.scale() * b.stepFactor();
  }

  /** Runs the budget against a machine for some frames; returns the last preview's time. */
  private static double settle(PreviewBudget b, double fullMs, int frames) {
    double ms = 0;
    for (int i = 0; i < frames; i++) {
      ms = time(b, fullMs);
      b.drawn(b.scale(), b.stepFactor(), ms);
    }
    return ms;
  }

  @Test
  void previewsMeetTheBudgetWhateverTheFrameCosts() {
    for (double fullMs : new double[] {5, 50, 200, 1000, 3000}) {
      PreviewBudget b = new PreviewBudget();
      double ms = settle(b, fullMs, 30);
      assertTrue(ms <= b.budgetMs(), fullMs + " ms frames: previews of " + ms + " ms");
      if (fullMs * 0.25 * 0.25 * PreviewBudget.MIN_STEP_FACTOR < 0.8 * b.budgetMs()) {
        assertTrue(ms >= 0.5 * b.budgetMs() || b.scale() == 1, "uses the budget: " + ms);
      }
    }
  }

  @Test
  void cheapFramesPreviewAtFullDetailAndCostlyOnesCoarsenResolutionThenStep() {
    PreviewBudget b = new PreviewBudget();
    settle(b, 10, 30);
    assertEquals(1, b.scale(), 1e-9, "a 10 ms frame needs no coarsening");
    assertEquals(1, b.stepFactor(), 1e-9);
    b = new PreviewBudget();
    settle(b, 200, 30); // fits at about a quarter of the pixels
    assertTrue(b.scale() >= 0.5 && b.scale() < 0.6, "resolution first: " + b.scale());
    assertEquals(1, b.stepFactor(), 1e-9, "the step is kept while resolution suffices");
    b = new PreviewBudget();
    settle(b, 600, 30);
    assertEquals(0.5, b.scale(), 1e-9, "then the step grows at half resolution");
    assertTrue(b.stepFactor() < 1 && b.stepFactor() >= PreviewBudget.MIN_STEP_FACTOR);
    b = new PreviewBudget();
    settle(b, 1e6, 60);
    assertEquals(PreviewBudget.MIN_SCALE, b.scale(), 1e-9, "never coarser than the floor");
    assertEquals(PreviewBudget.MIN_STEP_FACTOR, b.stepFactor(), 1e-9);
  }

  @Test
  void aLatePreviewCoarsensAtOnceAndAQuickOneRefinesGradually() {
    PreviewBudget b = new PreviewBudget();
    settle(b, 200, 30);
    double work = b.scale() * b.scale() * b.stepFactor();
    b.drawn(b.scale(), b.stepFactor(), 4 * b.budgetMs()); // the machine got busy
    double late = b.scale() * b.scale() * b.stepFactor();
    assertTrue(late < 0.3 * work, "coarsened at once: " + work + " → " + late);
    b.drawn(b.scale(), b.stepFactor(), 0.01); // one very quick frame
    double quick = b.scale() * b.scale() * b.stepFactor();
    assertEquals(1.5 * late, quick, 1e-9, "refines by at most half again a frame");
  }

  @Test
  void theRateIsSetAndChecked() {
    PreviewBudget b = new PreviewBudget();
    assertEquals(15, b.rate(), 1e-9);
    b.setRate(30);
    assertEquals(1000 / 30.0, b.budgetMs(), 1e-9);
    double ms = settle(b, 400, 30);
    assertTrue(ms <= 1000 / 30.0, "previews of " + ms + " ms at 30 a second");
    assertThrows(IllegalArgumentException.class, () -> b.setRate(0));
  }
}
