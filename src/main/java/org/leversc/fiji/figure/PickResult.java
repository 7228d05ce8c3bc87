package org.leversc.fiji.figure;

/**
 * What lies under a pixel of the render area, where its ray meets the sampling plane.
 *
 * @param voxel nearest voxel [x, y, z] in the image's own grid, or null where the ray does not meet
 *     the plane in front of the camera
 * @param position the continuous voxel coordinate of the meeting point, or null as above
 * @param inside whether the point lies inside the volume
 * @param values per-channel normalized values at the voxel, or null where outside
 */
public record PickResult(int[] voxel, double[] position, boolean inside, double[] values) {}
