package org.leversc.fiji.render;

import java.util.concurrent.ForkJoinPool;
import java.util.stream.IntStream;
import org.leversc.fiji.math.PlaneGrid;
import org.leversc.fiji.math.Ray;
import org.leversc.fiji.math.TransferFunction;
import org.leversc.fiji.math.Vec3;
import org.leversc.fiji.params.ClipMode;
import org.leversc.fiji.volume.ChannelLayout;
import org.leversc.fiji.volume.Volume;

/**
 * The reference renderer: SPEC §3–4 implemented literally in double precision, one ray per pixel,
 * rows spread over a thread pool. It is the oracle the GL renderer is tested against and the
 * fallback where no OpenGL can be had.
 */
public final class CpuRenderer implements Renderer {

  private final ForkJoinPool pool;

  /** Uses every available processor. */
  public CpuRenderer() {
    this(Runtime.getRuntime().availableProcessors());
  }

  public CpuRenderer(int threads) {
    this.pool = new ForkJoinPool(Math.max(1, threads));
  }

  @Override
  public String description() {
    return "cpu";
  }

  @Override
  public RenderLimits limits() {
    return new RenderLimits(65535, Long.MAX_VALUE, 16384, 256);
  }

  @Override
  public Frame render(Scene scene) {
    return render(scene, FrameControl.NEVER);
  }

  /**
   * Renders the rows in parallel, asking {@code control} before each row: once it says stop, the
   * rows not started are left undrawn and the frame fails with {@link RenderCancelledException}.
   */
  @Override
  public Frame render(Scene scene, FrameControl control) {
    RaySetup setup = new RaySetup(scene);
    int w = scene.width();
    int h = scene.height();
    int[] out = new int[w * h];
    Sampler sampler =
        scene.bricks() == null
            ? new Sampler(scene.volume(), scene.view().time())
            : new BrickSampler(scene);
    java.util.concurrent.atomic.AtomicInteger rowsDone =
        new java.util.concurrent.atomic.AtomicInteger();
    java.util.concurrent.atomic.AtomicBoolean stopped =
        new java.util.concurrent.atomic.AtomicBoolean();
    try {
      pool.submit(
              () ->
                  IntStream.range(0, h)
                      .parallel()
                      .forEach(
                          j -> {
                            if (stopped.get()) {
                              return;
                            }
                            if (control != FrameControl.NEVER
                                && control.stop((double) rowsDone.get() / h)) {
                              stopped.set(true);
                              return;
                            }
                            double[] values = new double[setup.channels];
                            for (int i = 0; i < w; i++) {
                              out[i + w * j] = shade(setup, sampler, i, j, values);
                            }
                            rowsDone.incrementAndGet();
                          }))
          .get();
    } catch (InterruptedException e) {
      Thread.currentThread().interrupt();
      throw new IllegalStateException("rendering interrupted", e);
    } catch (java.util.concurrent.ExecutionException e) {
      throw new IllegalStateException("rendering failed", e.getCause());
    }
    if (stopped.get()) {
      throw new RenderCancelledException((double) rowsDone.get() / h);
    }
    return new Frame(w, h, out);
  }

  /** The colour of pixel (i, j), packed 0xRRGGBB. */
  static int shade(RaySetup s, Sampler sampler, int i, int j, double[] values) {
    double[] rgba = new double[4];
    Ray ray = s.camera.pixelRay(i, j);
    double[] span = ray.clipToBox(s.halfExtents);
    if (span != null) {
      march(s, sampler, ray, span[0], span[1], values, rgba);
    }
    int packed = 0;
    for (int c = 0; c < 3; c++) {
      double v = rgba[c] + (1 - rgba[3]) * s.background[c];
      packed = (packed << 8) | (int) Math.round(Math.max(0, Math.min(1, v)) * 255);
    }
    return packed;
  }

