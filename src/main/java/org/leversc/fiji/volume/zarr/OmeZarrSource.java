package org.leversc.fiji.volume.zarr;

import java.io.IOException;
import java.net.URI;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import org.leversc.fiji.volume.cache.LoaderCache;
import org.leversc.fiji.volume.multires.Boxes;
import org.leversc.fiji.volume.multires.MultiResolutionSource;
import org.leversc.fiji.volume.multires.SourceChannel;
import org.leversc.fiji.volume.multires.SourceMetadata;

/**
 * An OME-Zarr image (OME-NGFF 0.4 {@code multiscales} on Zarr v2 arrays, 0.5 on Zarr v3) or a plain
 * Zarr array, in a local directory or at an http(s) URL, as a {@link MultiResolutionSource}.
 *
 * <p>{@link OmeNgff} parses the metadata (axes, levels, voxel sizes, channels); a missing axis has
 * size 1. Thread-safe: {@link #read} may be called from several threads at once.
 */
public final class OmeZarrSource implements MultiResolutionSource {

  /** Axis roles, in the order this source reports boxes. */
  private static final String ROLES = OmeNgffImage.ROLES;

  /** The largest X, Y or Z a volume may have (SPEC §2). */
  public static final int MAX_DIM = 65535;

  private final ZarrStore store;
  private final List<ZarrArray> arrays;

  /** Per role in {@link #ROLES}, the array axis that holds it, or −1. */
  private final int[] axisOf;

  private final SourceMetadata metadata;
  private final double[][] translations;
  private final String[] units;
  private final OmeNgffImage image;

  /** The image's label images ({@code labels} group), read as its last channels. */
  private final List<OmeZarrSource> labelImages;

  /** The image's own channels (before its label images). */
  private final int ownChannels;

  private OmeZarrSource(ZarrStore store, String title, List<ZarrArray> arrays, OmeNgffImage image)
      throws IOException {
    this.store = store;
    this.arrays = List.copyOf(arrays);
    this.image = image;
    this.axisOf = image.axisOfRoles();
    this.translations = image.translations();
    this.units = image.spatialUnits();
    List<SourceChannel> channelInfo = image.channels();
    int levels = arrays.size();
    int[][] dims = new int[levels][];
    long t0 = -1;
    long c0 = -1;
    for (int l = 0; l < levels; l++) {
      ZarrArray a = arrays.get(l);
      long[] shape = a.shape();
      long[] xyz = {size(shape, 'x'), size(shape, 'y'), size(shape, 'z')};
      for (int k = 0; k < 3; k++) {
        if (xyz[k] < 1 || xyz[k] > MAX_DIM) {
          throw new IOException(
              "level "
                  + l
                  + " ("
                  + store.describe(a.path())
                  + ") has "
                  + "XYZ".charAt(k)
                  + " = "
                  + xyz[k]
                  + "; each of X, Y, Z must be 1…"
                  + MAX_DIM);
        }
      }
      dims[l] = new int[] {(int) xyz[0], (int) xyz[1], (int) xyz[2]};
      long t = size(shape, 't');
      long c = size(shape, 'c');
      if (l == 0) {
        t0 = t;
        c0 = c;
      } else if (t != t0 || c != c0) {
        throw new IOException(
            "level "
                + l
                + " has "
                + t
                + " time points and "
                + c
                + " channels, level 0 has "
                + t0
                + " and "
                + c0);
      }
    }
    if (c0 < 1 || c0 > Integer.MAX_VALUE || t0 < 1 || t0 > Integer.MAX_VALUE) {
      throw new IOException(
          "the image has " + c0 + " channels and " + t0 + " time points; each must be ≥ 1");
    }
    int channels = (int) c0;
    List<SourceChannel> info = new ArrayList<>(channelInfo);
    while (info.size() < channels) {
      info.add(SourceChannel.unknown());
    }
    boolean allInteger = true;
    for (ZarrArray a : arrays) {
      allInteger &= a.dtype().integer();
    }
    this.metadata =
        new SourceMetadata(
            title,
            dims,
            image.voxelSizes(),
            channels,
            (int) t0,
            info.subList(0, channels),
            allInteger,
            unitOf(units));
    this.labelImages = List.of();
    this.ownChannels = channels;
  }

