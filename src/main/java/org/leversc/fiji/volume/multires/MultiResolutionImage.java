package org.leversc.fiji.volume.multires;

import java.io.IOException;
import java.util.ArrayList;
import java.util.List;
import java.util.function.DoubleToIntFunction;
import org.leversc.fiji.DaemonThreads;
import org.leversc.fiji.math.VolumeGeometry;
import org.leversc.fiji.volume.AutoLevels;
import org.leversc.fiji.volume.ChannelColors;
import org.leversc.fiji.volume.ChannelInfo;
import org.leversc.fiji.volume.ChannelLayout;
import org.leversc.fiji.volume.StoredVolumes;
import org.leversc.fiji.volume.Volume;
import org.leversc.fiji.volume.VolumeLoader;
import org.leversc.fiji.volume.cache.LoaderCache;

/**
 * A multiresolution image opened for showing (SPEC §2a): its source (with coarser levels derived
 * where its own coarsest is too large, {@link DownsampledLevels}), the brick grid, the figure's
 * in-core {@link Volume} built from the coarsest level, and the RAM brick cache that loads finer
 * bricks in the background under the same 16-bit mapping as that volume.
 *
 * <p>The volume holds the coarsest level in full, all channels and time points, at 16 bits: read at
 * open where the source has that level, else filled in the background ({@link PreviewFill}, {@link
 * #previewFilled()}) while frames that sample what is not filled yet are previews. Its {@link
 * Volume#sourceGeometry()} is level 0's grid, so every coordinate shown, reported and picked is a
 * level-0 voxel, and its stored grid spans the same world box (voxel size level 0's box over the
 * coarsest dims, which is the coarsest level's own voxel size wherever level 0's sides are
 * multiples of the factor). Each channel's range is the metadata's {@code window.min/max} where
 * both are given, else the min and max over the coarsest level (all time points) and a level-0
 * sample (the sample's alone where the preview fills later); values outside it are clamped. Initial
 * dark/bright are {@code window.start/end} normalized, else 0 and 1; names, colours and colour maps
 * the metadata's, else the in-core loader's defaults.
 */
public final class MultiResolutionImage implements AutoCloseable {

  /** Largest side of the coarsest level shown in core; coarser levels are derived past it. */
  public static final int MAX_COARSE_SIDE = PreviewLimits.DEFAULT.maxSide();

  /** Most bytes the in-core coarsest level may take, at least. */
  public static final long MIN_COARSE_BYTES = 16L << 20;

  /** Most bytes the in-core coarsest level may take, at most. */
  public static final long MAX_COARSE_BYTES = 512L << 20;

  private final MultiResolutionSource source;
  private final BrickGrid grid;
  private final Volume volume;
  private final BrickCache cache;
  private final CacheBudgets budgets;
  private final PreviewFill fill; // null where the preview was read at open
  private final String rangeWarning; // channels whose range had to be guessed, or null

  private MultiResolutionImage(
      MultiResolutionSource source,
      BrickGrid grid,
      Volume volume,
      BrickCache cache,
      CacheBudgets budgets,
      PreviewFill fill,
      String rangeWarning) {
    this.fill = fill;
    this.rangeWarning = rangeWarning;
    this.budgets = budgets;
    this.source = source;
    this.grid = grid;
    this.volume = volume;
    this.cache = cache;
  }

  /**
   * The bytes the in-core coarsest level may take under a RAM budget: half of it, within {@link
   * #MIN_COARSE_BYTES}…{@link #MAX_COARSE_BYTES}.
   */
  public static long coarseBytes(CacheBudgets budgets) {
    return Math.max(MIN_COARSE_BYTES, Math.min(MAX_COARSE_BYTES, budgets.ramBytes() / 2));
  }

  /** {@link #open(MultiResolutionSource, CacheBudgets, PreviewLimits)} under the default limits. */
  public static MultiResolutionImage open(MultiResolutionSource source, CacheBudgets budgets)
      throws IOException {
    return open(source, budgets, PreviewLimits.DEFAULT);
  }