  private static void march(
      RaySetup s, Sampler sampler, Ray ray, double t0, double t1, double[] values, double[] acc) {
    double tPlane = s.plane.intersect(ray);
    boolean planeInside = !Double.isNaN(tPlane) && tPlane >= t0 && tPlane <= t1;
    boolean gridHere = s.grid && planeInside && onGrid(s, ray, tPlane);
    double[] sample = new double[4];
    if (s.clipMode == ClipMode.SLICE) {
      if (planeInside) {
        composite(s, sampler, ray.at(tPlane), values, sample);
        System.arraycopy(sample, 0, acc, 0, 4);
        if (s.labelChannels > 0) {
          double[] layer = new double[4];
          Labels.slice(s, sampler, ray.at(tPlane), layer);
          over(acc, layer, true);
        }
      }
      if (gridHere) {
        over(acc, PlaneGrid.COLOR, PlaneGrid.OPACITY, true);
      }
      return;
    }
    double zRowX = s.camera.rotation().get(2, 0);
    double zRowY = s.camera.rotation().get(2, 1);
    double zRowZ = s.camera.rotation().get(2, 2);
    double ez0 =
        zRowX * ray.origin().x()
            + zRowY * ray.origin().y()
            + zRowZ * ray.origin().z()
            + s.camera.distance();
    double ezd =
        zRowX * ray.direction().x() + zRowY * ray.direction().y() + zRowZ * ray.direction().z();
    double zPlane = s.plane.depth();
    int n = s.sampleCount(t1 - t0);
    if (s.mip) {
      project(s, sampler, ray, t0, n, ez0, ezd, zPlane, values, acc);
      if (gridHere) {
        over(acc, PlaneGrid.COLOR, PlaneGrid.OPACITY, true);
      }
      return;
    }
    boolean gridPending = gridHere;
    Labels labels = s.labelChannels > 0 ? new Labels(s, ray) : null;
    double[] layer = new double[4];
    for (int k = 0; k < n; k++) {
      double t = t0 + (k + 0.5) * s.step;
      if (gridPending && t >= tPlane) {
        over(acc, PlaneGrid.COLOR, PlaneGrid.OPACITY, false);
        gridPending = false;
      }
      if (s.clipMode == ClipMode.BEHIND_PLANE && ez0 + t * ezd < zPlane) {
        continue;
      }
      Vec3 at = ray.at(t);
      if (labels != null) {
        // The label surfaces of this sample lie in front of its intensities (SPEC-NOTES).
        labels.surfaces(sampler, at, layer);
        over(acc, layer, false);
      }
      composite(s, sampler, at, values, sample);
      double a = s.correctOpacity(sample[3]);
      double scale = sample[3] > 0 ? a / sample[3] : 0;
      for (int c = 0; c < 3; c++) {
        acc[c] += (1 - acc[3]) * sample[c] * scale;
      }
      acc[3] += (1 - acc[3]) * a;
      if (acc[3] >= RaySetup.TERMINATION_OPACITY) {
        return;
      }
    }
    if (gridPending) {
      over(acc, PlaneGrid.COLOR, PlaneGrid.OPACITY, false);
    }
  }

  /**
   * Maximum intensity projection over the samples k = 0…n−1 that compositing would take (the same
   * positions and behind-plane test): per visible channel the largest transfer-function output m_c,
   * then C = clamp(Σ colour·alpha·m_c), A = 1 − Π(1 − alpha·m_c), into acc.
   */
  private static void project(
      RaySetup s,
      Sampler sampler,
      Ray ray,
      double t0,
      int n,
      double ez0,
      double ezd,
      double zPlane,
      double[] values,
      double[] acc) {
    double[] max = new double[s.channels];
    Labels labels = s.labelChannels > 0 ? new Labels(s, ray) : null;
    double[] front = new double[4]; // the label surfaces, composited front to back
    double[] layer = new double[4];
    for (int k = 0; k < n; k++) {
      double t = t0 + (k + 0.5) * s.step;
      if (s.clipMode == ClipMode.BEHIND_PLANE && ez0 + t * ezd < zPlane) {
        continue;
      }
      Vec3 at = ray.at(t);
      if (labels != null) {
        labels.surfaces(sampler, at, layer);
        over(front, layer, false);
      }
      sampler.sample(at, s.halfExtents, values);
      for (int c = 0; c < s.channels; c++) {
        if (s.intensity(c)) {
          max[c] = Math.max(max[c], intensity(s, c, values[c]));
        }
      }
    }
    combine(s, max, acc);
    if (labels != null) {
      // No depth order in a projection: the label surfaces lie over it.
      over(acc, front, true);
    }
  }

