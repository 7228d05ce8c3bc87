package org.leversc.fiji.volume;

import java.util.ArrayList;
import java.util.List;
import org.leversc.fiji.math.VolumeGeometry;

/**
 * Builds a {@link Volume} from a {@link VoxelSource}: normalizes each channel linearly onto the
 * texture range (SPEC §2) and, where the source exceeds the limits, box-averages it down to a grid
 * that fits, keeping the original grid for coordinates.
 */
public final class VolumeLoader {

  /**
   * Largest ratio of the largest voxel side to the smallest. Past it the volume box is a sliver
   * that single-precision GL cannot place samples in, and no microscope makes such voxels; SPEC §6
   * wants no image to buy unbounded render time, so such images are refused where they are loaded.
   */
  public static final double MAX_ANISOTROPY = 1e4;

  private VolumeLoader() {}

  /**
   * Checks a voxel size (PixelPhysicalSize) before anything is allocated for it.
   *
   * @throws IllegalArgumentException naming PixelPhysicalSize where a side is not a finite number
   *     &gt; 0 or the sides differ by more than {@link #MAX_ANISOTROPY}
   */
  public static void checkVoxelSize(double[] size) {
    if (size.length != 3) {
      throw new IllegalArgumentException("PixelPhysicalSize needs 3 entries, got " + size.length);
    }
    double min = Double.POSITIVE_INFINITY;
    double max = 0;
    for (int a = 0; a < 3; a++) {
      if (!(size[a] > 0) || Double.isInfinite(size[a])) {
        throw new IllegalArgumentException(
            "PixelPhysicalSize[" + a + "] must be a finite number > 0, got " + size[a]);
      }
      min = Math.min(min, size[a]);
      max = Math.max(max, size[a]);
    }
    if (max / min > MAX_ANISOTROPY) {
      throw new IllegalArgumentException(
          String.format(
              "PixelPhysicalSize %s: the largest voxel side is %.3g times the smallest; at most"
                  + " %.0f is shown",
              java.util.Arrays.toString(size), max / min, MAX_ANISOTROPY));
    }
  }

  /** Loads with {@link LoadOptions#DEFAULT}. */
  public static Volume load(VoxelSource source) {
    return load(source, LoadOptions.DEFAULT);
  }

  public static Volume load(VoxelSource source, LoadOptions options) {
    int[] dims = {source.sizeX(), source.sizeY(), source.sizeZ()};
    int channels = source.channels();
    int frames = source.frames();
    if (channels < 1 || frames < 1) {
      throw new IllegalArgumentException("a volume needs at least one channel and one time point");
    }
    double[] size = source.voxelSize();
    checkVoxelSize(size);
    int[] target = fittedDims(dims, channels, options);
    double[] storedSize = new double[3];
    for (int a = 0; a < 3; a++) {
      // N'·s' = N·s exactly, so both grids span the same world box.
      storedSize[a] = size[a] * dims[a] / target[a];
    }
    VolumeGeometry stored = new VolumeGeometry(target, storedSize);
    VolumeGeometry original = new VolumeGeometry(dims, size);

    double[][] ranges = new double[channels][];
    for (int c = 0; c < channels; c++) {
      double[] fixed = source.fixedRange(c);
      ranges[c] = fixed != null ? fixed.clone() : measureRange(source, c);
    }
    int maxRaw = options.bitDepth() == 8 ? 255 : 65535;
    int groups = Volume.groupsOf(channels);
    Object[][] data = new Object[frames][groups];
    boolean sameGrid = java.util.Arrays.equals(dims, target);
    int voxels = target[0] * target[1] * target[2];
    for (int t = 0; t < frames; t++) {
      for (int g = 0; g < groups; g++) {
        int first = Volume.GROUP * g;
        int n = Volume.channelsInGroup(channels, g);
        byte[] own = sameGrid && options.bitDepth() == 8 ? source.adoptUint8Group(t, g) : null;
        boolean passThrough = own != null;
        for (int k = 0; k < n && passThrough; k++) {
          passThrough = ranges[first + k][0] == 0 && ranges[first + k][1] == 255;
        }
        if (passThrough) {
          data[t][g] = own;
          continue;
        }
        Object group =
            options.bitDepth() == 8 ? new byte[voxels * n] : (Object) new short[voxels * n];
        for (int k = 0; k < n; k++) {
          int c = first + k;
          boolean bytesAsThey =
              sameGrid
                  && group instanceof byte[] b
                  && ranges[c][0] == 0
                  && ranges[c][1] == 255
                  && copyUint8(source, t, c, b, k, n);
          if (!bytesAsThey) {
            resample(source, t, c, dims, target, ranges[c], maxRaw, group, k, n);
          }
        }
        data[t][g] = group;
      }
    }
    List<ChannelInfo> info = new ArrayList<>();
    for (int c = 0; c < channels; c++) {
      info.add(channelInfo(source, c, channels, ranges[c]));
    }
    String note = null;
    if (!sameGrid) {
      note =
          String.format(
              "Downsampled from %d×%d×%d to %d×%d×%d to fit the GPU (largest 3-D texture %d,"
                  + " %d MiB per time point); coordinates stay in the original voxel grid.",
              dims[0],
              dims[1],
              dims[2],
              target[0],
              target[1],
              target[2],
              options.maxTextureSize(),
              options.maxBytes() >> 20);
    }
    return new Volume(stored, original, options.bitDepth(), data, info, note);
  }

