package org.leversc.fiji.render;

import java.util.List;
import org.leversc.fiji.math.Camera;
import org.leversc.fiji.math.PlaneGrid;
import org.leversc.fiji.math.SamplingPlane;
import org.leversc.fiji.math.Vec3;
import org.leversc.fiji.math.VolumeGeometry;
import org.leversc.fiji.params.ChannelParams;
import org.leversc.fiji.params.ViewParams;

/**
 * The per-frame constants of the ray march (SPEC §3–4), derived once from a {@link Scene}. The CPU
 * renderer reads them directly and the GL renderer passes them to its shader as uniforms, so both
 * march exactly the same rays.
 */
public final class RaySetup {

  /** Rays stop once the accumulated opacity reaches this. */
  public static final double TERMINATION_OPACITY = 0.99;

  public final Scene scene;
  public final Camera camera;
  public final SamplingPlane plane;

  /** Half sides of the volume box in world units. */
  public final Vec3 halfExtents;

  /** Δ: the step between samples in world units. */
  public final double step;

  public final double sampleRate;
  public final int clipMode;
  public final double[] background;
  public final boolean grid;

  /** Half the grid line width in world units at the plane's depth. */
  public final double gridHalfWidth;

  public final int channels;

  /**
   * Per channel: RGB colour, effective opacity (0 when hidden), dark, medium, bright. Dark and
   * bright are in texture units (stored value / largest stored value): the channel's levels times
   * {@link org.leversc.fiji.volume.Volume#textureFraction}, which is 1 unless storage is exact.
   */
  public final double[][] color;

  public final double[] alpha;
  public final double[] dark;
  public final double[] medium;
  public final double[] bright;

  public RaySetup(Scene scene) {
    this.scene = scene;
    ViewParams v = scene.view();
    VolumeGeometry source = scene.volume().sourceGeometry();
    VolumeGeometry stored = scene.volume().geometry();
    double[] pan = v.pan();
    this.camera =
        new Camera(source, v.rotation(), v.zoom(), pan[0], pan[1], scene.width(), scene.height());
    this.plane = new SamplingPlane(camera, source, Vec3.of(v.planeCenter()));
    this.halfExtents = stored.halfExtents();
    this.sampleRate = v.sampleRate();
    this.step = stored.finestSpacingWorld() / sampleRate;
    this.clipMode = v.clipMode();
    this.background = v.bgColor();
    this.grid = scene.planeGrid();
    this.gridHalfWidth = PlaneGrid.halfWidthWorld(plane.depth(), scene.height());
    List<ChannelParams> cp = scene.channels();
    this.channels = cp.size();
    color = new double[channels][];
    alpha = new double[channels];
    dark = new double[channels];
    medium = new double[channels];
    bright = new double[channels];
    for (int c = 0; c < channels; c++) {
      ChannelParams p = cp.get(c);
      color[c] = p.color();
      alpha[c] = p.effectiveAlpha();
      double f = scene.volume().textureFraction(c);
      dark[c] = p.dark() * f;
      medium[c] = p.medium();
      bright[c] = p.bright() * f;
    }
  }

  /** Number of samples on a ray segment of this length: k = 0…n−1 at (k + 0.5)Δ. */
  public int sampleCount(double length) {
    return (int) Math.floor(length / step + 0.5);
  }

  /** The opacity correction of SPEC §4 for sampleRate ≠ 1. */
  public double correctOpacity(double a) {
    return sampleRate == 1 ? a : 1 - Math.pow(1 - a, 1 / sampleRate);
  }
}
