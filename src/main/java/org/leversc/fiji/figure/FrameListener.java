package org.leversc.fiji.figure;

import org.leversc.fiji.render.Frame;

/** Hears each frame a figure draws for its view, on the figure's render thread. */
public interface FrameListener {
  /**
   * @param frame the frame (shared with other listeners: read it, do not change it), at the view
   *     size or, for a preview, smaller
   * @param version the {@link Figure#version()} it shows
   * @param preview whether it is a reduced-resolution frame drawn while the user interacts
   */
  void frameDrawn(Frame frame, long version, boolean preview);

  /** Drawing the current state failed; the last frame stays valid. */
  default void drawFailed(RuntimeException e) {}
}
