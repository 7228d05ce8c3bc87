package org.leversc.fiji.figure;

import java.util.Locale;

/**
 * An offscreen capture that would take longer to draw than a capture may ({@link
 * Figure#MAX_CAPTURE_RENDER_MS}), refused before it is drawn or stopped early on while it is; the
 * message names the limit and a size that fits. An {@link IllegalArgumentException}, as a size
 * beyond the renderer's limit is.
 */
public final class CaptureTooCostlyException extends IllegalArgumentException {

  private static final long serialVersionUID = 1L;

  CaptureTooCostlyException(String message) {
    super(message);
  }

  /**
   * @param ms the time the capture would take (measured or projected)
   * @param limit the time a capture may take
   * @param how how that time was found
   */
  static CaptureTooCostlyException of(int width, int height, double ms, long limit, String how) {
    // A frame's cost grows with its pixels: scale both sides to fit within the limit, with room.
    double f = Math.min(1, Math.sqrt(0.8 * limit / Math.max(ms, 1)));
    int w = Math.max(1, (int) (width * f));
    int h = Math.max(1, (int) (height * f));
    return new CaptureTooCostlyException(
        String.format(
            Locale.ROOT,
            "a %d×%d capture of this view would take about %.1f s to draw here (%s), more than the"
                + " %.1f s a capture may take; ask for at most about %d×%d",
            width,
            height,
            ms / 1000,
            how,
            limit / 1000.0,
            w,
            h));
  }
}