  /**
   * Opens a source and starts the brick cache. Where its coarsest level fits the preview (no side
   * over {@link PreviewLimits#maxSide}, at most {@link #coarseBytes}), that level is read now; else
   * coarser levels are derived ({@link DownsampledLevels}) and the preview, their coarsest, fills
   * in the background ({@link #previewFilled()}) while this returns after the metadata and a
   * time-bounded sample of level 0. The image owns the source from here on: {@link #close()} closes
   * it, as does a failed open.
   *
   * @throws IOException where the coarsest level cannot be read, or where the open's bound (a URL's
   *     byte budget) cannot cover what the preview's fill will read ({@link
   *     MultiResolutionSource#checkWholeLevelRead})
   * @throws IllegalArgumentException where the source's shape or metadata is invalid, or its
   *     preview could not be made in a bounded time (more time points than {@link
   *     PreviewLimits#maxFrames}, a preview to derive from more than {@link
   *     PreviewLimits#maxFillVoxels} voxels)
   */
  public static MultiResolutionImage open(
      MultiResolutionSource source, CacheBudgets budgets, PreviewLimits limits) throws IOException {
    try {
      return build(source, budgets, limits);
    } catch (IOException | RuntimeException e) {
      source.close();
      throw e;
    }
  }

  private static MultiResolutionImage build(
      MultiResolutionSource given, CacheBudgets budgets, PreviewLimits limits) throws IOException {
    check(given);
    DownsampledLevels.checkFrames(given, limits.maxFrames());
    MultiResolutionSource source =
        DownsampledLevels.toFit(given, limits.maxSide(), coarseBytes(budgets));
    // Derived levels: reading the preview reads the whole coarsest level the image has, so it
    // fills in the background, bounded by the voxels it may read.
    boolean lazy = source != given;
    if (lazy) {
      DownsampledLevels.checkFill(given, limits.maxFillVoxels());
      // The fill reads after finishOpen has ended the open's bound (a URL's byte budget): what it
      // will read must fit that bound now, before anything of the image is read.
      given.checkWholeLevelRead(given.levels() - 1);
    }
    BrickGrid grid = new BrickGrid(source);
    int coarsest = source.levels() - 1;
    int[] dc = source.dims(coarsest);
    int channels = source.channels();
    int frames = source.frames();
    long voxels = (long) dc[0] * dc[1] * dc[2];
    if (voxels * Math.max(ChannelLayout.GROUP, frames) > Integer.MAX_VALUE - 64) {
      throw new IllegalArgumentException(
          "coarsest level " + dc[0] + "×" + dc[1] + "×" + dc[2] + " is too large to show");
    }
    List<SourceChannel> meta = source.channelInfo();
    ChannelLayout layout = new ChannelLayout(channels);
    short[][][] data = new short[frames][layout.groups()][];
    for (int t = 0; t < frames; t++) {
      for (int g = 0; g < layout.groups(); g++) {
        data[t][g] = new short[(int) layout.groupLength(g, voxels)];
      }
    }
    List<ChannelInfo> info = new ArrayList<>();
    List<String> guessed = new ArrayList<>(); // channels whose range no value gave
    long[][] looks = new long[channels][]; // level-0 histograms of channels given no levels
    AutoLevels.Look[] sampledLooks = new AutoLevels.Look[channels]; // lazy: from the sample
    DoubleToIntFunction[] stores = new DoubleToIntFunction[channels];
    for (int c = 0; c < channels; c++) {
      SourceChannel m =
          c < meta.size() && meta.get(c) != null ? meta.get(c) : SourceChannel.unknown();
      float[][] values = lazy ? new float[0][] : new float[frames][(int) voxels];
      if (!lazy) {
        readLevel(source, coarsest, c, values);
      }
      // Level 0 itself, sampled, where the preview is coarser: averaging lowers the peaks, so
      // the coarsest level's range and histogram would clip the brightest values.
      Sample sample = coarsest == 0 ? null : level0Sample(source, c);
      float[] fine = sample == null ? null : sample.values();
      double min = m.min();
      double max = m.max();
      if (!(Double.isFinite(min) && Double.isFinite(max) && max >= min)) {
        double[] r = range(values);
        if (lazy) {
          // Only the sample is known at open: its range, or the whole 16 bits where it has no
          // number (every box timed out), so that nothing is drawn as constant. The preview's
          // stored values follow that range, so it stays: /info says it is a guess.
          boolean none = allNaN(fine);
          r = none ? new double[] {0, source.integer() ? 65535 : 1} : range(new float[][] {fine});
          if (none) {
            String name = m.name() != null && !m.name().isBlank() ? m.name() : "Channel " + (c + 1);
            guessed.add(name + " (" + (source.integer() ? "0…65535" : "0…1") + ")");
          }
        } else if (fine != null) {
          double[] f = range(new float[][] {fine});
          if (f[1] >= f[0] && !(f[0] == 0 && f[1] == 0 && allNaN(fine))) {
            r = new double[] {Math.min(r[0], f[0]), Math.max(r[1], f[1])};
          }
        }
        min = r[0];
        max = r[1];
      }
      double dark = 0;
      double bright = 1;
      if (max > min) {
        if (Double.isFinite(m.start())) {
          dark = clamp01((m.start() - min) / (max - min));
        }
        if (Double.isFinite(m.end())) {
          bright = clamp01((m.end() - min) / (max - min));
        }
        bright = Math.max(dark, bright);
      }
      double[] color = m.color();
      if (color == null || color.length != 3) {
        color = ChannelColors.defaultColor(c, channels);
      }
      String name = m.name() != null && !m.name().isBlank() ? m.name() : "Channel " + (c + 1);
      ChannelInfo ci =
          StoredVolumes.channel16(name, color, dark, bright, min, max, source.integer());
      if (m.labels() || m.lut() != null) {
        ci = ci.withDisplay(m.lut(), m.labels());
      }
      info.add(ci);
      DoubleToIntFunction store = StoredVolumes.storing(ci);
      stores[c] = store;
      if (!Double.isFinite(m.start()) && !Double.isFinite(m.end())) {
        looks[c] = new long[65536];
        for (float[] a : fine != null ? new float[][] {fine} : values) {
          for (float x : a) {
            if (!Float.isNaN(x)) {
              looks[c][store.applyAsInt(x)]++;
            }
          }
        }
        if (lazy && !ci.constant()) {
          sampledLooks[c] = sampleLook(sample, ci, looks[c], channels, dc, source);
        }
      }
      if (lazy) {
        continue; // the preview's values come from the fill
      }
      int g = ChannelLayout.group(c);
      int n = layout.stride(c);
      int slot = ChannelLayout.slot(c);
      for (int t = 0; t < frames; t++) {
        short[] out = data[t][g];
        float[] in = values[t];
        for (int i = 0, j = slot; i < in.length; i++, j += n) {
          out[j] = (short) store.applyAsInt(in[i]);
        }
      }
    }
    int[] d0 = source.dims(0);
    double[] s0 = source.voxelSize(0);
    VolumeLoader.checkVoxelSize(s0);
    double[] sc = new double[3];
    for (int a = 0; a < 3; a++) {
      sc[a] = s0[a] * d0[a] / dc[a]; // N'·s' = N·s: the same world box as level 0
    }
    VolumeGeometry level0 = new VolumeGeometry(d0, s0);
    VolumeGeometry stored = new VolumeGeometry(dc, sc);
    String note = note(source, given);
    String rangeWarning =
        guessed.isEmpty()
            ? null
            : "no value of the level-0 sample could be read at open, so the value range is a guess"
                + " and values outside it are clamped: "
                + String.join(", ", guessed)
                + " (the metadata's window min/max sets it)";
    if (lazy) {
      for (int c = 0; c < channels; c++) {
        if (sampledLooks[c] != null) {
          info.set(c, info.get(c).withLook(sampledLooks[c]));
        }
      }
      // What the open had to read is read: a bound on the open (a URL's byte budget) is checked
      // and ends here, so that the fill's reads count as the image being viewed.
      given.finishOpen();
      Volume volume = StoredVolumes.volume16(stored, level0, data, info, note, source.unit());
      BrickCache cache = new BrickCache(new BrickReader(source, grid, info), budgets.ramBytes());
      long sourceVoxels = 1;
      int[] dg = given.dims(given.levels() - 1);
      for (int a = 0; a < 3; a++) {
        sourceVoxels *= (dg[a] + dc[a] - 1) / dc[a];
      }
      PreviewFill fill =
          new PreviewFill(
              source, coarsest, data, stores, sourceVoxels, limits.publishMillis(), FILL_THREADS);
      MultiResolutionImage image =
          new MultiResolutionImage(source, grid, volume, cache, budgets, fill, rangeWarning);
      fill.start(volume);
      return image;
    }
    Volume volume = StoredVolumes.volume16(stored, level0, data, info, note, source.unit());
    // The first look (SPEC §2) where the metadata gave no levels: levels from level 0's sample,
    // the opacity from the preview's rays (the same box).
    boolean looked = false;
    for (int c = 0; c < channels; c++) {
      if (looks[c] != null && !info.get(c).constant()) {
        info.set(c, info.get(c).withLook(AutoLevels.firstLook(volume, c, looks[c])));
        looked = true;
      }
    }
    if (looked) {
      volume = StoredVolumes.volume16(stored, level0, data, info, note, source.unit());
    }
    BrickCache cache = new BrickCache(new BrickReader(source, grid, info), budgets.ramBytes());
    return new MultiResolutionImage(source, grid, volume, cache, budgets, null, null);
  }

