package org.leversc.fiji.render;

import java.util.List;
import org.leversc.fiji.math.Camera;
import org.leversc.fiji.math.PlaneGrid;
import org.leversc.fiji.math.SamplingPlane;
import org.leversc.fiji.math.Vec3;
import org.leversc.fiji.math.VolumeGeometry;
import org.leversc.fiji.params.ChannelParams;
import org.leversc.fiji.params.ClipMode;
import org.leversc.fiji.params.RenderMode;
import org.leversc.fiji.params.ViewCamera;
import org.leversc.fiji.params.ViewParams;

/**
 * The per-frame constants of the ray march (SPEC §3–4), derived once from a {@link Scene}. The CPU
 * renderer reads them directly and the GL renderer passes them to its shader as uniforms, so both
 * march exactly the same rays.
 */
public final class RaySetup {

  /** Rays stop once the accumulated opacity reaches this. */
  public static final double TERMINATION_OPACITY = 0.99;

  /**
   * The sample budget: no ray takes more samples than this, so a W×H frame takes at most W·H times
   * this many (SPEC §6: each frame's sample count is bounded). It binds only where SPEC §4's Δ
   * would put more samples than this on the box's diagonal (e.g. a 2048³ image at sampleRate ≥ 2.3,
   * or a thin, very anisotropic one); then Δ grows to diagonal / budget and the opacity correction
   * follows the coarser step, so the image keeps its look at fewer samples.
   */
  public static final int MAX_SAMPLES_PER_RAY = 8192;

  public final Scene scene;
  public final Camera camera;
  public final SamplingPlane plane;

  /** Half sides of the volume box in world units. */
  public final Vec3 halfExtents;

  /** Δ: the step between samples in world units, within the sample budget. */
  public final double step;

  /**
   * The sample rate the step amounts to: viewParams' sampleRate, or less where the sample budget
   * binds. Opacity correction uses this one.
   */
  public final double sampleRate;

  /** Whether the sample budget made Δ coarser than SPEC §4's. */
  public final boolean budgetBinds;

  public final ClipMode clipMode;

  /** Maximum intensity projection (SPEC §4 "Render modes") rather than compositing. */
  public final boolean mip;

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

  /** Per channel: its colour map (SPEC §4 "Colour maps and gamma"). */
  public final org.leversc.fiji.math.ColorMap[] lut;

  /** Per channel: the power its transfer function's output is raised to. */
  public final double[] gamma;

  /**
   * Per channel: its id colours where it is a label channel (SPEC §4 "Label channels"), else null.
   * A label channel takes no part in the intensity formulas.
   */
  public final LabelColors[] labels;

  /** Whether any channel with any opacity needs the colour-map or gamma path. */
  public final boolean mapped;

  /** Number of label channels with any opacity. */
  public final int labelChannels;

  /**
   * Label channels: per axis N / (2h), the factor from a difference of voxels to a gradient in
   * world units.
   */
  public final double[] labelNormalScale;

  /**
   * Label channels in slice mode: the plane's x and y axes (world) times the finest voxel spacing,
   * the offsets at which a region's outline is tested.
   */
  public final Vec3 labelOutlineX;

  public final Vec3 labelOutlineY;

  /** The largest stored value ({@link org.leversc.fiji.volume.Volume#maxRaw}). */
  public final int maxStored;

  public RaySetup(Scene scene) {
    this.scene = scene;
    ViewParams v = scene.view();
    VolumeGeometry source = scene.volume().sourceGeometry();
    VolumeGeometry stored = scene.volume().geometry();
    this.camera = ViewCamera.camera(source, v, scene.width(), scene.height());
    this.plane = ViewCamera.plane(camera, source, v);
    this.halfExtents = stored.halfExtents();
    // A multiresolution frame steps at its sampling level's voxel size (SPEC §2a), so a fixed
    // level's frame is that level's in-core frame.
    VolumeGeometry stepping = stored;
    if (scene.bricks() != null) {
      VolumeGeometry level0 = scene.bricks().grid().level(0);
      if (!java.util.Arrays.equals(level0.dims(), source.dims())) {
        throw new IllegalArgumentException(
            "the bricks' level 0 is "
                + java.util.Arrays.toString(level0.dims())
                + ", the volume's source grid "
                + java.util.Arrays.toString(source.dims()));
      }
      stepping = scene.bricks().grid().level(scene.bricks().samplingLevel());
    }
    double specStep = stepping.finestSpacingWorld() / v.sampleRate();
    // No segment inside the box is longer than its diagonal, so this bounds every ray.
    double budgetStep = 2 * stepping.boundingRadius() / MAX_SAMPLES_PER_RAY;
    this.budgetBinds = budgetStep > specStep;
    this.step = budgetBinds ? budgetStep : specStep;
    this.sampleRate = budgetBinds ? v.sampleRate() * specStep / budgetStep : v.sampleRate();
    this.clipMode = v.clipMode();
    this.mip = v.renderMode() == RenderMode.MIP;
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
    lut = new org.leversc.fiji.math.ColorMap[channels];
    gamma = new double[channels];
    labels = new LabelColors[channels];
    maxStored = scene.volume().maxRaw();
    boolean anyMapped = false;
    int labelCount = 0;
    for (int c = 0; c < channels; c++) {
      ChannelParams p = cp.get(c);
      lut[c] = p.lut();
      gamma[c] = p.gamma();
      if (p.labels()) {
        labels[c] = LabelColors.of(scene.volume().channelInfo().get(c), maxStored, p);
        labelCount += p.effectiveAlpha() > 0 ? 1 : 0;
      } else if (p.effectiveAlpha() > 0 && !p.plainShading()) {
        anyMapped = true;
      }
      color[c] = p.color();
      alpha[c] = p.effectiveAlpha();
      double f = scene.volume().textureFraction(c);
      dark[c] = p.dark() * f;
      medium[c] = p.medium();
      bright[c] = p.bright() * f;
    }
    this.mapped = anyMapped;
    int[] dims = stored.dims();
    labelNormalScale = new double[3];
    for (int a = 0; a < 3; a++) {
      labelNormalScale[a] = dims[a] / (2 * halfExtents.get(a));
    }
    double spacing = stored.finestSpacingWorld();
    labelOutlineX = camera.eyeToWorld().times(new Vec3(spacing, 0, 0));
    labelOutlineY = camera.eyeToWorld().times(new Vec3(0, spacing, 0));
    this.labelChannels = labelCount;
  }

  /** Whether channel c is an intensity channel with any opacity. */
  public boolean intensity(int c) {
    return labels[c] == null && alpha[c] > 0;
  }

  /** Whether channel c is a label channel with any opacity. */
  public boolean label(int c) {
    return labels[c] != null && alpha[c] > 0;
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
