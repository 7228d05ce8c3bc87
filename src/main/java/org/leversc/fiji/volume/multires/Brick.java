package org.leversc.fiji.volume.multires;

/**
 * One loaded brick, in the stored units of the figure's volume (the same 16-bit mapping as the
 * in-core volume built from the coarsest level, so the same {@code textureFraction} applies).
 *
 * <p>A brick holds {@link BrickGrid#SIZE}³ voxels of its level plus a one-voxel apron on every side
 * ({@link BrickGrid#PADDED}³ in all), so trilinear sampling inside it never needs a neighbour;
 * apron voxels outside the level repeat the border voxel (clamp to edge, as SPEC §4 samples).
 * Channels are in groups of four like {@link org.leversc.fiji.volume.Volume}: {@code data[g]}
 * interleaves group g's n channels fastest, padded voxel {@code (px, py, pz)} (0…PADDED−1; interior
 * voxel i of the brick at p = i + 1) at element {@code c + n·(px + PADDED·(py + PADDED·pz))}.
 *
 * @param key which brick
 * @param data one array per channel group, or null where every stored value is 0 (an empty brick
 *     takes no memory and is never uploaded)
 * @param maxStored per channel, the largest stored value over the padded brick (for empty-space
 *     skipping)
 */
public record Brick(BrickKey key, short[][] data, int[] maxStored) {

  /** Whether every stored value is 0. */
  public boolean empty() {
    return data == null;
  }

  /** Bytes this brick holds in memory. */
  public long bytes() {
    long n = 64;
    if (data != null) {
      for (short[] d : data) {
        n += 2L * d.length;
      }
    }
    return n;
  }
}