  /** Workers that fill a derived preview: as many as the brick loaders (2…4). */
  public static final int FILL_THREADS = BrickCache.DEFAULT_THREADS;

  /**
   * The first look of one channel of an image whose preview is not read yet: the levels from the
   * level-0 histogram, the opacity from the rays through a mosaic of the level-0 sample's boxes
   * (each box in its place of a grid, the grid spanning level 0's world box), counted as the
   * preview's rays would be.
   */
  private static AutoLevels.Look sampleLook(
      Sample sample, ChannelInfo ci, long[] hist, int channels, int[] dc, MultiResolutionSource s) {
    int[] e = sample.edge();
    int[] n = sample.count();
    int[] m = {n[0] * e[0], n[1] * e[1], n[2] * e[2]};
    int times = sample.times();
    int per = e[0] * e[1] * e[2];
    DoubleToIntFunction store = StoredVolumes.storing(ci);
    short[][][] data = new short[times][1][m[0] * m[1] * m[2]];
    float[] v = sample.values();
    int box = 0;
    for (int t = 0; t < times; t++) {
      for (int i = 0; i < n[0]; i++) {
        for (int j = 0; j < n[1]; j++) {
          for (int k = 0; k < n[2]; k++, box++) {
            for (int z = 0; z < e[2]; z++) {
              for (int y = 0; y < e[1]; y++) {
                for (int x = 0; x < e[0]; x++) {
                  float f = v[per * box + x + e[0] * (y + e[1] * z)];
                  int to = i * e[0] + x + m[0] * (j * e[1] + y + m[1] * (k * e[2] + z));
                  data[t][0][to] = Float.isNaN(f) ? 0 : (short) store.applyAsInt(f);
                }
              }
            }
          }
        }
      }
    }
    int[] d0 = s.dims(0);
    double[] s0 = s.voxelSize(0);
    double[] sm = new double[3];
    double[] sp = new double[3];
    for (int a = 0; a < 3; a++) {
      sm[a] = s0[a] * d0[a] / m[a];
      sp[a] = s0[a] * d0[a] / dc[a];
    }
    double finestM = Math.min(sm[0], Math.min(sm[1], sm[2]));
    double finestP = Math.min(sp[0], Math.min(sp[1], sp[2]));
    double[] steps = new double[3];
    for (int a = 0; a < 3; a++) {
      // A preview ray along a crosses dc[a] voxels of sp[a] / finestP samples each; a mosaic ray
      // m[a] voxels of sm[a] / finestM samples.
      steps[a] = ((double) dc[a] / m[a]) * (sp[a] / finestP) / (sm[a] / finestM);
    }
    VolumeGeometry g = new VolumeGeometry(m, sm);
    Volume mosaic = StoredVolumes.volume16(g, g, data, List.of(ci), null);
    return AutoLevels.firstLook(mosaic, 0, hist, channels, steps);
  }

