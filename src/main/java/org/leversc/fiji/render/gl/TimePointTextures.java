package org.leversc.fiji.render.gl;

import com.jogamp.opengl.GL3;
import java.util.Iterator;
import java.util.LinkedHashMap;
import java.util.Map;
import org.leversc.fiji.volume.BrickMaxima;
import org.leversc.fiji.volume.Volume;

/**
 * The time points of a volume resident on the GPU, one texture set and its brick maxima per time
 * point, least recently drawn evicted first once they exceed a byte budget. Stepping time through a
 * series that fits costs a still frame: nothing is uploaded or recomputed. Entries are keyed by a
 * time point's arrays, not by its volume, so a volume that shares them with the one before (a time
 * point replaced by {@code /loadfig?time=}, time points not sent yet) keeps their textures.
 */
final class TimePointTextures {

  /** The default budget: SPEC §2a's GPU cache default where the driver reports nothing. */
  static final long DEFAULT_BUDGET = 1L << 30;

  /** One time point on the GPU. */
  record Entry(VolumeTextures textures, BrickMaxima maxima, long bytes) {}

  private final long budget;
  private Object shown; // the key of the time point drawn last: a prefetch never evicts it
  private final Map<Object, Entry> entries = new LinkedHashMap<>(16, 0.75f, true);
  private long bytes;
  private Volume lastVolume;
  private int uploads;
  private int drawUploads;

  TimePointTextures(long budget) {
    this.budget = budget;
  }

  /** The textures of time point t, uploading them (and evicting others) where needed. */
  Entry get(GL3 gl, Volume volume, int t) {
    if (volume != lastVolume) {
      dropOthers(gl, volume);
      lastVolume = volume;
    }
    Object key = volume.frameIdentity(t);
    shown = key;
    Entry e = entries.get(key);
    if (e != null) {
      return e;
    }
    // A time point written in place has a new key: its old textures go now, not by the budget.
    dropOthers(gl, volume);
    // Keep the current one at least, whatever the budget.
    drawUploads++;
    return upload(gl, volume, t, key, null);
  }

  /**
   * Uploads time point t ahead of its frame where it fits the budget beside the one drawn last
   * (evicting others, least recently drawn first, never that one).
   *
   * @return whether t is resident now
   */
  boolean prefetch(GL3 gl, Volume volume, int t) {
    if (volume != lastVolume) {
      return false; // the volume drawn last is gone; its successor's first frame decides
    }
    Object key = volume.frameIdentity(t);
    if (entries.containsKey(key)) { // containsKey leaves the order of use alone
      return true;
    }
    Entry kept = shown == null ? null : entries.get(shown);
    long keptBytes = kept == null ? 0 : kept.bytes();
    if (keptBytes + volume.bytesPerFrame() > budget) {
      return false;
    }
    upload(gl, volume, t, key, shown);
    if (kept != null) {
      entries.get(shown); // the shown point stays the most recently drawn: evicted last
    }
    return true;
  }

  /** Uploads time point t, evicting the least recently drawn but {@code keep} until it fits. */
  private Entry upload(GL3 gl, Volume volume, int t, Object key, Object keep) {
    long size = volume.bytesPerFrame();
    Iterator<Map.Entry<Object, Entry>> it = entries.entrySet().iterator();
    while (bytes + size > budget && it.hasNext()) {
      Map.Entry<Object, Entry> m = it.next();
      if (m.getKey() == keep) {
        continue;
      }
      m.getValue().textures().dispose(gl);
      bytes -= m.getValue().bytes();
      it.remove();
    }
    Entry e = new Entry(VolumeTextures.upload(gl, volume, t), new BrickMaxima(volume, t), size);
    uploads++;
    entries.put(key, e);
    bytes += size;
    return e;
  }

  /** Drops the entries that none of this volume's time points use. */
  private void dropOthers(GL3 gl, Volume volume) {
    java.util.Set<Object> keep =
        java.util.Collections.newSetFromMap(new java.util.IdentityHashMap<>());
    for (int t = 0; t < volume.frames(); t++) {
      keep.add(volume.frameIdentity(t));
    }
    Iterator<Map.Entry<Object, Entry>> it = entries.entrySet().iterator();
    while (it.hasNext()) {
      Map.Entry<Object, Entry> m = it.next();
      if (!keep.contains(m.getKey())) {
        m.getValue().textures().dispose(gl);
        bytes -= m.getValue().bytes();
        it.remove();
      }
    }
  }

  /** Time points resident now. */
  int resident() {
    return entries.size();
  }

  /** Texture sets uploaded so far (tests and benchmarks). */
  int uploads() {
    return uploads;
  }

  /** Time points a frame had to upload itself, not found resident (tests and benchmarks). */
  int drawUploads() {
    return drawUploads;
  }

  /** Deletes every texture; the context must be current. */
  void clear(GL3 gl) {
    for (Entry e : entries.values()) {
      e.textures().dispose(gl);
    }
    entries.clear();
    bytes = 0;
    lastVolume = null;
    shown = null;
  }
}
