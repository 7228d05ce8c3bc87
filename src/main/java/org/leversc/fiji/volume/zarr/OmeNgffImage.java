package org.leversc.fiji.volume.zarr;

import java.util.ArrayList;
import java.util.List;
import org.leversc.fiji.volume.multires.SourceChannel;

/**
 * What an OME-Zarr image's metadata says (OME-NGFF 0.4 on Zarr v2, 0.5 on Zarr v3), or what a plain
 * Zarr array stands for: {@link OmeNgff#read} parses it, {@link OmeZarrSource} reads the arrays.
 *
 * @param group the image group's path in its store ("" for the root, "0" below a bioformats2raw
 *     root)
 * @param name the multiscale's {@code name}, or null where it has none (or it is blank, or the
 *     image is a plain array)
 * @param levels the levels' arrays, finest first
 * @param axes the arrays' axes in their order (names t, c, z, y, x as they play those roles)
 * @param voxelSizes per level, the voxel size along x, y, z (z: x's where there is no z axis)
 * @param translations per level, the translation along x, y, z (0 where none is given)
 * @param channels {@code omero.channels}: name, colour and window of each channel listed
 * @param labels the label images the {@code labels} group lists (names below {@code labels/}),
 *     empty where there is none
 */
public record OmeNgffImage(
    String group,
    String name,
    List<ZarrArrayMetadata> levels,
    List<Axis> axes,
    double[][] voxelSizes,
    double[][] translations,
    List<SourceChannel> channels,
    List<String> labels) {

  /** Axis roles, in the order a source reports boxes. */
  static final String ROLES = "tczyx";

  /**
   * One axis of the arrays.
   *
   * @param name its name as the metadata gives it
   * @param role which of t, c, z, y, x it is
   * @param type its {@code type} ("space", "time", "channel"), or null where none is given
   * @param unit its {@code unit} (e.g. "micrometer", "second"), or null where none is given
   */
  public record Axis(String name, char role, String type, String unit) {}

  public OmeNgffImage {
    levels = List.copyOf(levels);
    axes = List.copyOf(axes);
    voxelSizes = deepCopy(voxelSizes);
    translations = deepCopy(translations);
    channels = List.copyOf(channels);
    labels = List.copyOf(labels);
  }

  @Override
  public double[][] voxelSizes() {
    return deepCopy(voxelSizes);
  }

  @Override
  public double[][] translations() {
    return deepCopy(translations);
  }

  /** The array axis that plays a role (one of t, c, z, y, x), or −1 where none does. */
  public int axisOf(char role) {
    for (int k = 0; k < axes.size(); k++) {
      if (axes.get(k).role() == role) {
        return k;
      }
    }
    return -1;
  }

  /** Per role in t, c, z, y, x order, the array axis that plays it, or −1. */
  int[] axisOfRoles() {
    int[] out = new int[ROLES.length()];
    for (int r = 0; r < out.length; r++) {
      out[r] = axisOf(ROLES.charAt(r));
    }
    return out;
  }

  /** The unit of the axis that plays a role, or null where there is no such axis or unit. */
  public String unit(char role) {
    int k = axisOf(role);
    return k < 0 ? null : axes.get(k).unit();
  }

  /** The units of x, y, z (z: x's where there is no z axis), null where none is given. */
  public String[] spatialUnits() {
    return new String[] {unit('x'), unit('y'), axisOf('z') < 0 ? unit('x') : unit('z')};
  }

  private static double[][] deepCopy(double[][] a) {
    List<double[]> out = new ArrayList<>();
    for (double[] row : a) {
      out.add(row.clone());
    }
    return out.toArray(new double[0][]);
  }
}
