package org.leversc.fiji.volume.zarr;

import com.fasterxml.jackson.databind.JsonNode;
import java.io.IOException;
import java.net.URI;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.Collections;
import java.util.Comparator;
import java.util.List;
import java.util.Locale;
import org.leversc.fiji.volume.multires.Boxes;
import org.leversc.fiji.volume.multires.MultiResolutionSource;
import org.leversc.fiji.volume.multires.SourceChannel;

/**
 * An OME-Zarr image (OME-NGFF 0.4 {@code multiscales} on Zarr v2 arrays, 0.5 on Zarr v3) or a plain
 * Zarr array, in a local directory or at an http(s) URL, as a {@link MultiResolutionSource}.
 *
 * <p>The first multiscale's axes may be any subset and order of t, c, z, y, x (y and x required); a
 * missing axis has size 1. Its datasets are the levels, finest first (sorted by size where the
 * metadata lists them otherwise); a level's voxel size is the {@code scale} of its spatial axes
 * (times the multiscale's own {@code scale}, if any). {@code omero.channels} give each channel's
 * name, colour and window. A plain array (no {@code multiscales}) is one level with voxel size 1,
 * its axes the last five of t, c, z, y, x. Thread-safe: {@link #read} may be called from several
 * threads at once.
 */
public final class OmeZarrSource implements MultiResolutionSource {

  /** Axis roles, in the order this source reports boxes. */
  private static final String ROLES = "tczyx";

  /** The largest X, Y or Z a volume may have (SPEC §2). */
  public static final int MAX_DIM = 65535;

  private final ZarrStore store;
  private final String title;
  private final List<ZarrArray> arrays;

  /** Per role in {@link #ROLES}, the array axis that holds it, or −1. */
  private final int[] axisOf;

  private final int[][] dims;
  private final double[][] voxelSizes;
  private final double[][] translations;
  private final String[] units;
  private final int channels;
  private final int frames;
  private final List<SourceChannel> channelInfo;
  private final boolean integer;

  private OmeZarrSource(
      ZarrStore store,
      String title,
      List<ZarrArray> arrays,
      int[] axisOf,
      double[][] voxelSizes,
      double[][] translations,
      String[] units,
      List<SourceChannel> channelInfo)
      throws IOException {
    this.store = store;
    this.title = title;
    this.arrays = List.copyOf(arrays);
    this.axisOf = axisOf.clone();
    this.voxelSizes = voxelSizes;
    this.translations = translations;
    this.units = units;
    int levels = arrays.size();
    dims = new int[levels][];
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
    channels = (int) c0;
    frames = (int) t0;
    List<SourceChannel> info = new ArrayList<>(channelInfo);
    while (info.size() < channels) {
      info.add(SourceChannel.unknown());
    }
    this.channelInfo = List.copyOf(info.subList(0, channels));
    boolean allInteger = true;
    for (ZarrArray a : arrays) {
      allInteger &= a.dtype().integer();
    }
    this.integer = allInteger;
  }

  private long size(long[] shape, char role) {
    int axis = axisOf[ROLES.indexOf(role)];
    return axis < 0 ? 1 : shape[axis];
  }

  /**
   * Opens the image at a local directory or an http(s) URL: an OME-Zarr group with {@code
   * multiscales} (also below a {@code bioformats2raw.layout} root, whose image 0 is opened), or a
   * plain Zarr array.
   *
   * @throws IOException saying what is there and why it cannot be read
   */
  public static OmeZarrSource open(String pathOrUrl) throws IOException {
    ZarrStore store = storeFor(pathOrUrl);
    try {
      return open(store, titleOf(pathOrUrl));
    } catch (IOException | RuntimeException e) {
      store.close();
      throw e;
    }
  }

