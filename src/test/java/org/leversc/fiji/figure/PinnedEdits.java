package org.leversc.fiji.figure;

import java.util.function.UnaryOperator;
import org.leversc.fiji.params.ChannelParams;
import org.leversc.fiji.params.ViewParams;

/** Applies the pinned tests' edits through the figure's current API. */
final class PinnedEdits {
  private PinnedEdits() {}

  static void apply(Figure f, UnaryOperator<ViewParams> view, double alpha) {
    f.model().updateView(view);
    f.model()
        .update(
            s -> {
              java.util.List<ChannelParams> r = new java.util.ArrayList<>();
              for (ChannelParams c : s.render()) {
                r.add(c.withAlpha(alpha));
              }
              return s.withRender(r);
            });
  }
}