  /** Planes and rows of one box of the parallel read of the coarsest level. */
  static final int OPEN_BOX = 64;

  /**
   * Reads one channel of a whole level, every time point, in boxes of {@link #OPEN_BOX} planes and
   * rows (whole rows: chunk-aligned for chunks that divide 64) on a few threads, since a remote
   * store's latency, not decoding, bounds the first preview.
   */
  private static void readLevel(MultiResolutionSource s, int level, int c, float[][] out)
      throws IOException {
    int[] d = s.dims(level);
    List<int[]> boxes = new ArrayList<>(); // t, y0, yn, z0, zn
    for (int t = 0; t < out.length; t++) {
      for (int z0 = 0; z0 < d[2]; z0 += OPEN_BOX) {
        for (int y0 = 0; y0 < d[1]; y0 += OPEN_BOX) {
          boxes.add(
              new int[] {t, y0, Math.min(OPEN_BOX, d[1] - y0), z0, Math.min(OPEN_BOX, d[2] - z0)});
        }
      }
    }
    IoTask read =
        b -> {
          int[] size = {d[0], b[2], b[4]};
          float[] buf = new float[size[0] * size[1] * size[2]];
          s.read(level, b[0], c, new int[] {0, b[1], b[3]}, size, buf);
          for (int z = 0; z < size[2]; z++) {
            System.arraycopy(
                buf,
                d[0] * size[1] * z,
                out[b[0]],
                d[0] * (b[1] + d[1] * (b[3] + z)),
                d[0] * size[1]);
          }
        };
    int threads = Math.min(BrickCache.DEFAULT_THREADS, boxes.size());
    if (threads <= 1) {
      for (int[] b : boxes) {
        read.run(b);
      }
      return;
    }
    java.util.concurrent.ExecutorService pool =
        java.util.concurrent.Executors.newFixedThreadPool(
            threads, DaemonThreads.named("leversc-open-" + s.title()));
    try {
      List<java.util.concurrent.Future<?>> done = new ArrayList<>();
      for (int[] b : boxes) {
        done.add(
            pool.submit(
                () -> {
                  read.run(b);
                  return null;
                }));
      }
      for (java.util.concurrent.Future<?> f : done) {
        try {
          f.get();
        } catch (java.util.concurrent.ExecutionException e) {
          if (e.getCause() instanceof IOException io) {
            throw io;
          }
          if (e.getCause() instanceof RuntimeException re) {
            throw re;
          }
          throw new IOException("reading level " + level + ": " + e.getCause(), e.getCause());
        } catch (InterruptedException e) {
          Thread.currentThread().interrupt();
          throw new IOException("interrupted reading level " + level, e);
        }
      }
    } finally {
      pool.shutdownNow();
    }
  }

