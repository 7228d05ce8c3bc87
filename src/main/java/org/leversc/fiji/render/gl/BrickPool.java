package org.leversc.fiji.render.gl;

import com.jogamp.opengl.GL;
import com.jogamp.opengl.GL2ES2;
import com.jogamp.opengl.GL2ES3;
import com.jogamp.opengl.GL2GL3;
import com.jogamp.opengl.GL3;
import java.nio.IntBuffer;
import java.nio.ShortBuffer;
import java.util.ArrayDeque;
import java.util.HashSet;
import java.util.Iterator;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import org.leversc.fiji.render.BrickPages;
import org.leversc.fiji.render.BrickPlan;
import org.leversc.fiji.volume.ChannelLayout;
import org.leversc.fiji.volume.multires.Brick;
import org.leversc.fiji.volume.multires.BrickGrid;
import org.leversc.fiji.volume.multires.BrickKey;
import org.leversc.fiji.volume.multires.BrickView;

/**
 * The GPU brick pool of one context: a 3-D texture atlas of {@link BrickGrid#PADDED}³ slots per
 * group of four channels (16-bit normalized R/RG/RGB/RGBA, linear filtering), bricks uploaded once
 * by key and kept across frames, the least recently drawn evicted first once every slot is taken;
 * and the page table texture of each frame.
 *
 * <p>The atlas is allocated once per image and budget ({@link BrickPlan#gpuBytes()}), with as many
 * slots as the budget holds (fewer where the image has fewer bricks), so it never grows and never
 * drops what it holds. Each frame uploads at most {@link BrickPlan#uploadBytes()} of new bricks (at
 * least one), nearest first: the rest are drawn from the in-core volume this frame, {@link
 * Frame#missing} counts them, and the next frame uploads the next ones. A frame never evicts a
 * brick it draws itself: where the budget holds fewer bricks than a view names, the ones named last
 * (the farthest, in a {@link org.leversc.fiji.render.BrickSelection}'s order) get no slot and are
 * drawn from the in-core volume instead.
 */
final class BrickPool {

  private static final int[] FORMATS = {GL2ES2.GL_RED, GL2ES2.GL_RG, GL.GL_RGB, GL.GL_RGBA};
  private static final int[] INTERNAL = {
    GL2GL3.GL_R16, GL2GL3.GL_RG16, GL2GL3.GL_RGB16, GL2GL3.GL_RGBA16
  };

  /** Page entry: sample the in-core volume. */
  static final int ENTRY_NONE = 0;

  /** Page entry: an empty brick, every value 0. */
  static final int ENTRY_EMPTY = 1;

  /** Slots along each side of the atlas an entry can name (9 bits each). */
  static final int MAX_SLOTS_PER_AXIS = 511;

  private final int maxTexture;
  private long budget;
  private BrickGrid grid;
  private int channels;
  private int[] atlas; // texture per channel group, null until first needed
  private int slotsX;
  private int slotsY;
  private int slotsZ;
  private final Map<BrickKey, Integer> resident = new LinkedHashMap<>(64, 0.75f, true);
  private final ArrayDeque<Integer> free = new ArrayDeque<>();
  private int pageTexture;
  private int uploads;
  private int lastUploads;

  /**
   * @param maxTexture the context's largest 3-D texture side
   */
  BrickPool(int maxTexture) {
    this.maxTexture = maxTexture;
  }

  /**
   * What one frame samples: the page table's geometry, how many bricks it could not draw (no slot,
   * or past the frame's upload budget), how many of those only for the upload budget (the next
   * frame uploads them), and how many it uploaded.
   */
  record Frame(BrickPages pages, int missing, int deferred, int uploaded) {}

  /** Bytes one slot takes for this many channels. */
  static long slotBytes(int channels) {
    return BrickPlan.brickBytes(channels);
  }

  /** The most slots a budget and the texture size allow for this many channels. */
  long maxSlots(long bytes, int channels) {
    long perAxis = perAxis();
    return Math.min(perAxis * perAxis * perAxis, bytes / slotBytes(channels));
  }

  /**
   * Makes the plan's non-empty bricks resident where slots and the frame's upload budget allow
   * (uploading the new ones, nearest first) and uploads the frame's page table; binds nothing.
   *
   * @param frames the image's time points (with the grid, they bound the bricks there can be)
   */
  Frame prepare(GL3 gl, BrickPlan plan, int time, int volumeChannels, int frames) {
    BrickView view = plan.view();
    BrickPages pages = plan.pages(time); // checks the view before the GL is touched
    if (view.grid() != grid || volumeChannels != channels || plan.gpuBytes() != budget) {
      clear(gl);
      grid = view.grid();
      channels = volumeChannels;
      budget = plan.gpuBytes();
    }
    List<Brick> bricks = view.bricks();
    if (atlas == null && bricks.stream().anyMatch(b -> !b.empty())) {
      allocate(gl, (int) Math.min(maxSlots(budget, channels), bricksOf(grid, frames)));
    }
    int uploadsLeft =
        (int) Math.min(Integer.MAX_VALUE, BrickPlan.bricksWithin(plan.uploadBytes(), channels));
    int before = uploads;
    int[] entry = new int[bricks.size()];
    Set<BrickKey> drawn = new HashSet<>();
    int missing = 0;
    int deferred = 0;
    for (int i = 0; i < bricks.size(); i++) {
      Brick b = bricks.get(i);
      if (b.empty()) {
        entry[i] = ENTRY_EMPTY;
        continue;
      }
      int slot = slotFor(gl, b, drawn, uploads - before < uploadsLeft);
      if (slot < 0) {
        entry[i] = ENTRY_NONE;
        missing++;
        deferred += slot == DEFERRED ? 1 : 0;
      } else {
        entry[i] = entry(b.key().level(), slot);
      }
    }
    uploadPages(gl, pages, entry);
    lastUploads = uploads - before;
    return new Frame(pages, missing, deferred, lastUploads);
  }

