package org.leversc.fiji.volume.zarr;

import com.fasterxml.jackson.databind.JsonNode;
import java.io.IOException;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.Collections;
import java.util.Comparator;
import java.util.List;
import java.util.Locale;
import org.leversc.fiji.volume.multires.SourceChannel;

/**
 * Parses OME-NGFF metadata into an {@link OmeNgffImage}: the first {@code multiscales} entry of an
 * image group (also below a {@code bioformats2raw.layout} root, whose image 0 is read), its axes
 * (any subset and order of t, c, z, y, x; y and x required; spatial axes with other names take the
 * free spatial roles, x last), its datasets as levels, finest first (sorted by size where the
 * metadata lists them otherwise), each level's voxel size and translation from its {@code
 * coordinateTransformations} (times the multiscale's own), {@code omero.channels} and the {@code
 * labels} group's list. A plain Zarr array (no {@code multiscales}) is one level of voxel size 1,
 * its axes the last ones of t, c, z, y, x.
 */
public final class OmeNgff {

  /** The most datasets a multiscale may list (a 2× pyramid of 65535 voxels has 17 levels). */
  public static final int MAX_LEVELS = 64;

  /** The smallest voxel size taken (in any unit: 1e-20 m is far below an atom). */
  public static final double MIN_VOXEL_SIZE = 1e-20;

  /** The largest voxel size taken. */
  public static final double MAX_VOXEL_SIZE = 1e20;

  /** How much larger one axis's voxel size may be than another's. */
  public static final double MAX_ANISOTROPY = 1e6;

  private OmeNgff() {}

  /**
   * A node's attributes: Zarr v2 {@code .zattrs}, or Zarr v3 {@code zarr.json}'s {@code attributes}
   * (OME-NGFF 0.5 keeps its metadata under {@code attributes.ome}).
   *
   * @param attrs the attributes (an object)
   * @param file the file they were read from, for messages
   * @param array whether the node is a Zarr v3 array
   */
  private record NodeAttributes(JsonNode attrs, String file, boolean array) {}

  /**
   * Reads the image at the root of a store.
   *
   * @throws IOException saying what is there and why it cannot be read
   */
  public static OmeNgffImage read(ZarrStore store) throws IOException {
    String group = "";
    NodeAttributes meta = attributes(store, group);
    if (meta != null && !meta.attrs.has("multiscales") && meta.attrs.has("bioformats2raw.layout")) {
      group = "0";
      meta = attributes(store, group);
    }
    if (meta == null || !meta.attrs.has("multiscales")) {
      JsonNode zarray = ZarrJson.read(store, ZarrArray.join(group, ".zarray"));
      if (zarray != null || (meta != null && meta.array)) {
        return plainArray(store, group);
      }
      throw new IOException(
          "no OME-Zarr multiscales and no Zarr array at "
              + store.describe(group)
              + (meta == null
                  ? " (no .zattrs, .zarray or zarr.json there)"
                  : " (" + meta.file + " has no multiscales)"));
    }
    return multiscales(store, group, meta);
  }

  /**
   * Reads the multiscale image of a group below the root (a label image, {@code labels/NAME}).
   *
   * @throws IOException where the group holds no multiscales
   */
  public static OmeNgffImage readGroup(ZarrStore store, String group) throws IOException {
    NodeAttributes meta = attributes(store, group);
    if (meta == null || !meta.attrs.has("multiscales")) {
      throw new IOException("no OME-Zarr multiscales at " + store.describe(group));
    }
    return multiscales(store, group, meta);
  }