  /** A box read that may fail. */
  @FunctionalInterface
  private interface IoTask {
    void run(int[] box) throws IOException;
  }

  private static String note(MultiResolutionSource source, MultiResolutionSource given) {
    int[] d0 = source.dims(0);
    int[] dc = source.dims(source.levels() - 1);
    String s =
        String.format(
            "Multiresolution: %d levels, %d×%d×%d at level 0; the preview is level %d (%d×%d×%d)"
                + " and finer bricks load as the view needs them; coordinates stay level-0"
                + " voxels.",
            source.levels(), d0[0], d0[1], d0[2], source.levels() - 1, dc[0], dc[1], dc[2]);
    if (source != given) {
      s +=
          String.format(
              " Levels %d…%d are derived by 2× averaging; the preview fills in the background.",
              given.levels(), source.levels() - 1);
    }
    return s;
  }

  private static void check(MultiResolutionSource s) {
    if (s.levels() < 1) {
      throw new IllegalArgumentException("a multiresolution image needs at least one level");
    }
    if (s.channels() < 1 || s.frames() < 1) {
      throw new IllegalArgumentException(
          "a multiresolution image needs at least one channel and one time point, got "
              + s.channels()
              + " and "
              + s.frames());
    }
    for (int l = 0; l < s.levels(); l++) {
      int[] d = s.dims(l);
      for (int a = 0; a < 3; a++) {
        if (d[a] < 1 || d[a] > 65535) {
          throw new IllegalArgumentException(
              "level " + l + " has " + d[a] + " voxels along " + "xyz".charAt(a) + "; 1…65535");
        }
      }
      VolumeLoader.checkVoxelSize(s.voxelSize(l));
    }
  }