  /** Bricks of every level and time point of a grid (the most an image can ever need). */
  private static long bricksOf(BrickGrid grid, int frames) {
    long n = 0;
    for (int l = 0; l < grid.levels(); l++) {
      n += (long) grid.bricks(l, 0) * grid.bricks(l, 1) * grid.bricks(l, 2);
    }
    return Math.max(1, n * Math.max(1, frames));
  }

  private int perAxis() {
    return Math.min(MAX_SLOTS_PER_AXIS, maxTexture / BrickGrid.PADDED);
  }

  /** The page entry of a brick of a level in a slot: level + 1, then the slot's z, y, x. */
  private int entry(int level, int slot) {
    int x = slot % slotsX;
    int y = (slot / slotsX) % slotsY;
    int z = slot / (slotsX * slotsY);
    return ((level + 1) << 27) | (z << 18) | (y << 9) | x;
  }

  /** {@link #slotFor}: the brick is new and the frame's uploads are spent. */
  private static final int DEFERRED = -2;

  /**
   * The brick's slot, uploading it where it is new and {@code mayUpload}; −1 where no slot can be
   * had, {@link #DEFERRED} where the frame's uploads are spent.
   */
  private int slotFor(GL3 gl, Brick b, Set<BrickKey> drawn, boolean mayUpload) {
    BrickKey k = b.key();
    Integer slot = resident.get(k); // touches it: most recently used
    if (slot != null) {
      drawn.add(k);
      return slot;
    }
    if (atlas == null) {
      return -1;
    }
    if (!mayUpload) {
      return DEFERRED;
    }
    if (free.isEmpty()) {
      // The least recently used brick not drawn in this frame gives up its slot.
      Iterator<Map.Entry<BrickKey, Integer>> it = resident.entrySet().iterator();
      if (!it.hasNext()) {
        return -1;
      }
      Map.Entry<BrickKey, Integer> eldest = it.next();
      if (drawn.contains(eldest.getKey())) {
        return -1; // every slot holds a brick of this frame
      }
      free.add(eldest.getValue());
      it.remove();
    }
    int s = free.poll();
    upload(gl, b, s);
    resident.put(k, s);
    drawn.add(k);
    return s;
  }