  /**
   * {@code image} with its label images as further channels, one each (SPEC §4 "Label channels": an
   * OME-Zarr {@code labels} group, as the ome-zarr library writes it).
   */
  private OmeZarrSource(OmeZarrSource image, List<OmeZarrSource> labels, List<String> names) {
    store = image.store;
    arrays = image.arrays;
    this.image = image.image;
    axisOf = image.axisOf;
    translations = image.translations;
    units = image.units;
    ownChannels = image.channels();
    List<SourceChannel> info = new ArrayList<>(image.channelInfo());
    for (String n : names) {
      info.add(SourceChannel.labelIds(n));
    }
    boolean allInteger = image.integer();
    for (OmeZarrSource l : labels) {
      allInteger &= l.integer();
    }
    metadata = image.metadata.withChannels(info, allInteger);
    labelImages = List.copyOf(labels);
  }

  /**
   * The label images of {@code image} that can be drawn with it: a multiscale image of one channel
   * with at least as many levels, each of the same X, Y, Z, and one time point or as many as the
   * image; others are left out (labels are an extra, never a reason not to show the image).
   */
  private static OmeZarrSource withLabels(
      OmeZarrSource image, ZarrStore store, LoaderCache<String, byte[]> cache) {
    List<OmeZarrSource> found = new ArrayList<>();
    List<String> names = new ArrayList<>();
    for (String name : image.image.labels()) {
      String group = ZarrArray.join(ZarrArray.join(image.image.group(), "labels"), name);
      try {
        OmeNgffImage li = OmeNgff.readGroup(store, group);
        List<ZarrArray> arrays = new ArrayList<>();
        for (ZarrArrayMetadata level : li.levels()) {
          arrays.add(new ZarrArray(store, level, cache));
        }
        OmeZarrSource l = new OmeZarrSource(store, name, arrays, li);
        boolean fits =
            l.channels() == 1
                && l.levels() >= image.levels()
                && (l.frames() == 1 || l.frames() == image.frames());
        for (int k = 0; fits && k < image.levels(); k++) {
          fits = Arrays.equals(l.dims(k), image.dims(k));
        }
        if (fits) {
          found.add(l);
          names.add(name);
        } else {
          LOG.warning(
              "the label image "
                  + name
                  + " does not match the image's levels, channels or time points; left out");
        }
      } catch (IOException | RuntimeException e) {
        LOG.warning("the label image " + name + " cannot be read, left out: " + e.getMessage());
      }
    }
    return found.isEmpty() ? image : new OmeZarrSource(image, found, names);
  }

  private static final java.util.logging.Logger LOG =
      java.util.logging.Logger.getLogger(OmeZarrSource.class.getName());

  private long size(long[] shape, char role) {
    int axis = axisOf[ROLES.indexOf(role)];
    return axis < 0 ? 1 : shape[axis];
  }

  /**
   * Opens the image at a local directory or an http(s) URL: an OME-Zarr group with {@code
   * multiscales} (also below a {@code bioformats2raw.layout} root, whose image 0 is opened), or a
   * plain Zarr array. Any file or URL may be read ({@link ZarrAccess#ANY}).
   *
   * @throws IOException saying what is there and why it cannot be read
   */
  public static OmeZarrSource open(String pathOrUrl) throws IOException {
    return open(pathOrUrl, ZarrAccess.ANY);
  }

  /**
   * As {@link #open(String)}, reading only the files and URLs {@code access} allows (checked for
   * every file opened and every URL fetched, redirects included) and no more than its limits. The
   * location is used exactly as given.
   */
  public static OmeZarrSource open(String pathOrUrl, ZarrAccess access) throws IOException {
    ZarrStore store = storeFor(pathOrUrl, access);
    try {
      return open(store, titleOf(pathOrUrl));
    } catch (IOException | RuntimeException e) {
      store.close();
      throw e;
    }
  }

