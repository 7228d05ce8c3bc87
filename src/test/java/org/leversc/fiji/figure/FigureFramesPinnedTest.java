package org.leversc.fiji.figure;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.nio.ByteBuffer;
import java.security.MessageDigest;
import java.util.HexFormat;
import org.junit.jupiter.api.Test;
import org.leversc.fiji.params.ClipMode;
import org.leversc.fiji.params.UiElement;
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
      f.model()
          .update(
              s ->
                  s.withUi(
                      s.ui()
                          .withShown(UiElement.SCALE_BAR, false)
                          .withShown(UiElement.AXES, false)));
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
                    .withClipMode(ClipMode.BEHIND_PLANE),
            0.4));
  }

  @Test
  void sliceOnColouredBackground() throws Exception {
    check(
        2,
        frameOf(
            v ->
                TestScenes.rotated(v, 0, 1, 0, 60)
                    .withClipMode(ClipMode.SLICE)
                    .withBgColor(new double[] {0.2, 0.1, 0.3})
                    .withSampleRate(1.5),
            0.8));
  }

  private static void check(int i, String hash) {
    assertEquals(PINNED[i], hash, "frame " + i + " changed");
  }

  /**
   * Hashes of the frames: pinned before the figure state was refactored (issue 11, unchanged by
   * it), then again when the sample's float data came to be stored at 16 bits by default (issue 13;
   * forced to 8 bits, the earlier hashes still held).
   */
  static final String[] PINNED = {
    "b93fb5d09653a2b8aec6cc490dbc731346cffd94a88f835079d626c8189f0664",
    "788ac35e4c44aeb3da2b09775275b006c0e1cfe9a53d3e33cfd1165c3a04262f",
    "d9395173a4e7253274d9858fc14ecca05dc4f09713ca72f18e98c2578b14e28b"
  };
}