  /**
   * The stored grid for a source grid: each side at most the texture limit, then all sides shrunk
   * by one factor until a time point fits the byte budget and a channel fits an array.
   */
  public static int[] fittedDims(int[] dims, int channels, LoadOptions options) {
    int[] t = new int[3];
    for (int a = 0; a < 3; a++) {
      t[a] = Math.min(dims[a], options.maxTextureSize());
    }
    long bytesPerVoxel = (long) channels * (options.bitDepth() / 8);
    while (true) {
      long voxels = (long) t[0] * t[1] * t[2];
      double over =
          Math.max(
              (double) voxels * bytesPerVoxel / options.maxBytes(),
              (double) voxels
                  * Volume.channelsInGroup(channels, 0)
                  / LoadOptions.MAX_ARRAY_ELEMENTS);
      if (over <= 1 || (t[0] == 1 && t[1] == 1 && t[2] == 1)) {
        return t;
      }
      double f = Math.cbrt(over);
      for (int a = 0; a < 3; a++) {
        t[a] = Math.max(1, (int) Math.floor(t[a] / f));
      }
    }
  }

  private static double[] measureRange(VoxelSource source, int c) {
    float[] plane = new float[source.sizeX() * source.sizeY()];
    double min = Double.POSITIVE_INFINITY;
    double max = Double.NEGATIVE_INFINITY;
    for (int t = 0; t < source.frames(); t++) {
      for (int z = 0; z < source.sizeZ(); z++) {
        source.readPlane(t, c, z, plane);
        for (float v : plane) {
          if (v < min) {
            min = v;
          }
          if (v > max) {
            max = v;
          }
        }
      }
    }
    if (min > max) { // all NaN
      return new double[] {0, 0};
    }
    return new double[] {min, max};
  }

  /**
   * Copies an 8-bit channel plane by plane into element {@code offset + stride·i} of {@code out},
   * where the source has its planes as bytes; false (nothing copied) where it has not.
   */
  private static boolean copyUint8(
      VoxelSource source, int t, int c, byte[] out, int offset, int stride) {
    int plane = source.sizeX() * source.sizeY();
    for (int z = 0; z < source.sizeZ(); z++) {
      byte[] b = source.uint8Plane(t, c, z);
      if (b == null) {
        if (z == 0) {
          return false;
        }
        throw new IllegalStateException("source gave bytes for some planes only");
      }
      if (stride == 1) {
        System.arraycopy(b, 0, out, plane * z, plane);
      } else {
        for (int i = 0, j = offset + stride * plane * z; i < plane; i++, j += stride) {
          out[j] = b[i];
        }
      }
    }
    return true;
  }

