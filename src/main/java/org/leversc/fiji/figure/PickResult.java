package org.leversc.fiji.figure;

/**
 * What lies under a pixel of the render area, where its ray meets the sampling plane.
 *
 * @param voxel nearest voxel [x, y, z] in the image's own grid, or null where the ray does not meet
 *     the plane in front of the camera
 * @param position the continuous voxel coordinate of the meeting point, or null as above
 * @param inside whether the point lies inside the volume
 * @param values per-channel normalized values at the voxel, or null where outside
 * @param raw per-channel raw values (the source's own, SPEC §2) at the voxel, or null where outside
 * @param time the time point the values were read from (0-based)
 */
public record PickResult(
    int[] voxel, double[] position, boolean inside, double[] values, double[] raw, int time) {

  /** A pick without raw values, at time 0. */
  public PickResult(int[] voxel, double[] position, boolean inside, double[] values) {
    this(voxel, position, inside, values, null, 0);
  }
}