  /**
   * SPEC §4's i of channel c at value v: the transfer function's output raised to the channel's
   * gamma.
   */
  static double intensity(RaySetup s, int c, double v) {
    double i = TransferFunction.intensity(v, s.dark[c], s.medium[c], s.bright[c]);
    return s.gamma[c] == 1 || i == 0 ? i : Math.pow(i, s.gamma[c]);
  }

  /**
   * C and A of SPEC §4 from per-channel intensities i_c (after gamma), into out = {r, g, b, a}:
   * colour lut_c(i_c) (the channel's colour for the solid map); label channels take no part.
   */
  private static void combine(RaySetup s, double[] intensity, double[] out) {
    LayerSum.begin(out);
    for (int c = 0; c < s.channels; c++) {
      if (!s.intensity(c)) {
        continue;
      }
      double[] colour = s.lut[c].color(intensity[c], s.color[c]);
      LayerSum.add(out, colour[0], colour[1], colour[2], s.alpha[c] * intensity[c]);
    }
    LayerSum.end(out);
  }

  /** Composites a layer {C, A} (C premultiplied) in front of (true) or behind (false) acc. */
  static void over(double[] acc, double[] layer, boolean inFront) {
    if (inFront) {
      for (int c = 0; c < 3; c++) {
        acc[c] = layer[c] + (1 - layer[3]) * acc[c];
      }
      acc[3] = layer[3] + (1 - layer[3]) * acc[3];
    } else {
      for (int c = 0; c < 3; c++) {
        acc[c] += (1 - acc[3]) * layer[c];
      }
      acc[3] += (1 - acc[3]) * layer[3];
    }
  }

  /** Composites a colour of the given opacity in front of (true) or behind (false) acc. */
  private static void over(double[] acc, double[] color, double opacity, boolean inFront) {
    if (inFront) {
      for (int c = 0; c < 3; c++) {
        acc[c] = opacity * color[c] + (1 - opacity) * acc[c];
      }
      acc[3] = opacity + (1 - opacity) * acc[3];
    } else {
      for (int c = 0; c < 3; c++) {
        acc[c] += (1 - acc[3]) * opacity * color[c];
      }
      acc[3] += (1 - acc[3]) * opacity;
    }
  }

  private static boolean onGrid(RaySetup s, Ray ray, double t) {
    Vec3 e = s.camera.toEye(ray.at(t));
    Vec3 c = s.plane.centreEye();
    return PlaneGrid.onLine(e.x() - c.x(), e.y() - c.y(), s.gridHalfWidth);
  }

  /** C_s and A_s of SPEC §4 at a world point, into out = {r, g, b, a}. */
  private static void composite(
      RaySetup s, Sampler sampler, Vec3 world, double[] values, double[] out) {
    sampler.sample(world, s.halfExtents, values);
    for (int c = 0; c < s.channels; c++) {
      values[c] = s.intensity(c) ? intensity(s, c, values[c]) : 0;
    }
    combine(s, values, out);
  }

  /**
   * Trilinear interpolation between voxel centres, clamped at the border ({@link BrickSampler}
   * samples a scene's bricks over it).
   */
  static class Sampler {
    private final int nx;
    private final int ny;
    private final int nz;
    private final byte[][] bytes; // per channel, its group's array
    private final short[][] shorts;
    private final int[] stride; // per channel, its group's channel count
    private final int[] offset; // per channel, its place in the group
    private final double scale;

    Sampler(Volume volume, int t) {
      nx = volume.sizeX();
      ny = volume.sizeY();
      nz = volume.sizeZ();
      int c = volume.channels();
      bytes = volume.bitDepth() == 8 ? new byte[c][] : null;
      shorts = volume.bitDepth() == 16 ? new short[c][] : null;
      stride = new int[c];
      offset = new int[c];
      ChannelLayout layout = volume.layout();
      for (int i = 0; i < c; i++) {
        int g = ChannelLayout.group(i);
        stride[i] = layout.stride(i);
        offset[i] = layout.index(i, 0);
        if (bytes != null) {
          bytes[i] = volume.groupBytes(t, g);
        } else {
          shorts[i] = volume.groupShorts(t, g);
        }
      }
      scale = 1.0 / volume.maxRaw();
    }