  /** Boxes a side of the level-0 sample, and their edge in voxels. */
  static final int SAMPLE_BOXES = 4;

  static final int SAMPLE_EDGE = 32;

  /** How long opening waits for the level-0 sample at most. */
  static final long SAMPLE_MILLIS = 3000;

  /**
   * A sample of level 0 of one channel spread over all of it: up to {@value #SAMPLE_BOXES}³ boxes
   * of {@value #SAMPLE_EDGE}³ voxels on a regular grid, at the first and last time points, read in
   * parallel for at most {@value #SAMPLE_MILLIS} ms; a box that cannot be read by then is left out
   * (NaN).
   */
  /**
   * A level-0 sample: {@code count} boxes a side of {@code edge} voxels, at {@code times} time
   * points, box after box (time slowest, then x, y, z index; z fastest), each box x fastest.
   */
  record Sample(float[] values, int[] edge, int[] count, int times) {}

  private static Sample level0Sample(MultiResolutionSource s, int c) {
    int[] d = s.dims(0);
    int[] edge = new int[3];
    int[] count = new int[3];
    for (int a = 0; a < 3; a++) {
      edge[a] = Math.min(SAMPLE_EDGE, d[a]);
      count[a] = Math.min(SAMPLE_BOXES, (d[a] + edge[a] - 1) / edge[a]);
    }
    int[] times = s.frames() > 1 ? new int[] {0, s.frames() - 1} : new int[] {0};
    List<int[]> boxes = new ArrayList<>(); // t, x0, y0, z0
    for (int t : times) {
      for (int i = 0; i < count[0]; i++) {
        for (int j = 0; j < count[1]; j++) {
          for (int k = 0; k < count[2]; k++) {
            boxes.add(
                new int[] {
                  t,
                  spread(i, count[0], d[0], edge[0]),
                  spread(j, count[1], d[1], edge[1]),
                  spread(k, count[2], d[2], edge[2])
                });
          }
        }
      }
    }
    int per = edge[0] * edge[1] * edge[2];
    float[] out = new float[per * boxes.size()];
    // Read on daemon threads under a deadline: a slow store (or a read that never returns)
    // costs the first look at most SAMPLE_MILLIS of the open, and boxes not read by then are
    // left out; each box lands in its own array, so a late read writes nothing shared.
    java.util.concurrent.atomic.AtomicReferenceArray<float[]> done =
        new java.util.concurrent.atomic.AtomicReferenceArray<>(boxes.size());
    java.util.concurrent.ExecutorService pool =
        java.util.concurrent.Executors.newFixedThreadPool(
            Math.min(BrickCache.DEFAULT_THREADS, boxes.size()),
            DaemonThreads.named("leversc-sample-" + s.title()));
    for (int b = 0; b < boxes.size(); b++) {
      int at = b;
      pool.execute(
          () -> {
            int[] box = boxes.get(at);
            float[] buf = new float[per];
            try {
              s.read(0, box[0], c, new int[] {box[1], box[2], box[3]}, edge, buf);
              done.set(at, buf);
            } catch (IOException | RuntimeException e) {
              // A damaged chunk costs its box of the sample, not the image: the bricks that
              // need it report it when they are drawn.
            }
          });
    }
    pool.shutdown();
    try {
      pool.awaitTermination(SAMPLE_MILLIS, java.util.concurrent.TimeUnit.MILLISECONDS);
    } catch (InterruptedException e) {
      Thread.currentThread().interrupt();
    }
    pool.shutdownNow();
    java.util.Arrays.fill(out, Float.NaN);
    for (int b = 0; b < boxes.size(); b++) {
      float[] buf = done.get(b);
      if (buf != null) {
        System.arraycopy(buf, 0, out, per * b, per);
      }
    }
    return new Sample(out, edge, count, times.length);
  }

