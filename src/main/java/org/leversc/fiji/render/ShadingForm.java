package org.leversc.fiji.render;

import org.leversc.fiji.math.OpacityCorrection;

/**
 * How a frame's samples may be composited, decided from its channels' parameters: exact rewrites of
 * SPEC §4's per-sample formulas that hold for these parameters and cost less per sample. The GL
 * raycaster compiles one program per form (its {@code FORM}, {@code TRANSFER} and {@code
 * CORRECTION_DEGREE}); every form draws the frame the formulas define, and the CPU reference keeps
 * the formulas as written.
 *
 * @param compositing how colour is accumulated along a ray
 * @param colourChannel for {@link Compositing#ONE_COLOUR}: the channel with any opacity (0 where
 *     none has)
 * @param transfer how the transfer functions of the channels with any opacity may be evaluated
 * @param correction where samples are corrected for the step one by one (sampleRate ≠ 1, not {@link
 *     Compositing#ONE_COLOUR}): the coefficients of {@link OpacityCorrection#fit} for the frame's
 *     largest sample opacity, or null for the power itself (or no correction)
 * @param mapped whether some channel has a colour map other than solid or a gamma other than 1 (the
 *     define {@code COLOR_MAPS}): then the intensities are evaluated without the opacity folded in,
 *     raised to their gamma and coloured by their maps, composited {@link Compositing#GENERAL}ly
 * @param labels the number of label channels with any opacity (the define {@code LABELS}), drawn as
 *     surfaces in front of each sample's intensities; frames with any are composited {@link
 *     Compositing#GENERAL}ly
 */
public record ShadingForm(
    Compositing compositing,
    int colourChannel,
    Transfer transfer,
    float[] correction,
    boolean mapped,
    int labels) {

  /** A form without a fitted correction. */
  public ShadingForm(Compositing compositing, int colourChannel, Transfer transfer) {
    this(compositing, colourChannel, transfer, null);
  }

  /** A form of solid colours, gamma 1 and no label channels. */
  public ShadingForm(
      Compositing compositing, int colourChannel, Transfer transfer, float[] correction) {
    this(compositing, colourChannel, transfer, correction, false, 0);
  }

  /** The degree of the fitted correction, 0 where there is none. */
  public int correctionDegree() {
    return correction == null ? 0 : correction.length - 1;
  }

  /** Ways to evaluate the transfer function (SPEC §4), each exact where {@link #of} chooses it. */
  public enum Transfer {
    /** As written: u clamped to [0, 1], the quadratic clamped to [0, 1]. */
    CLAMPED,
    /**
     * Medium in [1/4, 3/4] or a step (dark ≥ bright): the quadratic rises from 0 at u = 0 to 1 at u
     * = 1 (its slope is 4m − 1 ≥ 0 at 0 and 3 − 4m ≥ 0 at 1), so its clamp never acts.
     */
    MONOTONE,
    /**
     * Medium 0.5 and dark < bright: i = clamp(u, 0, 1), so alpha·i = clamp(alpha·u, 0, alpha), one
     * multiply-add and a clamp with the opacity folded into the coefficients.
     */
    LINEAR
  }

  /** Ways to accumulate a ray's colour, each exact where {@link #of} chooses it. */
  public enum Compositing {
    /** SPEC §4 as written: C and A sample by sample. */
    GENERAL,
    /**
     * At most one channel with any opacity: every sample's C_s is colour·A_s (colour and opacity at
     * most 1, so the clamp never acts), so the colour of a run of samples is colour·(1 − T) and
     * only Π(1 − A_s) is kept per sample; the opacity correction then applies to the product once.
     */
    ONE_COLOUR,
    /**
     * At most four channels (one texture) whose colours times opacities sum to at most 1 in each
     * component, so that the clamp of C_s never acts: C = Σ_c colour_c · W_c with W_c the sum over
     * the samples of their weight times alpha_c·i_c, one sum per channel instead of three colour
     * components.
     */
    WEIGHTS
  }

  /**
   * The highest sample rate composited as {@link Compositing#ONE_COLOUR}: its product of
   * transparencies runs down to (1 − 0.99)^sampleRate before the ray stops, which must stay a
   * normal float (above 2^−126; 0.01^16 ≈ 1e−32) lest it underflow to 0 and the correction of 0
   * make the ray opaque.
   */
  public static final double MAX_ONE_COLOUR_RATE = 16;

  /** The cheapest exact form for the frame's channels. */
  public static ShadingForm of(RaySetup s) {
    int opaque = 0;
    int colourChannel = 0;
    boolean monotone = true;
    boolean linear = true;
    double[] colourSum = new double[3];
    double transparency = 1; // the least 1 − A_s of any sample: Π(1 − alpha_c)
    for (int c = 0; c < s.channels; c++) {
      if (!s.intensity(c)) {
        continue; // hidden, fully transparent or labels: adds no intensity whatever its parameters
      }
      opaque++;
      colourChannel = c;
      transparency *= 1 - s.alpha[c];
      boolean step = s.bright[c] <= s.dark[c];
      monotone &= step || (s.medium[c] >= 0.25 && s.medium[c] <= 0.75);
      // Not a step: folding the opacity into its scale of 2^100 would round dark·scale, and
      // v = dark could then come out on the wrong side.
      linear &= !step && s.medium[c] == 0.5;
      for (int k = 0; k < 3; k++) {
        colourSum[k] += s.color[c][k] * s.alpha[c];
      }
    }
    Compositing compositing;
    if (s.mapped || s.labelChannels > 0) {
      // A map's colour varies from sample to sample, and label surfaces lie between the samples'
      // intensities: neither the one colour's telescoping sum nor the weights hold.
      compositing = Compositing.GENERAL;
      colourChannel = 0;
    } else if (opaque <= 1 && s.sampleRate <= MAX_ONE_COLOUR_RATE) {
      compositing = Compositing.ONE_COLOUR;
    } else if (s.channels <= 4 && colourSum[0] <= 1 && colourSum[1] <= 1 && colourSum[2] <= 1) {
      compositing = Compositing.WEIGHTS;
    } else {
      compositing = Compositing.GENERAL;
      colourChannel = 0;
    }
    // The map path evaluates i itself (the opacity is not folded into its coefficients).
    Transfer transfer =
        s.mapped
            ? Transfer.CLAMPED
            : linear ? Transfer.LINEAR : monotone ? Transfer.MONOTONE : Transfer.CLAMPED;
    float[] correction =
        s.sampleRate != 1 && !s.mip && compositing != Compositing.ONE_COLOUR
            ? OpacityCorrection.fit(1 / s.sampleRate, 1 - transparency)
            : null;
    return new ShadingForm(
        compositing, colourChannel, transfer, correction, s.mapped, s.labelChannels);
  }
}
