package org.leversc.fiji.render;

/**
 * Lets the one who asked for a frame stop it part way (SPEC §8: a frame that a newer change has
 * superseded, or a capture whose client has gone, stops within a small part of its cost). A
 * renderer asks between parts of the frame (the CPU renderer between rows, the GL renderer between
 * tiles), telling how much of the frame is done.
 */
@FunctionalInterface
public interface FrameControl {

  /** Never stops a frame. */
  FrameControl NEVER = done -> false;

  /**
   * Whether to stop the frame now.
   *
   * @param done the fraction of the frame's pixels drawn so far, 0…1
   */
  boolean stop(double done);
}
