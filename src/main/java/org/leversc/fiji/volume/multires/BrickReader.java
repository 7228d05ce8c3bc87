package org.leversc.fiji.volume.multires;

import java.io.IOException;
import java.util.List;
import java.util.function.DoubleToIntFunction;
import org.leversc.fiji.volume.ChannelInfo;
import org.leversc.fiji.volume.ChannelLayout;
import org.leversc.fiji.volume.StoredVolumes;

/**
 * Reads one {@link Brick} from a source: its {@link BrickGrid#SIZE}³ voxels and one-voxel apron in
 * one {@link MultiResolutionSource#read} per channel (the box clipped to the level; voxels outside
 * repeat the border voxel), stored through each channel's mapping exactly as the in-core 16-bit
 * volume stores its voxels (a channel stored exactly, integer data as raw − min, is read as
 * integers with {@link MultiResolutionSource#readStored}, never through float), so a brick of the
 * coarsest level holds the very values of the figure's volume. Thread-safe where the source is.
 */
public final class BrickReader {

  private final MultiResolutionSource source;
  private final BrickGrid grid;
  private final DoubleToIntFunction[] store;
  private final boolean[] exact; // stored = raw − min: read as integers, never through float
  private final long[] offset;
  private final int[] full;
  private final ChannelLayout layout;

  /**
   * @param channels each channel's description (mapping) in the figure's volume
   */
  public BrickReader(MultiResolutionSource source, BrickGrid grid, List<ChannelInfo> channels) {
    if (channels.size() != source.channels()) {
      throw new IllegalArgumentException(
          channels.size() + " channel descriptions for " + source.channels() + " channels");
    }
    this.source = source;
    this.grid = grid;
    this.layout = new ChannelLayout(channels.size());
    this.store = new DoubleToIntFunction[channels.size()];
    this.exact = new boolean[channels.size()];
    this.offset = new long[channels.size()];
    this.full = new int[channels.size()];
    for (int c = 0; c < store.length; c++) {
      ChannelInfo ci = channels.get(c);
      store[c] = StoredVolumes.storing(ci);
      exact[c] = source.integer() && ci.exact() && ci.full() <= 65535;
      offset[c] = (long) ci.min();
      full[c] = ci.full();
    }
  }

  public BrickGrid grid() {
    return grid;
  }

  public int channels() {
    return store.length;
  }

  /** Bytes a brick with data takes ({@link Brick#bytes()}). */
  public long fullBrickBytes() {
    return 64 + BrickGrid.brickBytes(store.length); // 64: the record and its arrays' headers
  }

  /**
   * Reads a brick.
   *
   * @throws IOException where the source could not read its box, naming the brick
   * @throws IllegalArgumentException where the key is outside the grid or the time points
   */
  public Brick read(BrickKey key) throws IOException {
    if (!grid.contains(key) || key.time() < 0 || key.time() >= source.frames()) {
      throw new IllegalArgumentException("no brick " + key + " in this image");
    }
    int p = BrickGrid.PADDED;
    int[] d = grid.level(key.level()).dims();
    int[] lo = new int[3];
    int[] size = new int[3];
    int[][] index = new int[3][p]; // padded position → box-relative voxel, clamped to the level
    for (int a = 0; a < 3; a++) {
      int o = BrickGrid.origin(key, a);
      lo[a] = Math.max(0, o - 1);
      int hi = Math.min(d[a] - 1, o + BrickGrid.SIZE);
      size[a] = hi - lo[a] + 1;
      for (int i = 0; i < p; i++) {
        index[a][i] = Math.max(0, Math.min(d[a] - 1, o - 1 + i)) - lo[a];
      }
    }
    int voxels = p * p * p;
    float[] box = null;
    short[] ints = null;
    short[][] data = new short[layout.groups()][];
    int[] maxStored = new int[store.length];
    boolean any = false;
    for (int c = 0; c < store.length; c++) {
      int boxVoxels = size[0] * size[1] * size[2];
      try {
        if (exact[c]) {
          ints = ints == null ? new short[boxVoxels] : ints;
          source.readStored(key.level(), key.time(), c, lo, size, offset[c], full[c], ints);
        } else {
          box = box == null ? new float[boxVoxels] : box;
          source.read(key.level(), key.time(), c, lo, size, box);
        }
      } catch (IOException e) {
        throw new IOException(describe(key) + ", channel " + (c + 1) + ": " + e.getMessage(), e);
      }
      int g = ChannelLayout.group(c);
      if (data[g] == null) {
        data[g] = new short[(int) layout.groupLength(g, voxels)];
      }
      short[] out = data[g];
      int n = layout.stride(c);
      int at = ChannelLayout.slot(c);
      DoubleToIntFunction s = store[c];
      boolean ex = exact[c];
      int max = 0;
      for (int z = 0; z < p; z++) {
        int bz = size[1] * index[2][z];
        for (int y = 0; y < p; y++) {
          int row = size[0] * (index[1][y] + bz);
          for (int x = 0; x < p; x++, at += n) {
            int v = ex ? ints[row + index[0][x]] & 0xFFFF : s.applyAsInt(box[row + index[0][x]]);
            out[at] = (short) v;
            if (v > max) {
              max = v;
            }
          }
        }
      }
      maxStored[c] = max;
      any |= max > 0;
    }
    return new Brick(key, any ? data : null, maxStored);
  }

  /** A brick named for a person: level, time point and voxel box of that level. */
  public static String describe(BrickKey k) {
    return String.format(
        "level %d, time %d, voxels x %d…, y %d…, z %d… (brick %d, %d, %d)",
        k.level(),
        k.time(),
        BrickGrid.origin(k, 0),
        BrickGrid.origin(k, 1),
        BrickGrid.origin(k, 2),
        k.bx(),
        k.by(),
        k.bz());
  }
}
