package org.leversc.fiji.volume;

/**
 * The voxels a generated blob reaches along one axis, for the samples that draw blobs ({@link
 * SampleSpheroid}, {@link SampleNuclei}): each visits only the box of voxels around a blob's centre
 * that its response can touch, instead of the whole volume.
 *
 * @param first the first voxel index (inclusive)
 * @param last the last voxel index (inclusive); below {@code first} where the blob misses the grid
 */
record BlobSpan(int first, int last) {

  /**
   * The indices i of a grid of {@code n} voxels of {@code spacing} whose coordinate i·spacing lies
   * within {@code reach} of {@code centre} (both in the units of spacing), widened to whole voxels
   * and clamped to the grid.
   */
  static BlobSpan of(double centre, double reach, double spacing, int n) {
    return new BlobSpan(
        Math.max(0, (int) Math.floor((centre - reach) / spacing)),
        Math.min(n - 1, (int) Math.ceil((centre + reach) / spacing)));
  }

  /** Whether index i lies in the span. */
  boolean contains(int i) {
    return i >= first && i <= last;
  }
}
