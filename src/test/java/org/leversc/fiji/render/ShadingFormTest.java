package org.leversc.fiji.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import java.util.function.UnaryOperator;
import org.junit.jupiter.api.Test;
import org.leversc.fiji.params.ChannelParams;
import org.leversc.fiji.render.ShadingForm.Compositing;
import org.leversc.fiji.render.ShadingForm.Transfer;

class ShadingFormTest {

  private static final double[] RED = {1, 0, 0};
  private static final double[] GREEN = {0, 1, 0};
  private static final double[] YELLOW = {1, 1, 0};

  /** The form of a scene of the given channel count, its channels changed by edit. */
  private static ShadingForm form(int channels, UnaryOperator<List<ChannelParams>> edit) {
    Scene s = TestScenes.scene(TestScenes.blobs(channels, 8), 16, 16);
    return ShadingForm.of(new RaySetup(s.withChannels(edit.apply(new ArrayList<>(s.channels())))));
  }

  private static List<ChannelParams> set(List<ChannelParams> ch, int c, ChannelParams p) {
    ch.set(c, p);
    return ch;
  }

  @Test
  void aSingleChannelTelescopesToItsColour() {
    ShadingForm f = form(1, ch -> ch);
    assertEquals(Compositing.ONE_COLOUR, f.compositing());
    assertEquals(0, f.colourChannel());
  }

  @Test
  void oneVisibleChannelOfSeveralTelescopesToThatChannelsColour() {
    ShadingForm f =
        form(
            3,
            ch -> {
              set(ch, 0, ch.get(0).withVisible(false));
              return set(ch, 2, ch.get(2).withAlpha(0));
            });
    assertEquals(Compositing.ONE_COLOUR, f.compositing());
    assertEquals(1, f.colourChannel());
  }

  @Test
  void aSingleChannelAtVeryHighSampleRatesKeepsPerSampleCorrection() {
    // Its product of transparencies would underflow a float before the ray stops.
    assertEquals(Compositing.ONE_COLOUR, formAt(16, 1, ch -> ch).compositing());
    assertEquals(Compositing.WEIGHTS, formAt(24, 1, ch -> ch).compositing());
  }

  /** The compositing of two channels of the given colours and opacities. */
  private static Compositing twoChannels(double[] c0, double a0, double[] c1, double a1) {
    return form(
            2,
            ch -> {
              set(ch, 0, ch.get(0).withColor(c0).withAlpha(a0));
              return set(ch, 1, ch.get(1).withColor(c1).withAlpha(a1));
            })
        .compositing();
  }

  @Test
  void channelsWhoseColoursCannotSaturateAccumulateWeights() {
    assertEquals(Compositing.WEIGHTS, twoChannels(RED, 1, GREEN, 1));
  }

  @Test
  void colourSumsAboveOneKeepTheClampOfTheGeneralForm() {
    // Red at 0.6 and yellow at 0.5: the red components sum to 1.1, so C_s may be clamped.
    assertEquals(Compositing.GENERAL, twoChannels(RED, 0.6, YELLOW, 0.5));
    // The same colours fainter cannot saturate.
    assertEquals(Compositing.WEIGHTS, twoChannels(RED, 0.5, YELLOW, 0.5));
  }

  @Test
  void moreThanOneTextureOfChannelsIsComposedInTheGeneralForm() {
    ShadingForm f = form(5, ch -> ch.stream().map(p -> p.withAlpha(0.01)).toList());
    assertEquals(Compositing.GENERAL, f.compositing());
  }

  @Test
  void theTransferFunctionIsSimplifiedOnlyWhereTheResultStaysTheSame() {
    assertEquals(Transfer.MONOTONE, form(2, ch -> ch).transfer(), "the scenes' medium 0.6");
    assertEquals(Transfer.LINEAR, levels(0.1, 0.5, 0.6));
    assertEquals(Transfer.MONOTONE, levels(0.1, 0.25, 0.6));
    assertEquals(Transfer.MONOTONE, levels(0.1, 0.75, 0.6));
    assertEquals(Transfer.CLAMPED, levels(0.1, 0.8, 0.6));
    assertEquals(Transfer.CLAMPED, levels(0.1, 0.2, 0.6));
    // A step (dark = bright) is 0 or 1 whatever medium says, but keeps its opacity apart.
    assertEquals(Transfer.MONOTONE, levels(0.3, 0.9, 0.3));
    assertEquals(Transfer.MONOTONE, levels(0.3, 0.5, 0.3));
    // A hidden channel's transfer function does not matter; a visible one's does.
    assertEquals(
        Transfer.MONOTONE,
        form(2, ch -> set(ch, 1, ch.get(1).withLevels(0.1, 0.95, 0.6).withVisible(false)))
            .transfer());
    assertEquals(
        Transfer.CLAMPED,
        form(2, ch -> set(ch, 1, ch.get(1).withLevels(0.1, 0.95, 0.6))).transfer());
    assertEquals(
        Transfer.MONOTONE,
        form(2, ch -> set(ch, 1, ch.get(1).withLevels(0.1, 0.5, 0.6))).transfer());
  }

  @Test
  void samplesAreCorrectedByAFittedPolynomialWhereTheirOpacitiesStayBelowOne() {
    UnaryOperator<List<ChannelParams>> faint =
        ch -> new ArrayList<>(ch.stream().map(p -> p.withAlpha(0.05)).toList());
    assertTrue(formAt(1.25, 2, faint).correctionDegree() > 0);
    // No correction at sampleRate 1, none per sample where one colour telescopes.
    assertNull(formAt(1, 2, faint).correction());
    assertNull(formAt(1.25, 1, faint).correction());
    // A channel of opacity 1 can make a sample opaque: the power.
    assertNull(formAt(1.25, 2, ch -> set(ch, 0, ch.get(0).withAlpha(1))).correction());
    // Hidden channels do not count towards the largest opacity.
    assertTrue(
        formAt(1.25, 3, ch -> set(faint.apply(ch), 2, ch.get(2).withAlpha(1).withVisible(false)))
                .correctionDegree()
            > 0);
  }

  private static ShadingForm formAt(
      double sampleRate, int channels, UnaryOperator<List<ChannelParams>> edit) {
    Scene s = TestScenes.scene(TestScenes.blobs(channels, 8), 16, 16);
    s = s.withView(s.view().withSampleRate(sampleRate));
    return ShadingForm.of(new RaySetup(s.withChannels(edit.apply(new ArrayList<>(s.channels())))));
  }

  private static Transfer levels(double dark, double medium, double bright) {
    return form(1, ch -> set(ch, 0, ch.get(0).withLevels(dark, medium, bright))).transfer();
  }
}
