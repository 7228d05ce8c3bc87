package org.leversc.fiji.figure;

import org.leversc.fiji.math.Pick;
import org.leversc.fiji.params.FigureState;
import org.leversc.fiji.params.ViewCamera;
import org.leversc.fiji.volume.ChannelInfo;
import org.leversc.fiji.volume.Volume;
import org.leversc.fiji.volume.multires.MultiResolutionImage;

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
 * @param failed null where the values were read from level 0; else why level 0 could not be read
 *     there (naming the chunk), and the values are the in-core coarsest level's, as the renderer
 *     draws where a brick failed
 */
public record PickResult(
    int[] voxel,
    double[] position,
    boolean inside,
    double[] values,
    double[] raw,
    int time,
    String failed) {

  /** A pick whose values were read where asked. */
  public PickResult(
      int[] voxel, double[] position, boolean inside, double[] values, double[] raw, int time) {
    this(voxel, position, inside, values, raw, time, null);
  }

  /**
   * The pick under a frame position of a state drawn at W×H (pixel units, pixel (i, j) centred at
   * (i + 0.5, j + 0.5)), in the image's own voxel grid, at the time point shown.
   *
   * @param image the multiresolution image the state shows (raw values are read from its level 0),
   *     or null for an in-core image
   * @return the pick, or null where the state shows no image
   */
  public static PickResult of(
      FigureState s, MultiResolutionImage image, int width, int height, double px, double py) {
    Volume v = s.volume();
    if (v == null) {
      return null;
    }
    int t = s.view().time();
    Pick pick = ViewCamera.pick(v.sourceGeometry(), s.view(), width, height, px, py);
    if (pick == null) {
      return new PickResult(null, null, false, null, null, t);
    }
    double[] values = null;
    double[] raw = null;
    String failed = null;
    if (pick.inside() && image == null) {
      values = v.valuesAtSource(t, pick.position());
      raw = v.rawAtSource(t, pick.position());
    } else if (pick.inside()) { // raw values from level 0, whatever level is shown
      int[] p = pick.voxel();
      try {
        raw = image.raw(t, p[0], p[1], p[2]);
        values = new double[raw.length];
        for (int c = 0; c < raw.length; c++) {
          values[c] = normalized(v.channelInfo().get(c), raw[c]);
        }
      } catch (java.io.IOException | java.io.UncheckedIOException e) {
        // A damaged or vanished chunk: the coarsest level's value, as a frame draws a failed brick.
        failed = "level 0 cannot be read there: " + e.getMessage();
        values = v.valuesAtSource(t, pick.position());
        raw = v.rawAtSource(t, pick.position());
      }
    }
    if (raw != null) {
      // A label channel's value is an id: exact where stored exactly, else the nearest integer
      // (storage of at most 256 distinct values at 8 bits keeps them apart).
      for (int c = 0; c < raw.length && c < s.render().size(); c++) {
        if (s.render().get(c).labels()) {
          raw[c] = Math.rint(raw[c]);
        }
      }
    }
    return new PickResult(
        pick.voxel(), pick.position().toArray(), pick.inside(), values, raw, t, failed);
  }

  /** v of SPEC §2 for a raw value: (raw − min) / (max − min), clamped to [0, 1]; 0 if constant. */
  private static double normalized(ChannelInfo c, double raw) {
    return c.constant() ? 0 : Math.max(0, Math.min(1, (raw - c.min()) / (c.max() - c.min())));
  }
}
