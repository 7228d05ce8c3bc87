package org.leversc.fiji.volume;

import java.util.ArrayList;
import java.util.List;

/**
 * Images of one time point whose channels are already uint8, as {@link UploadSource}s: either
 * grouped and interleaved as {@link Volume} stores them ({@link ChannelLayout}), which the loader
 * adopts unchanged, or one array per channel, interleaved here.
 */
public final class RawUint8Source {

  private RawUint8Source() {}

  /**
   * Interleaves one array per channel ({@code x + X·(y + Y·z)}) into groups; an image of a single
   * channel keeps its array.
   *
   * @throws IllegalArgumentException naming what disagrees, where the arrays, names or sizes do not
   *     match the dimensions
   */
  public static UploadSource ofChannels(
      int[] dims, double[] voxelSize, List<String> names, List<byte[]> channels) {
    long voxels = checkShape(dims, voxelSize, names);
    if (channels.isEmpty()) {
      throw new IllegalArgumentException("no channel data");
    }
    if (names.size() != channels.size()) {
      throw new IllegalArgumentException(
          "ChannelNames has " + names.size() + " entries for " + channels.size() + " channels");
    }
    for (int c = 0; c < channels.size(); c++) {
      if (channels.get(c).length != voxels) {
        throw new IllegalArgumentException(
            "channel "
                + (c + 1)
                + " has "
                + channels.get(c).length
                + " bytes, Dimensions need "
                + voxels);
      }
    }
    List<byte[]> groups = new ArrayList<>();
    for (int g = 0; g < Volume.groupsOf(channels.size()); g++) {
      int first = ChannelLayout.first(g);
      int n = Volume.channelsInGroup(channels.size(), g);
      if (n == 1) {
        groups.add(channels.get(first));
        continue;
      }
      byte[] group = new byte[(int) voxels * n];
      for (int k = 0; k < n; k++) {
        byte[] ch = channels.get(first + k);
        for (int i = 0, j = k; i < ch.length; i++, j += n) {
          group[j] = ch[i];
        }
      }
      groups.add(group);
    }
    return uint8(dims, voxelSize, names, groups);
  }

  private static long checkShape(int[] dims, double[] voxelSize, List<String> names) {
    if (dims.length != 3) {
      throw new IllegalArgumentException("Dimensions needs 3 entries, got " + dims.length);
    }
    if (voxelSize.length != 3) {
      throw new IllegalArgumentException(
          "PixelPhysicalSize needs 3 entries, got " + voxelSize.length);
    }
    if (names.isEmpty()) {
      throw new IllegalArgumentException("no channels");
    }
    return (long) dims[0] * dims[1] * dims[2];
  }

  private static UploadSource uint8(
      int[] dims, double[] voxelSize, List<String> names, List<byte[]> groups) {
    return new UploadSource(
        dims, voxelSize, names, 8, new Object[][] {groups.toArray()}, null, null);
  }
}