  private void upload(GL3 gl, Brick b, int slot) {
    int n = BrickGrid.PADDED;
    int x = n * (slot % slotsX);
    int y = n * ((slot / slotsX) % slotsY);
    int z = n * (slot / (slotsX * slotsY));
    ChannelLayout layout = new ChannelLayout(channels);
    if (b.data().length != atlas.length) {
      throw new IllegalArgumentException(
          "brick "
              + b.key()
              + " holds "
              + b.data().length
              + " channel groups, the image "
              + atlas.length);
    }
    gl.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1);
    for (int g = 0; g < atlas.length; g++) {
      int comps = layout.groupChannels(g);
      short[] d = b.data()[g];
      if (d.length != comps * n * n * n) {
        throw new IllegalArgumentException(
            "brick "
                + b.key()
                + " group "
                + g
                + " holds "
                + d.length
                + " values, not "
                + comps
                + "·"
                + n
                + "³");
      }
      gl.glBindTexture(GL2ES2.GL_TEXTURE_3D, atlas[g]);
      gl.glTexSubImage3D(
          GL2ES2.GL_TEXTURE_3D,
          0,
          x,
          y,
          z,
          n,
          n,
          n,
          FORMATS[comps - 1],
          GL.GL_UNSIGNED_SHORT,
          ShortBuffer.wrap(d));
    }
    gl.glBindTexture(GL2ES2.GL_TEXTURE_3D, 0);
    GlErrors.check(gl, "uploading brick " + b.key());
    uploads++;
  }

  /**
   * Allocates the atlas once, with about {@code slots} slots: as many where the texture size and
   * budget allow them in a box of slots, never more than the budget holds.
   */
  private void allocate(GL3 gl, int slots) {
    deleteAtlas(gl);
    long most = maxSlots(budget, channels);
    int perAxis = perAxis();
    slotsX = Math.max(1, Math.min(perAxis, slots));
    slotsZ = (int) Math.max(1, Math.min(perAxis, ceilDiv(slots, (long) slotsX * perAxis)));
    long layer = (long) slotsX * slotsZ;
    slotsY = (int) Math.max(1, Math.min(perAxis, Math.min(ceilDiv(slots, layer), most / layer)));
    ChannelLayout layout = new ChannelLayout(channels);
    atlas = new int[layout.groups()];
    gl.glGenTextures(atlas.length, atlas, 0);
    int n = BrickGrid.PADDED;
    for (int g = 0; g < atlas.length; g++) {
      int comps = layout.groupChannels(g);
      gl.glBindTexture(GL2ES2.GL_TEXTURE_3D, atlas[g]);
      linear(gl, GL.GL_LINEAR);
      gl.glTexImage3D(
          GL2ES2.GL_TEXTURE_3D,
          0,
          INTERNAL[comps - 1],
          n * slotsX,
          n * slotsY,
          n * slotsZ,
          0,
          FORMATS[comps - 1],
          GL.GL_UNSIGNED_SHORT,
          null);
    }
    gl.glBindTexture(GL2ES2.GL_TEXTURE_3D, 0);
    GlErrors.check(gl, "allocating the brick atlas");
    for (int s = 0; s < slotsX * slotsY * slotsZ; s++) {
      free.add(s);
    }
  }

  private static long ceilDiv(long a, long b) {
    return (a + b - 1) / b;
  }

  private static void linear(GL3 gl, int filter) {
    gl.glTexParameteri(GL2ES2.GL_TEXTURE_3D, GL.GL_TEXTURE_MIN_FILTER, filter);
    gl.glTexParameteri(GL2ES2.GL_TEXTURE_3D, GL.GL_TEXTURE_MAG_FILTER, filter);
    gl.glTexParameteri(GL2ES2.GL_TEXTURE_3D, GL.GL_TEXTURE_WRAP_S, GL.GL_CLAMP_TO_EDGE);
    gl.glTexParameteri(GL2ES2.GL_TEXTURE_3D, GL.GL_TEXTURE_WRAP_T, GL.GL_CLAMP_TO_EDGE);
    gl.glTexParameteri(GL2ES2.GL_TEXTURE_3D, GL2ES2.GL_TEXTURE_WRAP_R, GL.GL_CLAMP_TO_EDGE);
    gl.glTexParameteri(GL2ES2.GL_TEXTURE_3D, GL2ES3.GL_TEXTURE_MAX_LEVEL, 0);
  }

  private void uploadPages(GL3 gl, BrickPages pages, int[] entry) {
    int[] cells = pages.cells();
    int[] out = new int[cells.length];
    for (int i = 0; i < cells.length; i++) {
      out[i] = cells[i] == BrickPages.NONE ? ENTRY_NONE : entry[cells[i]];
    }
    pageTexture = GlTextures.orNew(gl, pageTexture);
    int[] d = pages.dims();
    gl.glBindTexture(GL2ES2.GL_TEXTURE_3D, pageTexture);
    linear(gl, GL.GL_NEAREST);
    gl.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 4);
    gl.glTexImage3D(
        GL2ES2.GL_TEXTURE_3D,
        0,
        GL3.GL_R32UI,
        d[0],
        d[1],
        d[2],
        0,
        GL3.GL_RED_INTEGER,
        GL.GL_UNSIGNED_INT,
        IntBuffer.wrap(out));
    gl.glBindTexture(GL2ES2.GL_TEXTURE_3D, 0);
    GlErrors.check(gl, "uploading the page table");
  }

  /** The atlas texture of channel group g (group 0's where there are fewer groups). */
  int atlas(int g) {
    return atlas == null ? 0 : atlas[Math.min(g, atlas.length - 1)];
  }

  int pageTexture() {
    return pageTexture;
  }

  /** Atlas texels along x, y, z. */
  int[] atlasSize() {
    int n = BrickGrid.PADDED;
    return new int[] {n * slotsX, n * slotsY, n * slotsZ};
  }

  /**
   * Bricks resident now, bricks uploaded so far, bricks the last frame uploaded, and the atlas's
   * slots (tests and benchmarks).
   */
  int[] counts() {
    return new int[] {resident.size(), uploads, lastUploads, slotsX * slotsY * slotsZ};
  }

  private void deleteAtlas(GL3 gl) {
    if (atlas != null) {
      gl.glDeleteTextures(atlas.length, atlas, 0);
      atlas = null;
    }
    resident.clear();
    free.clear();
    slotsX = 0;
    slotsY = 0;
    slotsZ = 0;
  }

  /** Deletes the atlas and every resident brick (another image, another budget). */
  void clear(GL3 gl) {
    deleteAtlas(gl);
    grid = null;
    budget = 0;
  }

  /** Releases every GL resource. */
  void dispose(GL3 gl) {
    clear(gl);
    if (pageTexture != 0) {
      gl.glDeleteTextures(1, new int[] {pageTexture}, 0);
      pageTexture = 0;
    }
  }
}
