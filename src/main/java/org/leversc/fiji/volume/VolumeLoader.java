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

  /**
   * Loads time point 0 of an image of {@code frames} time points, the others blank (each channel's
   * min) until {@link #replaceFrame} fills them: the start of a time-lapse streamed a point at a
   * time.
   */
  public static Volume loadFirstOf(VoxelSource one, int frames, LoadOptions options) {
    if (one.frames() != 1) {
      throw new IllegalArgumentException("one time point expected, got " + one.frames());
    }
    return load(one, options).padded(frames);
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
    int[] at8 = fittedDims(dims, channels, options, 8);
    int bits = options.bitDepth();
    String bitsNote = null;
    if (bits == LoadOptions.AUTO) {
      bits = source.bitsPerValue() <= 8 ? 8 : 16;
      if (bits == 16) {
        long wide = (long) at8[0] * at8[1] * at8[2] * channels * 2;
        if (!java.util.Arrays.equals(fittedDims(dims, channels, options, 16), at8)) {
          bits = 8;
          bitsNote =
              String.format(
                  "Stored at 8 bits: 16 would need %d MiB per time point, more than the budget"
                      + " of %d MiB; values are within one 8-bit level of their range.",
                  wide >> 20, options.maxBytes() >> 20);
        } else if (wide * frames > heapLeft()) {
          bits = 8;
          bitsNote =
              String.format(
                  "Stored at 8 bits: 16 would need %d MiB for %d time points, more than the"
                      + " memory left (%d MiB); values are within one 8-bit level of their range.",
                  (wide * frames) >> 20, frames, heapLeft() >> 20);
        }
      }
    }
    int[] target = bits == 8 ? at8 : fittedDims(dims, channels, options, 16);
    double[] storedSize = new double[3];
    for (int a = 0; a < 3; a++) {
      // N'·s' = N·s exactly, so both grids span the same world box.
      storedSize[a] = size[a] * dims[a] / target[a];
    }
    VolumeGeometry stored = new VolumeGeometry(target, storedSize);
    VolumeGeometry original = new VolumeGeometry(dims, size);

    int maxRaw = bits == 8 ? 255 : 65535;
    Mapping[] maps = new Mapping[channels];
    for (int c = 0; c < channels; c++) {
      double[] fixed = source.fixedRange(c);
      double[] range = fixed != null ? fixed.clone() : rangeOf(source, c);
      boolean integral = source.integerValues() || (fixed == null && range[2] != 0);
      maps[c] = Mapping.of(range[0], range[1], integral, bits, maxRaw, fixed != null);
    }
    int groups = Volume.groupsOf(channels);
    Object[][] data = new Object[frames][];
    for (int t = 0; t < frames; t++) {
      data[t] = frame(source, t, dims, target, bits, maps);
    }
    List<ChannelInfo> info = new ArrayList<>();
    boolean[] look = new boolean[channels];
    for (int c = 0; c < channels; c++) {
      info.add(channelInfo(source, c, channels, maps[c]));
      look[c] = source.displayRange(c) == null;
    }
    info = withFirstLook(new Volume(stored, original, bits, data, info, null), info, look);
    String note = null;
    if (!java.util.Arrays.equals(dims, target)) {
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
    if (bitsNote != null) {
      note = note == null ? bitsNote : note + " " + bitsNote;
    }
    assert data[0].length == groups;
    return new Volume(stored, original, bits, data, info, note)
        .fromBits(source.bitsPerValue())
        .inUnit(source.unit());
  }

  /**
   * The channels' descriptions with the first look (SPEC §2, {@link AutoLevels#firstLook}) where
   * {@code look} says the source set no levels.
   */
  private static List<ChannelInfo> withFirstLook(Volume v, List<ChannelInfo> info, boolean[] look) {
    List<ChannelInfo> out = new ArrayList<>(info);
    for (int c = 0; c < out.size(); c++) {
      if (look[c] && !out.get(c).constant()) {
        out.set(c, out.get(c).withLook(AutoLevels.firstLook(v, c)));
      }
    }
    return out;
  }

  /** Heap the JVM may still allocate. */
  private static long heapLeft() {
    Runtime rt = Runtime.getRuntime();
    return rt.maxMemory() - (rt.totalMemory() - rt.freeMemory());
  }

  /**
   * How one channel's raw values become stored ones: {@code stored = round((raw − min)·scale)},
   * clamped to [0, full]; scale is 1 where storage is exact.
   */
  record Mapping(double min, double max, int full, boolean exact, boolean fixed) {

    /** A channel's description stored under this mapping. */
    ChannelInfo info(String name, double[] color, double dark, double bright) {
      return info(name, color, dark, bright, 1);
    }

    /** A channel's description stored under this mapping, with an initial opacity. */
    ChannelInfo info(String name, double[] color, double dark, double bright, double alpha) {
      return new ChannelInfo(
          name, color, dark, bright, min, max, full, exact, fixed, alpha, null, false);
    }

    static Mapping of(
        double min, double max, boolean integral, int bits, int maxRaw, boolean fixed) {
      boolean exact =
          integral
              && min == Math.rint(min)
              && max == Math.rint(max)
              && (bits == 16 || (min == 0 && max == 255))
              && max - min <= maxRaw;
      int full = exact ? (int) Math.max(1, max - min) : maxRaw;
      if (bits == 8 && exact) {
        full = maxRaw; // 8-bit data passes through as the original viewer stores it
      }
      return new Mapping(min, max, full, exact, fixed);
    }

    double scale() {
      return exact ? 1 : max > min ? full / (max - min) : 0;
    }

    int store(double raw) {
      long q = Math.round((raw - min) * scale());
      return (int) Math.max(0, Math.min(full, q));
    }
  }

  /** The stored arrays of one time point. */
  private static Object[] frame(
      VoxelSource source, int t, int[] dims, int[] target, int bits, Mapping[] maps) {
    int channels = maps.length;
    int groups = Volume.groupsOf(channels);
    Object[] out = new Object[groups];
    boolean sameGrid = java.util.Arrays.equals(dims, target);
    int voxels = target[0] * target[1] * target[2];
    int maxRaw = bits == 8 ? 255 : 65535;
    for (int g = 0; g < groups; g++) {
      int first = ChannelLayout.first(g);
      int n = new ChannelLayout(channels).groupChannels(g);
      if (sameGrid && bits == 16) {
        short[] own = source.adoptUint16Group(t, g);
        if (own != null) {
          for (int k = 0; k < n; k++) {
            storeInPlace(own, k, n, maps[first + k], source.rawScale(first + k));
          }
          out[g] = own;
          continue;
        }
      }
      byte[] own = sameGrid && bits == 8 ? source.adoptUint8Group(t, g) : null;
      boolean passThrough = own != null;
      for (int k = 0; k < n && passThrough; k++) {
        passThrough = maps[first + k].min() == 0 && maps[first + k].max() == 255;
      }
      if (passThrough) {
        out[g] = own;
        continue;
      }
      Object group = bits == 8 ? new byte[voxels * n] : (Object) new short[voxels * n];
      for (int k = 0; k < n; k++) {
        int c = first + k;
        Mapping m = maps[c];
        boolean bytesAsThey =
            sameGrid
                && group instanceof byte[] b
                && m.min() == 0
                && m.max() == 255
                && copyUint8(source, t, c, b, k, n);
        if (!bytesAsThey) {
          resample(source, t, c, dims, target, m, group, k, n);
        }
      }
      assert maxRaw > 0;
      out[g] = group;
    }
    return out;
  }

  /**
   * Turns channel k of an adopted uint16 group (wire values q, raw = offset + step·q under the
   * source's raw scale) into stored values.
   */
  private static void storeInPlace(short[] a, int k, int n, Mapping m, double[] scale) {
    if (scale != null && !(scale[0] == 0 && scale[1] == 1)) {
      double offset = scale[0];
      double step = scale[1];
      for (int i = k; i < a.length; i += n) {
        a[i] = (short) m.store(offset + step * (a[i] & 0xffff));
      }
      return;
    }
    if (m.exact() && m.min() == 0 && m.max() >= 65535) {
      return; // raw = stored
    }
    if (m.exact()) {
      int lo = (int) m.min();
      int hi = (int) m.max();
      for (int i = k; i < a.length; i += n) {
        int r = Math.max(lo, Math.min(hi, a[i] & 0xffff));
        a[i] = (short) (r - lo);
      }
      return;
    }
    for (int i = k; i < a.length; i += n) {
      a[i] = (short) m.store(a[i] & 0xffff);
    }
  }

  /**
   * Replaces time point t of a volume by time point 0 of {@code one} (same grid and channels), for
   * {@code /loadfig?time=t}. Channels whose range was fixed keep it (values outside are clamped);
   * the others widen where the new time point needs it, and every other time point is then
   * re-stored under the new range into new arrays (shifted exactly where storage stays exact, else
   * requantized), so the volume shown until now is not changed under a renderer reading it. Initial
   * levels keep their raw values.
   *
   * @throws IllegalArgumentException naming what disagrees with the volume
   */
  public static Volume replaceFrame(Volume v, VoxelSource one, int t) {
    if (t < 0 || t >= v.frames()) {
      throw new IllegalArgumentException(
          "time "
              + t
              + " is outside the image's "
              + v.frames()
              + " time points (0…"
              + (v.frames() - 1)
              + ")");
    }
    int[] dims = v.sourceGeometry().dims();
    int[] got = {one.sizeX(), one.sizeY(), one.sizeZ()};
    if (!java.util.Arrays.equals(dims, got)) {
      throw new IllegalArgumentException(
          String.format(
              "time point is %d×%d×%d, the image shown is %d×%d×%d",
              got[0], got[1], got[2], dims[0], dims[1], dims[2]));
    }
    if (one.channels() != v.channels()) {
      throw new IllegalArgumentException(
          "time point has " + one.channels() + " channels, the image shown " + v.channels());
    }
    if (one.frames() != 1) {
      throw new IllegalArgumentException(
          "a replacement carries one time point, this one " + one.frames());
    }
    if ((one.bitsPerValue() <= 8) != (v.sourceBits() <= 8)) {
      throw new IllegalArgumentException(
          "time point is "
              + (one.bitsPerValue() <= 8 ? "8" : "16")
              + "-bit, the image shown "
              + (v.sourceBits() <= 8 ? "8" : "16")
              + "-bit");
    }
    int channels = v.channels();
    int bits = v.bitDepth();
    int maxRaw = v.maxRaw();
    Mapping[] old = new Mapping[channels];
    Mapping[] maps = new Mapping[channels];
    for (int c = 0; c < channels; c++) {
      ChannelInfo ci = v.channelInfo().get(c);
      old[c] = new Mapping(ci.min(), ci.max(), ci.full(), ci.exact(), ci.rangeFixed());
      if (ci.rangeFixed()) {
        maps[c] = old[c];
        continue;
      }
      double[] fixed = one.fixedRange(c);
      double[] r = fixed != null ? fixed : rangeOf(one, c);
      double min = Math.min(ci.min(), r[0]);
      double max = Math.max(ci.max(), r[1]);
      boolean integral = ci.exact() && (one.integerValues() || (fixed == null && r[2] != 0));
      if (min == ci.min() && max == ci.max()) {
        maps[c] = old[c];
      } else {
        maps[c] = Mapping.of(min, max, integral, bits, maxRaw, false);
      }
    }
    boolean rewrite = false;
    for (int c = 0; c < channels; c++) {
      // Exact storage keeps raw − min: a larger max changes only what "full" means.
      boolean same =
          maps[c] == old[c] || (old[c].exact() && maps[c].exact() && old[c].min() == maps[c].min());
      rewrite |= !same;
    }
    java.util.Map<Object[], Object[]> restored = new java.util.IdentityHashMap<>();
    Object[][] data = new Object[v.frames()][];
    for (int s = 0; s < v.frames(); s++) {
      Object[] arrays = v.frameArrays(s);
      // Time points not sent yet share their arrays: re-store them once.
      data[s] =
          s == t
              ? null
              : rewrite ? restored.computeIfAbsent(arrays, a -> restore(v, a, old, maps)) : arrays;
    }
    data[t] = frame(one, 0, dims, v.geometry().dims(), bits, maps);
    List<ChannelInfo> info = new ArrayList<>();
    for (int c = 0; c < channels; c++) {
      ChannelInfo ci = v.channelInfo().get(c);
      Mapping m = maps[c];
      double dark = relevel(ci.dark(), old[c], m);
      double bright = Math.max(dark, relevel(ci.bright(), old[c], m));
      info.add(
          m.info(ci.name(), ci.color(), dark, bright, ci.alpha())
              .withDisplay(ci.lut(), ci.labels()));
    }
    return v.withFrame(t, data[t], info, data);
  }

  /** A normalized level under one mapping, as the same raw value under another. */
  public static double relevel(double level, double oldMin, double oldMax, double min, double max) {
    if (!(max > min)) {
      return 0;
    }
    return clamp01((oldMin + level * (oldMax - oldMin) - min) / (max - min));
  }

  private static double relevel(double level, Mapping from, Mapping to) {
    return relevel(level, from.min(), from.max(), to.min(), to.max());
  }

  /** Time point s of a volume re-stored under new mappings, into new arrays. */
  private static Object[] restore(Volume v, Object[] src, Mapping[] from, Mapping[] to) {
    Object[] out = new Object[src.length];
    for (int g = 0; g < src.length; g++) {
      int n = v.groupChannels(g);
      if (src[g] instanceof short[] a) {
        short[] b = new short[a.length];
        for (int k = 0; k < n; k++) {
          Mapping f = from[ChannelLayout.first(g) + k];
          Mapping m = to[ChannelLayout.first(g) + k];
          ChannelInfo ci = v.channelInfo().get(ChannelLayout.first(g) + k);
          boolean shift = f.exact() && m.exact();
          int d = (int) (f.min() - m.min());
          for (int i = k; i < a.length; i += n) {
            int st = a[i] & 0xffff;
            b[i] = (short) (shift ? st + d : m.store(ci.rawOf(st)));
          }
        }
        out[g] = b;
      } else {
        byte[] a = (byte[]) src[g];
        byte[] b = new byte[a.length];
        for (int k = 0; k < n; k++) {
          Mapping m = to[ChannelLayout.first(g) + k];
          ChannelInfo ci = v.channelInfo().get(ChannelLayout.first(g) + k);
          for (int i = k; i < a.length; i += n) {
            b[i] = (byte) m.store(ci.rawOf(a[i] & 0xff));
          }
        }
        out[g] = b;
      }
    }
    return out;
  }

  /**
   * The stored grid for a source grid: each side at most the texture limit, then all sides shrunk
   * by one factor until a time point fits the byte budget and a channel fits an array.
   */
  public static int[] fittedDims(int[] dims, int channels, LoadOptions options) {
    return fittedDims(dims, channels, options, options.bitDepth() == 16 ? 16 : 8);
  }

  private static int[] fittedDims(int[] dims, int channels, LoadOptions options, int bits) {
    int[] t = new int[3];
    for (int a = 0; a < 3; a++) {
      t[a] = Math.min(dims[a], options.maxTextureSize());
    }
    long bytesPerVoxel = (long) channels * (bits / 8);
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

  /** [min, max, 1 if all values are integers else 0] of a channel, known or measured. */
  private static double[] rangeOf(VoxelSource source, int c) {
    double[] known = source.knownRange(c);
    if (known != null) {
      return new double[] {known[0], known[1], source.integerValues() ? 1 : 0};
    }
    return measureRange(source, c);
  }

  private static double[] measureRange(VoxelSource source, int c) {
    float[] plane = new float[source.sizeX() * source.sizeY()];
    double min = Double.POSITIVE_INFINITY;
    double max = Double.NEGATIVE_INFINITY;
    boolean integral = true;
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
          if (integral && v != Math.rint(v)) {
            integral = Float.isNaN(v); // NaN is stored as 0 and does not spoil exactness
          }
        }
      }
    }
    if (min > max) { // all NaN
      return new double[] {0, 0, 1};
    }
    return new double[] {min, max, integral ? 1 : 0};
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
      Mapping map,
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
    if (source.labelChannel(c)) {
      // Ids are not averaged: each stored voxel takes its bin's first voxel's id.
      for (int z = 0; z < tz; z++) {
        source.readPlane(t, c, zStart[z], plane);
        for (int y = 0; y < ty; y++) {
          for (int x = 0; x < tx; x++) {
            int raw = map.store(finite(plane[xStart[x] + sx * yStart[y]]));
            int at = offset + stride * (z * planeOut + x + tx * y);
            if (bytes != null) {
              bytes[at] = (byte) raw;
            } else {
              shorts[at] = (short) raw;
            }
          }
        }
      }
      return;
    }
    double[] acc = new double[planeOut];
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
          int raw = map.store(acc[x + tx * y] / n);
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

  private static ChannelInfo channelInfo(VoxelSource source, int c, int channels, Mapping m) {
    double[] range = {m.min(), m.max()};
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
    return m.info(name != null ? name : "Channel " + (c + 1), color, dark, bright)
        .withDisplay(source.channelMap(c), source.labelChannel(c));
  }

  private static double clamp01(double v) {
    return Double.isNaN(v) ? 0 : Math.max(0, Math.min(1, v));
  }
}