  /** Start of box i of n boxes of an edge spread evenly over a side. */
  private static int spread(int i, int n, int side, int edge) {
    return n <= 1 ? (side - edge) / 2 : (int) ((long) i * (side - edge) / (n - 1));
  }

  private static boolean allNaN(float[] a) {
    for (float v : a) {
      if (!Float.isNaN(v)) {
        return false;
      }
    }
    return true;
  }

  /** [min, max] over arrays, NaN ignored; [0, 0] where there is no number. */
  private static double[] range(float[][] values) {
    double min = Double.POSITIVE_INFINITY;
    double max = Double.NEGATIVE_INFINITY;
    for (float[] a : values) {
      for (float v : a) {
        if (v < min) {
          min = v;
        }
        if (v > max) {
          max = v;
        }
      }
    }
    return min > max ? new double[] {0, 0} : new double[] {min, max};
  }

  private static double clamp01(double v) {
    return Double.isNaN(v) ? 0 : Math.max(0, Math.min(1, v));
  }

  /** The source, with any derived levels. */
  public MultiResolutionSource source() {
    return source;
  }

  /** What the viewer says about it: rendered out of core, its levels and cache budgets. */
  public String summary() {
    int[] d = grid.level(0).dims();
    return String.format(
        java.util.Locale.ROOT,
        "rendered out of core from %d levels (level 0: %d×%d×%d); GPU cache %d MiB, RAM cache %d"
            + " MiB",
        grid.levels(),
        d[0],
        d[1],
        d[2],
        budgets.gpuBytes() >> 20,
        budgets.ramBytes() >> 20);
  }

  /** The budgets it was opened with: its RAM cache's, and the GPU pool's its figure uses. */
  public CacheBudgets budgets() {
    return budgets;
  }

  /** The bricks of every level, derived ones included. */
  public BrickGrid grid() {
    return grid;
  }

  /** The figure's in-core volume: the coarsest level, in level 0's grid. */
  public Volume volume() {
    return volume;
  }

  /** The RAM brick cache. */
  public BrickCache cache() {
    return cache;
  }

  /** [X, Y, Z] of each level, finest first (SPEC §2a {@code ResolutionLevels}). */
  public List<int[]> resolutionLevels() {
    List<int[]> out = new ArrayList<>();
    for (int l = 0; l < grid.levels(); l++) {
      out.add(grid.level(l).dims());
    }
    return out;
  }

  /**
   * The raw value of one channel at a level-0 voxel, read from the source (not the cache).
   *
   * @throws IOException where the source cannot read it
   * @throws IllegalArgumentException where the voxel, channel or time point is outside the image
   */
  public double raw(int time, int channel, int x, int y, int z) throws IOException {
    checkVoxel(time, x, y, z);
    if (channel < 0 || channel >= source.channels()) {
      throw new IllegalArgumentException(
          "channel " + channel + " outside 0…" + (source.channels() - 1));
    }
    float[] v = new float[1];
    source.read(0, time, channel, new int[] {x, y, z}, new int[] {1, 1, 1}, v);
    return v[0];
  }