  /**
   * Reads one channel, box-averages it onto the target grid and quantizes it into element {@code
   * offset + stride·i} of {@code out} (a {@code byte[]} or {@code short[]}) for voxel {@code i}.
   */
  private static void resample(
      VoxelSource source,
      int t,
      int c,
      int[] dims,
      int[] target,
      double[] range,
      int maxRaw,
      Object out,
      int offset,
      int stride) {
    int sx = dims[0];
    int sy = dims[1];
    int tx = target[0];
    int ty = target[1];
    int tz = target[2];
    int[] xStart = binStarts(dims[0], tx);
    int[] yStart = binStarts(dims[1], ty);
    int[] zStart = binStarts(dims[2], tz);
    int planeOut = tx * ty;
    byte[] bytes = out instanceof byte[] b ? b : null;
    short[] shorts = out instanceof short[] s ? s : null;
    float[] plane = new float[sx * sy];
    double[] acc = new double[planeOut];
    double scale = range[1] > range[0] ? maxRaw / (range[1] - range[0]) : 0;
    boolean identityXy = tx == sx && ty == sy;
    for (int z = 0; z < tz; z++) {
      java.util.Arrays.fill(acc, 0);
      int z0 = zStart[z];
      int z1 = zStart[z + 1];
      for (int zs = z0; zs < z1; zs++) {
        source.readPlane(t, c, zs, plane);
        if (identityXy) {
          for (int i = 0; i < planeOut; i++) {
            acc[i] += finite(plane[i]);
          }
        } else {
          for (int y = 0; y < ty; y++) {
            for (int ys = yStart[y]; ys < yStart[y + 1]; ys++) {
              int row = ys * sx;
              for (int x = 0; x < tx; x++) {
                double s = 0;
                for (int xs = xStart[x]; xs < xStart[x + 1]; xs++) {
                  s += finite(plane[row + xs]);
                }
                acc[x + tx * y] += s;
              }
            }
          }
        }
      }
      int base = z * planeOut;
      for (int y = 0; y < ty; y++) {
        int count = (yStart[y + 1] - yStart[y]) * (z1 - z0);
        for (int x = 0; x < tx; x++) {
          int n = count * (xStart[x + 1] - xStart[x]);
          double mean = acc[x + tx * y] / n;
          long q = Math.round((mean - range[0]) * scale);
          int raw = (int) Math.max(0, Math.min(maxRaw, q));
          int at = offset + stride * (base + x + tx * y);
          if (bytes != null) {
            bytes[at] = (byte) raw;
          } else {
            shorts[at] = (short) raw;
          }
        }
      }
    }
  }

  private static double finite(float v) {
    return Float.isNaN(v) ? 0 : v;
  }

  /** Bin i of n target voxels covers source voxels [start[i], start[i+1]). */
  private static int[] binStarts(int source, int target) {
    int[] s = new int[target + 1];
    for (int i = 0; i <= target; i++) {
      s[i] = (int) ((long) i * source / target);
    }
    return s;
  }

  private static ChannelInfo channelInfo(VoxelSource source, int c, int channels, double[] range) {
    double[] color = source.channelColor(c);
    if (color == null) {
      color = ChannelColors.defaultColor(c, channels);
    }
    double dark = 0;
    double bright = 1;
    double[] display = source.displayRange(c);
    if (display != null && range[1] > range[0]) {
      dark = clamp01((display[0] - range[0]) / (range[1] - range[0]));
      bright = clamp01((display[1] - range[0]) / (range[1] - range[0]));
      if (bright < dark) {
        bright = dark;
      }
    }
    String name = source.channelName(c);
    return new ChannelInfo(name != null ? name : "Channel " + (c + 1), color, dark, bright);
  }

  private static double clamp01(double v) {
    return Double.isNaN(v) ? 0 : Math.max(0, Math.min(1, v));
  }
}
