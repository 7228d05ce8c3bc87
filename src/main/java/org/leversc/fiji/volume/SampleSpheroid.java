package org.leversc.fiji.volume;

import java.util.ArrayList;
import java.util.List;
import java.util.Random;

/**
 * The built-in sample (SPEC §8): a deterministic spheroid of nuclei seen through a
 * Laplacian-of-Gaussian filter, as in the LEVERSC paper's Figure 1. Channel 1 is the positive
 * response −σ²∇²(G∗I) (nucleus interiors), channel 2 the negative one (the rims and gaps between
 * nuclei). Nuclei are Gaussian blobs, so the filtered image is a sum of closed-form terms and needs
 * no convolution.
 */
public final class SampleSpheroid implements VoxelSource {

  private static final long SEED = 20_220_126L;

  private final int sx;
  private final int sy;
  private final int sz;
  private final double[] voxelSize = {0.5, 0.5, 1.0};
  private final float[][] channels; // [c][x + X(y + Y z)]

  /** The sample at its standard size, 160×160×80 voxels of 0.5×0.5×1 µm. */
  public SampleSpheroid() {
    this(160, 160, 80);
  }

  /** The same specimen sampled on a grid of the given size (physical size stays 80 µm). */
  public SampleSpheroid(int sx, int sy, int sz) {
    this.sx = sx;
    this.sy = sy;
    this.sz = sz;
    voxelSize[0] = 80.0 / sx;
    voxelSize[1] = 80.0 / sy;
    voxelSize[2] = 80.0 / sz;
    this.channels = generate();
  }

  private record Nucleus(double x, double y, double z, double sigma, double amplitude) {}

  /** Radius of the sphere holding the nuclei's centres, µm; their responses end within 40. */
  private static final double RADIUS = 27;

  /** Nuclei packed in a sphere around the centre of the 80 µm cube, in µm. */
  static List<Nucleus> nuclei() {
    Random rnd = new Random(SEED);
    List<Nucleus> out = new ArrayList<>();
    int attempts = 0;
    while (out.size() < 140 && attempts++ < 20_000) {
      double x = (rnd.nextDouble() * 2 - 1) * RADIUS;
      double y = (rnd.nextDouble() * 2 - 1) * RADIUS;
      double z = (rnd.nextDouble() * 2 - 1) * RADIUS;
      if (x * x + y * y + z * z > RADIUS * RADIUS) {
        continue;
      }
      double sigma = 1.8 + rnd.nextDouble() * 0.9;
      boolean clash = false;
      for (Nucleus n : out) {
        double dx = n.x - x;
        double dy = n.y - y;
        double dz = n.z - z;
        double minDist = 1.9 * (n.sigma + sigma);
        if (dx * dx + dy * dy + dz * dz < minDist * minDist) {
          clash = true;
          break;
        }
      }
      if (!clash) {
        out.add(new Nucleus(x + 40, y + 40, z + 40, sigma, 0.6 + 0.4 * rnd.nextDouble()));
      }
    }
    return out;
  }

  private float[][] generate() {
    double filterSigma = 1.5;
    float[] response = new float[sx * sy * sz];
    for (Nucleus n : nuclei()) {
      // G_σn ∗ G_σf = G_σ with σ² = σn² + σf²; ∇²G_σ = G_σ·(r²/σ⁴ − 3/σ²).
      double s2 = n.sigma * n.sigma + filterSigma * filterSigma;
      double reach = 4 * Math.sqrt(s2);
      BlobSpan xs = BlobSpan.of(n.x, reach, voxelSize[0], sx);
      BlobSpan ys = BlobSpan.of(n.y, reach, voxelSize[1], sy);
      BlobSpan zs = BlobSpan.of(n.z, reach, voxelSize[2], sz);
      for (int z = zs.first(); z <= zs.last(); z++) {
        double dz = (z + 0.5) * voxelSize[2] - n.z;
        for (int y = ys.first(); y <= ys.last(); y++) {
          double dy = (y + 0.5) * voxelSize[1] - n.y;
          int row = sx * (y + sy * z);
          for (int x = xs.first(); x <= xs.last(); x++) {
            double dx = (x + 0.5) * voxelSize[0] - n.x;
            double r2 = dx * dx + dy * dy + dz * dz;
            double g = Math.exp(-r2 / (2 * s2));
            // Scale-normalized: −σ²∇²G, positive inside a blob.
            response[row + x] += (float) (n.amplitude * g * (3 - r2 / s2));
          }
        }
      }
    }
    float[] positive = new float[response.length];
    float[] negative = new float[response.length];
    for (int i = 0; i < response.length; i++) {
      positive[i] = Math.max(0, response[i]);
      negative[i] = Math.max(0, -response[i]);
    }
    return new float[][] {positive, negative};
  }

  @Override
  public int sizeX() {
    return sx;
  }

  @Override
  public int sizeY() {
    return sy;
  }

  @Override
  public int sizeZ() {
    return sz;
  }

  @Override
  public int channels() {
    return 2;
  }

  @Override
  public int frames() {
    return 1;
  }

  @Override
  public double[] voxelSize() {
    return voxelSize.clone();
  }

  @Override
  public void readPlane(int t, int c, int z, float[] dest) {
    System.arraycopy(channels[c], z * sx * sy, dest, 0, sx * sy);
  }

  @Override
  public String channelName(int c) {
    return c == 0 ? "LoG positive" : "LoG negative";
  }

  /** Levels that show the cores solid and the rims as thin shells around them. */
  @Override
  public double[] displayRange(int c) {
    double max = 0;
    for (float v : channels[c]) {
      max = Math.max(max, v);
    }
    return c == 0 ? new double[] {0.04 * max, 0.5 * max} : new double[] {0.25 * max, max};
  }

  @Override
  public double[] channelColor(int c) {
    return c == 0 ? new double[] {0, 1, 0.4} : new double[] {1, 0.2, 0.8};
  }
}