  /** The store for a local directory, a {@code file:} URI or an http(s) URL. */
  public static ZarrStore storeFor(String pathOrUrl) throws IOException {
    return storeFor(pathOrUrl, ZarrAccess.ANY);
  }

  /** The store for a local directory, a {@code file:} URI or an http(s) URL, reading as allowed. */
  public static ZarrStore storeFor(String pathOrUrl, ZarrAccess access) throws IOException {
    String lower = pathOrUrl.toLowerCase(Locale.ROOT);
    if (lower.startsWith("http://") || lower.startsWith("https://")) {
      try {
        return new HttpStore(stripSlash(pathOrUrl), access);
      } catch (IllegalArgumentException e) {
        throw new IOException("not an http(s) URL: " + pathOrUrl, e);
      }
    }
    Path path;
    try {
      path = lower.startsWith("file:") ? Paths.get(URI.create(pathOrUrl)) : Paths.get(pathOrUrl);
    } catch (RuntimeException e) {
      throw new IOException("not a path or an http(s) URL: " + pathOrUrl, e);
    }
    return new DirectoryStore(path, access);
  }

  /**
   * Opens the image at the root of a store.
   *
   * @param title the title to use where the metadata names none
   */
  public static OmeZarrSource open(ZarrStore store, String title) throws IOException {
    OmeNgffImage image = OmeNgff.read(store);
    LoaderCache<String, byte[]> cache = ZarrArray.chunkCache(ZarrArray.defaultChunkBudget());
    List<ZarrArray> arrays = new ArrayList<>();
    for (ZarrArrayMetadata level : image.levels()) {
      arrays.add(new ZarrArray(store, level, cache));
    }
    OmeZarrSource source =
        new OmeZarrSource(store, image.name() == null ? title : image.name(), arrays, image);
    return image.labels().isEmpty() ? source : withLabels(source, store, cache);
  }

  private static String stripSlash(String s) {
    String out = s;
    while (out.endsWith("/") && out.length() > 1) {
      out = out.substring(0, out.length() - 1);
    }
    return out;
  }

  static String titleOf(String pathOrUrl) {
    String s = stripSlash(pathOrUrl.replace('\\', '/'));
    int slash = s.lastIndexOf('/');
    String last = slash >= 0 ? s.substring(slash + 1) : s;
    return last.isEmpty() ? pathOrUrl : last;
  }

  @Override
  public SourceMetadata sourceMetadata() {
    return metadata;
  }

  /** The translation of a level's spatial axes [x, y, z] as the metadata gives it (0 if none). */
  public double[] translation(int level) {
    return translations[checkLevel(level)].clone();
  }

  /** What the image's metadata says (axes and their units, levels, channels, labels). */
  public OmeNgffImage metadata() {
    return image;
  }

  /**
   * The spatial axes' unit (x's, else y's, else z's, as OME-NGFF names it: "micrometer", …), µm
   * where the metadata names none.
   */
  private static String unitOf(String[] units) {
    for (String u : units) {
      if (u != null && !u.isBlank()) {
        return org.leversc.fiji.math.LengthUnit.canonical(u);
      }
    }
    return org.leversc.fiji.math.LengthUnit.MICROMETRE;
  }

  /** The units of the spatial axes [x, y, z] as the metadata names them, null where none. */
  public String[] units() {
    return units.clone();
  }

  /** The Zarr array of a level. */
  public ZarrArray array(int level) {
    return arrays.get(checkLevel(level));
  }