  private static NodeAttributes attributes(ZarrStore store, String group) throws IOException {
    String v2 = ZarrArray.join(group, ".zattrs");
    JsonNode attrs = ZarrJson.read(store, v2);
    if (attrs != null) {
      return new NodeAttributes(attrs, store.describe(v2), false);
    }
    String v3 = ZarrArray.join(group, "zarr.json");
    JsonNode node = ZarrJson.read(store, v3);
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
      ome = ZarrJson.JSON.createObjectNode();
    }
    return new NodeAttributes(
        ome, store.describe(v3), node.path("node_type").asText("").equals("array"));
  }

  private static OmeNgffImage plainArray(ZarrStore store, String group) throws IOException {
    ZarrArrayMetadata array = ZarrArrayMetadata.read(store, group);
    int n = array.shape().length;
    if (n < 2 || n > 5) {
      throw new IOException(
          "the Zarr array at "
              + store.describe(array.path())
              + " has "
              + n
              + " dimensions; an image has 2 to 5 (t, c, z, y, x, the last ones)");
    }
    return new OmeNgffImage(
        group,
        null,
        List.of(array),
        defaultAxes(n),
        new double[][] {{1, 1, 1}},
        new double[][] {{0, 0, 0}},
        List.of(),
        List.of());
  }

  /** The last {@code n} of t, c, z, y, x, with no types or units. */
  private static List<OmeNgffImage.Axis> defaultAxes(int n) {
    List<OmeNgffImage.Axis> out = new ArrayList<>();
    for (int k = 0; k < n; k++) {
      char role = OmeNgffImage.ROLES.charAt(5 - n + k);
      out.add(new OmeNgffImage.Axis(String.valueOf(role), role, null, null));
    }
    return out;
  }

  private static OmeNgffImage multiscales(ZarrStore store, String group, NodeAttributes meta)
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
    if (datasets.size() > MAX_LEVELS) {
      throw new IOException(
          where
              + ": multiscales[0].datasets lists "
              + datasets.size()
              + " levels, more than the "
              + MAX_LEVELS
              + " this reader takes");
    }
    List<ZarrArrayMetadata> arrays = new ArrayList<>();
    for (int i = 0; i < datasets.size(); i++) {
      JsonNode path = datasets.get(i).get("path");
      if (path == null || !path.isTextual()) {
        throw new IOException(where + ": multiscales[0].datasets[" + i + "].path is not a string");
      }
      arrays.add(ZarrArrayMetadata.read(store, ZarrArray.join(group, path.asText())));
    }
    int ndim = arrays.get(0).shape().length;
    for (ZarrArrayMetadata a : arrays) {
      if (a.shape().length != ndim) {
        throw new IOException(where + ": datasets differ in their number of dimensions");
      }
    }
    List<OmeNgffImage.Axis> axes = axes(m.get("axes"), ndim, where);
    int xAxis = indexOf(axes, 'x');
    int yAxis = indexOf(axes, 'y');
    int zAxis = indexOf(axes, 'z');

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
    long[] voxels = new long[levels];
    for (int i = 0; i < levels; i++) {
      order[i] = i;
      long v = 1;
      for (long x : arrays.get(i).shape()) {
        v *= Math.max(1, x);
      }
      voxels[i] = v;
    }
    Arrays.sort(order, Comparator.comparingLong((Integer i) -> -voxels[i]));
    List<ZarrArrayMetadata> sorted = new ArrayList<>();
    double[][] voxelSizes = new double[levels][];
    double[][] translations = new double[levels][];
    for (int l = 0; l < levels; l++) {
      int i = order[l];
      sorted.add(arrays.get(i));
      double sx = scales[i][xAxis];
      double sy = scales[i][yAxis];
      double sz = zAxis < 0 ? sx : scales[i][zAxis];
      voxelSizes[l] = new double[] {sx, sy, sz};
      translations[l] =
          new double[] {shifts[i][xAxis], shifts[i][yAxis], zAxis < 0 ? 0 : shifts[i][zAxis]};
      double least = Double.POSITIVE_INFINITY;
      double most = 0;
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
        least = Math.min(least, v);
        most = Math.max(most, v);
      }
      // Sizes a frame can be computed with: 4.9e-324 is > 0, but the world box it spans is 0.
      if (least < MIN_VOXEL_SIZE || most > MAX_VOXEL_SIZE || most / least > MAX_ANISOTROPY) {
        throw new IOException(
            where
                + ": datasets["
                + i
                + "] has voxel size "
                + Arrays.toString(voxelSizes[l])
                + "; each must lie within "
                + MIN_VOXEL_SIZE
                + "…"
                + MAX_VOXEL_SIZE
                + ", and the largest be at most "
                + MAX_ANISOTROPY
                + " times the smallest");
      }
    }
    String name = m.path("name").asText("");
    return new OmeNgffImage(
        group,
        name.isBlank() ? null : name,
        sorted,
        axes,
        voxelSizes,
        translations,
        omeroChannels(attrs.get("omero")),
        labels(store, group));
  }

  private static int indexOf(List<OmeNgffImage.Axis> axes, char role) {
    for (int k = 0; k < axes.size(); k++) {
      if (axes.get(k).role() == role) {
        return k;
      }
    }
    return -1;
  }

  /** The axes, each with the role it plays. */
  private static List<OmeNgffImage.Axis> axes(JsonNode axes, int ndim, String where)
      throws IOException {
    if (axes == null || axes.isNull()) {
      if (ndim < 2 || ndim > 5) {
        throw new IOException(where + ": " + ndim + " dimensions and no axes");
      }
      return defaultAxes(ndim);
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
    String roles = OmeNgffImage.ROLES;
    int[] axisOf = {-1, -1, -1, -1, -1};
    String[] names = new String[ndim];
    String[] types = new String[ndim];
    String[] units = new String[ndim];
    List<Integer> spatialUnnamed = new ArrayList<>();
    for (int k = 0; k < ndim; k++) {
      JsonNode a = axes.get(k);
      String name = a.isTextual() ? a.asText() : a.path("name").asText("");
      String type = a.path("type").asText("");
      names[k] = name;
      types[k] = a.path("type").isTextual() ? type : null;
      units[k] = a.path("unit").isTextual() ? a.get("unit").asText() : null;
      String lower = name.toLowerCase(Locale.ROOT);
      int role = lower.length() == 1 ? roles.indexOf(lower.charAt(0)) : -1;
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
        throw new IOException(where + ": two axes are " + roles.charAt(role));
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
    char[] roleOf = new char[ndim];
    for (int r = 0; r < axisOf.length; r++) {
      if (axisOf[r] >= 0) {
        roleOf[axisOf[r]] = roles.charAt(r);
      }
    }
    List<OmeNgffImage.Axis> out = new ArrayList<>();
    for (int k = 0; k < ndim; k++) {
      out.add(new OmeNgffImage.Axis(names[k], roleOf[k], types[k], units[k]));
    }
    return out;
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

  private static List<SourceChannel> omeroChannels(JsonNode omero) {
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

  /**
   * The names the image's {@code labels} group lists ({@code "labels": [...]} in its attributes),
   * those that are plain names (no "/", "..", or "\"); empty where there is no such group or it
   * cannot be read (labels are an extra, never a reason not to show the image).
   */
  private static List<String> labels(ZarrStore store, String group) {
    List<String> out = new ArrayList<>();
    try {
      NodeAttributes meta = attributes(store, ZarrArray.join(group, "labels"));
      if (meta == null || !meta.attrs.path("labels").isArray()) {
        return out;
      }
      for (JsonNode n : meta.attrs.get("labels")) {
        String name = n.isTextual() ? n.asText() : "";
        if (!name.isEmpty()
            && !name.equals(".")
            && !name.equals("..")
            && !name.contains("/")
            && !name.contains("\\")) {
          out.add(name);
        }
      }
    } catch (IOException e) {
      // An unreadable labels group leaves the image without labels.
    }
    return out;
  }
}
