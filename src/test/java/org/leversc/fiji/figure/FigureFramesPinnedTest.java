package org.leversc.fiji.figure;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.nio.ByteBuffer;
import java.security.MessageDigest;
import java.util.HexFormat;
import org.junit.jupiter.api.Test;
import org.leversc.fiji.params.ViewParams;
import org.leversc.fiji.render.CpuRenderer;
import org.leversc.fiji.render.Frame;
import org.leversc.fiji.render.TestScenes;
import org.leversc.fiji.volume.SampleSpheroid;

/**
 * Frames a figure draws for a few fixed states, pinned by hash: the figure's plumbing (state,
 * scene, scheduler) may change, the pixels it produces from the same parameters may not.
 */
class FigureFramesPinnedTest {

  private static String hash(Frame f) throws Exception {
    ByteBuffer b = ByteBuffer.allocate(f.rgb().length * 4 + 8);
    b.putInt(f.width()).putInt(f.height());
    for (int p : f.rgb()) {
      b.putInt(p);
    }
    return HexFormat.of().formatHex(MessageDigest.getInstance("SHA-256").digest(b.array()));
  }

  private static String frameOf(java.util.function.UnaryOperator<ViewParams> view, double alpha)
      throws Exception {
    try (Figure f = new Figure(9, "pinned", new CpuRenderer(2), 48, 36, s -> {})) {
      f.show(new SampleSpheroid());
      // The pinned frames are the renderer's: the 2-D overlays (drawn after it) are off.
      f.model().update(s -> s.withUi(s.ui().with("scaleBar", "none").with("axes", "none")));
      PinnedEdits.apply(f, view, alpha);
      return hash(f.capture());
    }
  }

  @Test
  void defaultViewOfTheSample() throws Exception {
    check(0, frameOf(v -> v, 1));
  }

  @Test
  void rotatedZoomedBehindPlaneTranslucent() throws Exception {
    check(
        1,
        frameOf(
            v ->
                TestScenes.rotated(v, 1, 2, 0, 35)
                    .withZoom(0.3)
                    .withPan(0.05, -0.1)
                    .withClipMode(ViewParams.CLIP_BEHIND_PLANE),
            0.4));
  }

  @Test
  void sliceOnColouredBackground() throws Exception {
    check(
        2,
        frameOf(
            v ->
                TestScenes.rotated(v, 0, 1, 0, 60)
                    .withClipMode(ViewParams.CLIP_SLICE)
                    .withBgColor(new double[] {0.2, 0.1, 0.3})
                    .withSampleRate(1.5),
            0.8));
  }

  private static void check(int i, String hash) {
    assertEquals(PINNED[i], hash, "frame " + i + " changed");
  }

  /** Hashes of the frames drawn before the figure state was refactored (issue 11). */
  static final String[] PINNED = {
    "617879a35a7f4df50a75775bfd5b2baa088ca22f6c2f0af45faa1f35655daa49",
    "aa795aa03cdebb3ccc160ebe8fe6b59f330c4f12c3522380000907acd54ca709",
    "3a0f1fc8c84e6cb859c05cd44e5b859f514f649d1f2f719de3d1d65c2be33131"
  };
}
