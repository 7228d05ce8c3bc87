package org.leversc.fiji.render;

/** A frame stopped part way because its {@link FrameControl} asked; nothing of it is returned. */
public final class RenderCancelledException extends RuntimeException {

  private static final long serialVersionUID = 1L;

  /**
   * @param done the fraction of the frame drawn before it stopped
   */
  public RenderCancelledException(double done) {
    super(String.format(java.util.Locale.ROOT, "frame stopped after %.0f %% of it", 100 * done));
    this.done = done;
  }

  private final double done;

  /** The fraction of the frame drawn before it stopped. */
  public double done() {
    return done;
  }
}