  /** Raw values of every channel at a level-0 voxel. */
  public double[] raw(int time, int x, int y, int z) throws IOException {
    checkVoxel(time, x, y, z);
    double[] out = new double[source.channels()];
    for (int c = 0; c < out.length; c++) {
      out[c] = raw(time, c, x, y, z);
    }
    return out;
  }

  private void checkVoxel(int time, int x, int y, int z) {
    int[] d = grid.level(0).dims();
    if (x < 0 || y < 0 || z < 0 || x >= d[0] || y >= d[1] || z >= d[2]) {
      throw new IllegalArgumentException(
          "voxel ("
              + x
              + ", "
              + y
              + ", "
              + z
              + ") outside level 0 "
              + java.util.Arrays.toString(d));
    }
    if (time < 0 || time >= source.frames()) {
      throw new IllegalArgumentException("time " + time + " outside 0…" + (source.frames() - 1));
    }
  }

  /**
   * Whether the in-core preview holds all of its values: at once where it was read at open, else
   * once its background fill has read every part (a part that failed counts as read).
   */
  public boolean previewFilled() {
    return fill == null || fill.complete();
  }

  /**
   * Waits up to {@code millis} for {@link #previewFilled()} (scripts and tests); whether it is.
   *
   * @throws InterruptedException where the caller is interrupted meanwhile
   */
  public boolean awaitPreviewFilled(long millis) throws InterruptedException {
    return fill == null || fill.await(millis);
  }

  /** The share of the preview filled so far, 0…1. */
  public double previewFraction() {
    return fill == null ? 1 : fill.fraction();
  }

  /**
   * Whether a frame may count on the preview wherever it samples the coarsest level's bricks {@code
   * keys} (other levels' keys are ignored): always once {@link #previewFilled()}; while it fills,
   * where those bricks and the ones around them are filled, and then the fill reads those first.
   * Never waits.
   */
  public boolean previewReady(List<BrickKey> keys) {
    return fill == null || fill.ready(keys);
  }

  /**
   * Who hears that more of the preview is filled, at most every {@link
   * PreviewLimits#publishMillis()} and once when it is full (a figure draws again). Nothing is
   * heard where the preview was read at open.
   */
  public void addPreviewListener(Runnable r) {
    if (fill != null) {
      fill.addListener(r);
    }
  }

  /** Stops telling {@code r} about the preview. */
  public void removePreviewListener(Runnable r) {
    if (fill != null) {
      fill.removeListener(r);
    }
  }

  /** Bricks whose last read failed, oldest first. */
  public List<LoaderCache.Failure<BrickKey>> errors() {
    return cache.errors();
  }

  /**
   * One line for {@code /info} and the window: how many bricks failed and the first failure's
   * message, the parts of a filling preview that failed, and the channels whose value range had to
   * be guessed at open (no value of the level-0 sample could be read); null where none of these.
   */
  public String errorSummary() {
    List<LoaderCache.Failure<BrickKey>> f = cache.errors();
    String preview = fill == null ? null : fill.failureSummary();
    if (rangeWarning != null) {
      preview = preview == null ? rangeWarning : rangeWarning + "; " + preview;
    }
    if (f.isEmpty()) {
      return preview == null
          ? null
          : Character.toUpperCase(preview.charAt(0)) + preview.substring(1);
    }
    String bricks =
        f.size() == 1
            ? "A brick failed to load: " + f.get(0).message()
            : f.size() + " bricks failed to load; the first: " + f.get(0).message();
    return preview == null ? bricks : bricks + "; " + preview;
  }

  /** Stops the preview's fill and the loaders (waiting for neither) and closes the source. */
  @Override
  public void close() {
    if (fill != null) {
      fill.close();
    }
    cache.close();
    source.close();
  }
}