  /** The store for a local directory, a {@code file:} URI or an http(s) URL. */
  public static ZarrStore storeFor(String pathOrUrl) throws IOException {
    String lower = pathOrUrl.toLowerCase(Locale.ROOT);
    if (lower.startsWith("http://") || lower.startsWith("https://")) {
      try {
        return new HttpStore(stripSlash(pathOrUrl));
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
    return new DirectoryStore(path);
  }

  /**
   * Opens the image at the root of a store.
   *
   * @param title the title to use where the metadata names none
   */
  public static OmeZarrSource open(ZarrStore store, String title) throws IOException {
    ChunkCache cache = new ChunkCache(ChunkCache.defaultBudget());
    String group = "";
    Metadata meta = metadata(store, group);
    if (meta != null && !meta.attrs.has("multiscales") && meta.attrs.has("bioformats2raw.layout")) {
      group = "0";
      meta = metadata(store, group);
    }
    if (meta == null || !meta.attrs.has("multiscales")) {
      if (store.get(ZarrArray.join(group, ".zarray")) != null || (meta != null && meta.array)) {
        return plainArray(store, ZarrArray.open(store, group, cache), title);
      }
      throw new IOException(
          "no OME-Zarr multiscales and no Zarr array at "
              + store.describe(group)
              + (meta == null
                  ? " (no .zattrs, .zarray or zarr.json there)"
                  : " (" + meta.file + " has no multiscales)"));
    }
    return multiscales(store, group, meta, cache, title);
  }

  /**
   * A node's attributes: Zarr v2 {@code .zattrs}, or Zarr v3 {@code zarr.json}'s {@code attributes}
   * (OME-NGFF 0.5 keeps its metadata under {@code attributes.ome}).
   */
  private record Metadata(JsonNode attrs, String file, boolean array) {}

  private static Metadata metadata(ZarrStore store, String group) throws IOException {
    String v2 = ZarrArray.join(group, ".zattrs");
    JsonNode attrs = readJson(store, v2);
    if (attrs != null) {
      return new Metadata(attrs, store.describe(v2), false);
    }
    String v3 = ZarrArray.join(group, "zarr.json");
    JsonNode node = readJson(store, v3);
    if (node == null) {
      return null;
    }
    if (node.path("zarr_format").asInt(-1) != 3) {
      throw new IOException(
          store.describe(v3) + ": zarr_format " + node.path("zarr_format") + " is not 3");
    }
    JsonNode a = node.path("attributes");
    JsonNode ome = a.has("ome") ? a.get("ome") : a;
    if (!ome.isObject()) {
      ome = ZarrArray.JSON.createObjectNode();
    }
    return new Metadata(ome, store.describe(v3), node.path("node_type").asText("").equals("array"));
  }

  private static OmeZarrSource plainArray(ZarrStore store, ZarrArray array, String title)
      throws IOException {
    int n = array.shape().length;
    if (n < 2 || n > 5) {
      throw new IOException(
          "the Zarr array at "
              + store.describe(array.path())
              + " has "
              + n
              + " dimensions; an image has 2 to 5 (t, c, z, y, x, the last ones)");
    }
    int[] axisOf = {-1, -1, -1, -1, -1};
    for (int k = 0; k < n; k++) {
      axisOf[5 - n + k] = k;
    }
    return new OmeZarrSource(
        store,
        title,
        List.of(array),
        axisOf,
        new double[][] {{1, 1, 1}},
        new double[][] {{0, 0, 0}},
        new String[] {null, null, null},
        List.of());
  }

  private static OmeZarrSource multiscales(
      ZarrStore store, String group, Metadata meta, ChunkCache cache, String fallbackTitle)
      throws IOException {
    JsonNode attrs = meta.attrs;
    String where = meta.file;
    JsonNode ms = attrs.path("multiscales");
    if (!ms.isArray() || ms.isEmpty()) {
      throw new IOException(where + ": multiscales is not a non-empty list");
    }
    JsonNode m = ms.get(0);
    JsonNode datasets = m.path("datasets");
    if (!datasets.isArray() || datasets.isEmpty()) {
      throw new IOException(where + ": multiscales[0].datasets is not a non-empty list");
    }
    List<ZarrArray> arrays = new ArrayList<>();
    for (int i = 0; i < datasets.size(); i++) {
      JsonNode path = datasets.get(i).get("path");
      if (path == null || !path.isTextual()) {
        throw new IOException(where + ": multiscales[0].datasets[" + i + "].path is not a string");
      }
      arrays.add(ZarrArray.open(store, ZarrArray.join(group, path.asText()), cache));
    }
    int ndim = arrays.get(0).shape().length;
    for (ZarrArray a : arrays) {
      if (a.shape().length != ndim) {
        throw new IOException(where + ": datasets differ in their number of dimensions");
      }
    }
    String[] axisUnits = new String[ndim];
    int[] axisOf = axes(m.get("axes"), ndim, axisUnits, where);

    // Scales (and translations) per dataset, in array axis order.
    double[] global = new double[ndim];
    Arrays.fill(global, 1);
    double[] globalShift = new double[ndim];
    applyTransforms(
        m.get("coordinateTransformations"), global, globalShift, where + " multiscales");
    int levels = arrays.size();
    double[][] scales = new double[levels][];
    double[][] shifts = new double[levels][];
    for (int i = 0; i < levels; i++) {
      double[] scale = new double[ndim];
      double[] shift = new double[ndim];
      JsonNode transforms = datasets.get(i).get("coordinateTransformations");
      if (transforms == null || transforms.isNull()) {
        // Before NGFF 0.4: voxel size 1 at level 0, the others from the ratio of shapes.
        long[] s0 = arrays.get(0).shape();
        long[] s = arrays.get(i).shape();
        for (int k = 0; k < ndim; k++) {
          scale[k] = s[k] == 0 ? 1 : (double) s0[k] / s[k];
        }
      } else {
        Arrays.fill(scale, 1);
        applyTransforms(transforms, scale, shift, where + " datasets[" + i + "]");
      }
      for (int k = 0; k < ndim; k++) {
        scale[k] *= global[k];
        shift[k] = shift[k] * global[k] + globalShift[k];
      }
      scales[i] = scale;
      shifts[i] = shift;
    }

    // Finest first, whatever order the metadata lists them in.
    Integer[] order = new Integer[levels];
    for (int i = 0; i < levels; i++) {
      order[i] = i;
    }
    long[] voxels = new long[levels];
    for (int i = 0; i < levels; i++) {
      long[] s = arrays.get(i).shape();
      long v = 1;
      for (long x : s) {
        v *= Math.max(1, x);
      }
      voxels[i] = v;
    }
    Arrays.sort(order, Comparator.comparingLong((Integer i) -> -voxels[i]));
    List<ZarrArray> sorted = new ArrayList<>();
    double[][] voxelSizes = new double[levels][];
    double[][] translations = new double[levels][];
    int xAxis = axisOf[ROLES.indexOf('x')];
    int yAxis = axisOf[ROLES.indexOf('y')];
    int zAxis = axisOf[ROLES.indexOf('z')];
    for (int l = 0; l < levels; l++) {
      int i = order[l];
      sorted.add(arrays.get(i));
      double sx = scales[i][xAxis];
      double sy = scales[i][yAxis];
      double sz = zAxis < 0 ? sx : scales[i][zAxis];
      voxelSizes[l] = new double[] {sx, sy, sz};
      translations[l] =
          new double[] {shifts[i][xAxis], shifts[i][yAxis], zAxis < 0 ? 0 : shifts[i][zAxis]};
      for (double v : voxelSizes[l]) {
        if (!(v > 0) || !Double.isFinite(v)) {
          throw new IOException(
              where
                  + ": datasets["
                  + i
                  + "] has voxel size "
                  + Arrays.toString(voxelSizes[l])
                  + "; each must be > 0");
        }
      }
    }
    String[] units = {
      axisUnits[xAxis], axisUnits[yAxis], zAxis < 0 ? axisUnits[xAxis] : axisUnits[zAxis]
    };
    String name = m.path("name").asText("");
    String title = name.isBlank() ? fallbackTitle : name;
    return new OmeZarrSource(
        store,
        title,
        sorted,
        axisOf,
        voxelSizes,
        translations,
        units,
        omeroChannels(attrs.get("omero"), where));
  }

  /** Which array axis holds each of t, c, z, y, x (−1 where none does). */
  private static int[] axes(JsonNode axes, int ndim, String[] units, String where)
      throws IOException {
    int[] axisOf = {-1, -1, -1, -1, -1};
    if (axes == null || axes.isNull()) {
      if (ndim < 2 || ndim > 5) {
        throw new IOException(where + ": " + ndim + " dimensions and no axes");
      }
      for (int k = 0; k < ndim; k++) {
        axisOf[5 - ndim + k] = k;
      }
      return axisOf;
    }
    if (!axes.isArray() || axes.size() != ndim) {
      throw new IOException(
          where
              + ": multiscales[0].axes "
              + axes
              + " does not list the arrays' "
              + ndim
              + " dimensions");
    }
    List<Integer> spatialUnnamed = new ArrayList<>();
    for (int k = 0; k < ndim; k++) {
      JsonNode a = axes.get(k);
      String name = a.isTextual() ? a.asText() : a.path("name").asText("");
      String type = a.path("type").asText("");
      units[k] = a.path("unit").isTextual() ? a.get("unit").asText() : null;
      String lower = name.toLowerCase(Locale.ROOT);
      int role = lower.length() == 1 ? ROLES.indexOf(lower.charAt(0)) : -1;
      if (role < 0) {
        if (type.equals("time")) {
          role = 0;
        } else if (type.equals("channel")) {
          role = 1;
        } else if (type.equals("space")) {
          spatialUnnamed.add(k);
          continue;
        } else {
          throw new IOException(
              where
                  + ": axis "
                  + a
                  + " is not one of t, c, z, y, x (nor of type time, channel,"
                  + " space)");
        }
      }
      if (axisOf[role] >= 0) {
        throw new IOException(where + ": two axes are " + ROLES.charAt(role));
      }
      axisOf[role] = k;
    }
    // Spatial axes with other names take the free spatial roles, x last.
    Collections.reverse(spatialUnnamed);
    for (int k : spatialUnnamed) {
      int role = axisOf[4] < 0 ? 4 : axisOf[3] < 0 ? 3 : axisOf[2] < 0 ? 2 : -1;
      if (role < 0) {
        throw new IOException(where + ": more than three spatial axes");
      }
      axisOf[role] = k;
    }
    if (axisOf[3] < 0 || axisOf[4] < 0) {
      throw new IOException(where + ": axes " + axes + " have no y and x");
    }
    return axisOf;
  }

  private static void applyTransforms(JsonNode list, double[] scale, double[] shift, String where)
      throws IOException {
    if (list == null || list.isNull()) {
      return;
    }
    if (!list.isArray()) {
      throw new IOException(where + ": coordinateTransformations is not a list");
    }
    for (JsonNode t : list) {
      String type = t.path("type").asText("");
      if (type.equals("identity")) {
        continue;
      }
      String field =
          type.equals("scale") ? "scale" : type.equals("translation") ? "translation" : null;
      if (field == null) {
        throw new IOException(
            where + ": coordinate transformation \"" + type + "\" is not supported");
      }
      JsonNode v = t.get(field);
      if (v == null || !v.isArray()) {
        throw new IOException(
            where
                + ": a "
                + type
                + " given by "
                + (t.has("path") ? "path" : "nothing")
                + " is not supported (only inline lists)");
      }
      if (v.size() != scale.length) {
        throw new IOException(
            where
                + ": "
                + type
                + " "
                + v
                + " has "
                + v.size()
                + " values for "
                + scale.length
                + " axes");
      }
      for (int k = 0; k < scale.length; k++) {
        double x = v.get(k).asDouble(Double.NaN);
        if (type.equals("scale")) {
          scale[k] *= x;
          shift[k] *= x;
        } else {
          shift[k] += x;
        }
      }
    }
  }

  private static List<SourceChannel> omeroChannels(JsonNode omero, String where)
      throws IOException {
    List<SourceChannel> out = new ArrayList<>();
    if (omero == null || !omero.path("channels").isArray()) {
      return out;
    }
    for (JsonNode ch : omero.get("channels")) {
      String name = ch.path("label").isTextual() ? ch.get("label").asText() : null;
      double[] color = color(ch.get("color"));
      JsonNode w = ch.path("window");
      out.add(
          new SourceChannel(
              name,
              color,
              number(w, "min"),
              number(w, "max"),
              number(w, "start"),
              number(w, "end")));
    }
    return out;
  }

  private static double number(JsonNode window, String field) {
    JsonNode v = window.get(field);
    return v != null && v.isNumber() ? v.asDouble() : Double.NaN;
  }

  /** "FF00FF" (a leading '#' allowed) as RGB in [0, 1]; null where it is not such a colour. */
  static double[] color(JsonNode node) {
    if (node == null || !node.isTextual()) {
      return null;
    }
    String hex = node.asText().trim();
    if (hex.startsWith("#")) {
      hex = hex.substring(1);
    }
    if (!hex.matches("[0-9a-fA-F]{6}")) {
      return null;
    }
    int rgb = Integer.parseInt(hex, 16);
    return new double[] {
      ((rgb >> 16) & 0xFF) / 255.0, ((rgb >> 8) & 0xFF) / 255.0, (rgb & 0xFF) / 255.0
    };
  }

  private static JsonNode readJson(ZarrStore store, String key) throws IOException {
    byte[] bytes = store.get(key);
    if (bytes == null) {
      return null;
    }
    try {
      return ZarrArray.JSON.readTree(bytes);
    } catch (IOException e) {
      throw new IOException("cannot parse " + store.describe(key) + ": " + e.getMessage(), e);
    }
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
  public String title() {
    return title;
  }

  @Override
  public int levels() {
    return arrays.size();
  }

  @Override
  public int[] dims(int level) {
    return dims[checkLevel(level)].clone();
  }

  @Override
  public double[] voxelSize(int level) {
    return voxelSizes[checkLevel(level)].clone();
  }

  /** The translation of a level's spatial axes [x, y, z] as the metadata gives it (0 if none). */
  public double[] translation(int level) {
    return translations[checkLevel(level)].clone();
  }

  /** The units of the spatial axes [x, y, z] as the metadata names them, null where none. */
  public String[] units() {
    return units.clone();
  }

  /** The chunk shape of a level's spatial axes [x, y, z] (1 where an axis is missing). */
  public int[] chunkShape(int level) {
    int[] chunks = arrays.get(checkLevel(level)).chunks();
    int[] out = new int[3];
    for (int k = 0; k < 3; k++) {
      int axis = axisOf[ROLES.indexOf("xyz".charAt(k))];
      out[k] = axis < 0 ? 1 : chunks[axis];
    }
    return out;
  }

  /** The Zarr array of a level. */
  public ZarrArray array(int level) {
    return arrays.get(checkLevel(level));
  }

  @Override
  public int channels() {
    return channels;
  }

  @Override
  public int frames() {
    return frames;
  }

  @Override
  public List<SourceChannel> channelInfo() {
    return channelInfo;
  }

  @Override
  public boolean integer() {
    return integer;
  }

  @Override
  public void read(int level, int time, int channel, int[] min, int[] size, float[] out)
      throws IOException {
    Boxes.check(this, level, time, channel, min, size, out);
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
    array.read(amin, asize, strides, out);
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

  @Override
  public String toString() {
    return "OmeZarrSource["
        + title
        + ", "
        + levels()
        + " levels, "
        + Arrays.toString(dims[0])
        + "]";
  }
}