    /** Values of all channels at a world point of the volume box [-h, h]. */
    void sample(Vec3 w, Vec3 h, double[] out) {
      // Texture coordinate w/(2h) + 0.5 in [0, 1], voxel coordinate tc·N − 0.5.
      double x = clamp((w.x() / (2 * h.x()) + 0.5) * nx - 0.5, nx);
      double y = clamp((w.y() / (2 * h.y()) + 0.5) * ny - 0.5, ny);
      double z = clamp((w.z() / (2 * h.z()) + 0.5) * nz - 0.5, nz);
      int x0 = (int) x;
      int y0 = (int) y;
      int z0 = (int) z;
      int x1 = Math.min(x0 + 1, nx - 1);
      int y1 = Math.min(y0 + 1, ny - 1);
      int z1 = Math.min(z0 + 1, nz - 1);
      double fx = x - x0;
      double fy = y - y0;
      double fz = z - z0;
      int i000 = x0 + nx * (y0 + ny * z0);
      int i100 = x1 + nx * (y0 + ny * z0);
      int i010 = x0 + nx * (y1 + ny * z0);
      int i110 = x1 + nx * (y1 + ny * z0);
      int i001 = x0 + nx * (y0 + ny * z1);
      int i101 = x1 + nx * (y0 + ny * z1);
      int i011 = x0 + nx * (y1 + ny * z1);
      int i111 = x1 + nx * (y1 + ny * z1);
      for (int c = 0; c < out.length; c++) {
        double v000 = raw(c, i000);
        double v100 = raw(c, i100);
        double v010 = raw(c, i010);
        double v110 = raw(c, i110);
        double v001 = raw(c, i001);
        double v101 = raw(c, i101);
        double v011 = raw(c, i011);
        double v111 = raw(c, i111);
        double a = v000 + (v100 - v000) * fx;
        double b = v010 + (v110 - v010) * fx;
        double cc = v001 + (v101 - v001) * fx;
        double d = v011 + (v111 - v011) * fx;
        double e = a + (b - a) * fy;
        double f = cc + (d - cc) * fy;
        out[c] = (e + (f - e) * fz) * scale;
      }
    }

    /**
     * The nearest voxel of a world point of the volume box [-h, h], clamped to the volume, into q:
     * round(tc·N − 0.5) = floor(tc·N) per axis, tc the texture coordinate.
     */
    void nearestVoxel(Vec3 w, Vec3 h, int[] q) {
      q[0] = nearest(w.x() / (2 * h.x()) + 0.5, nx);
      q[1] = nearest(w.y() / (2 * h.y()) + 0.5, ny);
      q[2] = nearest(w.z() / (2 * h.z()) + 0.5, nz);
    }

    private static int nearest(double tc, int n) {
      return (int) Math.max(0, Math.min(n - 1, Math.floor(tc * n)));
    }

    /** The stored value of channel c at voxel (x, y, z), clamped to the volume. */
    int stored(int c, int x, int y, int z) {
      x = Math.max(0, Math.min(nx - 1, x));
      y = Math.max(0, Math.min(ny - 1, y));
      z = Math.max(0, Math.min(nz - 1, z));
      return (int) raw(c, x + nx * (y + ny * z));
    }

    /** Volume size in voxels per axis. */
    int[] size() {
      return new int[] {nx, ny, nz};
    }

    private double raw(int c, int index) {
      int at = offset[c] + stride[c] * index;
      return bytes != null ? bytes[c][at] & 0xff : shorts[c][at] & 0xffff;
    }

    private static double clamp(double v, int n) {
      return v < 0 ? 0 : v > n - 1 ? n - 1 : v;
    }
  }

  @Override
  public void close() {
    pool.shutdown();
  }
}