  @Override
  public void read(int level, int time, int channel, int[] min, int[] size, float[] out)
      throws IOException {
    Boxes.check(this, level, time, channel, min, size, out);
    if (channel >= ownChannels) {
      OmeZarrSource l = labelImages.get(channel - ownChannels);
      l.read(level, Math.min(time, l.frames() - 1), 0, min, size, out);
      return;
    }
    Box b = box(level, time, channel, min, size);
    arrays.get(level).read(b.min, b.size, b.strides, out);
  }

  /** Integer arrays are read as stored values straight from their chunks, never through float. */
  @Override
  public void readStored(
      int level, int time, int channel, int[] min, int[] size, long offset, int full, short[] out)
      throws IOException {
    if (channel >= ownChannels && channel < channels()) {
      OmeZarrSource l = labelImages.get(channel - ownChannels);
      l.readStored(level, Math.min(time, l.frames() - 1), 0, min, size, offset, full, out);
      return;
    }
    ZarrArray array = arrays.get(checkLevel(level));
    if (!array.dtype().integer()) {
      MultiResolutionSource.super.readStored(level, time, channel, min, size, offset, full, out);
      return;
    }
    Boxes.check(this, level, time, channel, min, size, out.length);
    Box b = box(level, time, channel, min, size);
    array.readStored(b.min, b.size, b.strides, offset, full, out);
  }

  /** A box of one level, channel and time point in the array's own axes. */
  private record Box(long[] min, int[] size, int[] strides) {}

  private Box box(int level, int time, int channel, int[] min, int[] size) {
    ZarrArray array = arrays.get(level);
    int n = array.shape().length;
    long[] amin = new long[n];
    int[] asize = new int[n];
    int[] strides = new int[n];
    Arrays.fill(asize, 1);
    int[] roleMin = {time, channel, min[2], min[1], min[0]};
    int[] roleSize = {1, 1, size[2], size[1], size[0]};
    int[] roleStride = {0, 0, size[0] * size[1], size[0], 1};
    for (int r = 0; r < 5; r++) {
      int axis = axisOf[r];
      if (axis >= 0) {
        amin[axis] = roleMin[r];
        asize[axis] = roleSize[r];
        strides[axis] = roleStride[r];
      } else if (roleMin[r] != 0 || roleSize[r] != 1) {
        throw new IllegalArgumentException("no " + ROLES.charAt(r) + " axis to read along");
      }
    }
    return new Box(amin, asize, strides);
  }

  private int checkLevel(int level) {
    if (level < 0 || level >= arrays.size()) {
      throw new IllegalArgumentException("level " + level + " of " + arrays.size());
    }
    return level;
  }

  @Override
  public void close() {
    store.close();
  }

  /**
   * The level's values, uncompressed, labels included, against what is left of an http store's
   * {@link FetchBudget}.
   */
  @Override
  public void checkWholeLevelRead(int level) throws IOException {
    long bytes = levelBytes(level);
    store.reserveOpen(
        bytes,
        "all of level "
            + level
            + " ("
            + bytes
            + " bytes uncompressed) to derive its preview in the background; give it coarser"
            + " levels (a pyramid) or a larger budget");
  }

  /** Bytes of a level's values, every channel and time point, labels included (saturating). */
  private long levelBytes(int level) {
    ZarrArray a = arrays.get(checkLevel(level));
    long bytes = a.dtype().size();
    for (long n : a.shape()) {
      bytes = n > 0 && bytes > Long.MAX_VALUE / n ? Long.MAX_VALUE : bytes * n;
    }
    for (OmeZarrSource l : labelImages) {
      if (level < l.levels()) {
        long b = l.levelBytes(level);
        bytes = b > Long.MAX_VALUE - bytes ? Long.MAX_VALUE : bytes + b;
      }
    }
    return bytes;
  }

  /** The store's: an http store past its open's {@link FetchBudget} refuses the image. */
  @Override
  public void finishOpen() throws IOException {
    store.finishOpen();
  }

  @Override
  public String toString() {
    return "OmeZarrSource["
        + title()
        + ", "
        + levels()
        + " levels, "
        + Arrays.toString(metadata.dims(0))
        + "]";
  }
}
