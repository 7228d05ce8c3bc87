package org.leversc.fiji.figure;

/**
 * Keeps drag previews coming at a set rate (SPEC §8, the window and the browser view alike): given
 * how long each preview took, it picks the next preview's resolution and sample step so that its
 * time meets the budget, whatever the volume and the machine. Pure logic, no clock: the caller
 * reports each preview's time.
 *
 * <p>A frame's time is taken to grow with its work, pixels × samples a ray, that is {@code scale² ·
 * stepFactor} of the full frame (scale: the fraction of each side drawn; stepFactor: the fraction
 * of the view's sample rate kept). Each preview's time gives the cost of the full frame's work; the
 * next preview takes the work that cost fits in the budget, coarsening at once when a preview was
 * late and refining by at most half again a frame, so that one quick frame does not swing it back.
 * Resolution goes first, down to {@link #STEP_FROM_SCALE} of each side; below that the sample step
 * grows too (to {@link #MIN_STEP_FACTOR} of the rate), then resolution again down to {@link
 * #MIN_SCALE}.
 */
final class PreviewBudget {

  /** Previews a second while the user drags, unless set otherwise. */
  static final double DEFAULT_RATE = 15;

  /** The coarsest preview: this fraction of each side. */
  static final double MIN_SCALE = 1.0 / 16;

  /** Below this scale the sample step grows before the resolution falls further. */
  static final double STEP_FROM_SCALE = 0.5;

  /** The fewest samples a preview keeps: this fraction of the view's sample rate. */
  static final double MIN_STEP_FACTOR = 0.25;

  /** The most a preview's work grows from one frame to the next. */
  private static final double MAX_GROWTH = 1.5;

  /** The share of the budget aimed at, leaving room for what a frame's time does not count. */
  private static final double AIM = 0.8;

  private double budgetMs = 1000 / DEFAULT_RATE;
  private double work = STEP_FROM_SCALE * STEP_FROM_SCALE; // half of each side, the old default

  /** Sets the previews a second to aim at. */
  void setRate(double perSecond) {
    if (!(perSecond > 0 && perSecond <= 1000)) {
      throw new IllegalArgumentException("preview rate must be in (0, 1000], got " + perSecond);
    }
    budgetMs = 1000 / perSecond;
  }

  double rate() {
    return 1000 / budgetMs;
  }

  /** The time one preview may take, in milliseconds. */
  double budgetMs() {
    return budgetMs;
  }

  /** The fraction of each side of the view the next preview draws, {@link #MIN_SCALE}…1. */
  double scale() {
    if (work >= STEP_FROM_SCALE * STEP_FROM_SCALE) {
      return Math.sqrt(work);
    }
    double floor = STEP_FROM_SCALE * STEP_FROM_SCALE * MIN_STEP_FACTOR;
    return work >= floor ? STEP_FROM_SCALE : Math.sqrt(work / MIN_STEP_FACTOR);
  }

  /** The fraction of the view's sample rate the next preview keeps, {@link #MIN_STEP_FACTOR}…1. */
  double stepFactor() {
    double s = scale();
    return Math.max(MIN_STEP_FACTOR, Math.min(1, work / (s * s)));
  }

  /**
   * A preview drawn at {@code scale} and {@code stepFactor} took {@code ms}: the next one's work is
   * what fits the budget at that cost.
   */
  void drawn(double scale, double stepFactor, double ms) {
    double done = scale * scale * stepFactor;
    double fullMs = Math.max(ms, 0.01) / done; // what the whole frame's work would take
    double fits = AIM * budgetMs / fullMs;
    double next = Math.min(fits, done * MAX_GROWTH);
    double least = MIN_SCALE * MIN_SCALE * MIN_STEP_FACTOR;
    work = Math.max(least, Math.min(1, next));
  }
}
