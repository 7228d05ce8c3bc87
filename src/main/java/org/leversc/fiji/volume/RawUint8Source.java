package org.leversc.fiji.volume;

import java.util.ArrayList;
import java.util.List;

/**
 * Channels already scaled to uint8, held as {@link Volume} stores them: groups of up to {@link
 * Volume#GROUP} channels, interleaved fastest, then {@code x + X·(y + Y·z)}. That is what {@code
 * /loadfig} delivers; the loader adopts the arrays unchanged.
 */
public final class RawUint8Source implements VoxelSource {

  private final int[] dims;
  private final double[] voxelSize;
  private final List<String> names;
  private final List<byte[]> groups;

  private RawUint8Source(int[] dims, double[] voxelSize, List<String> names, List<byte[]> groups) {
    this.dims = dims.clone();
    this.voxelSize = voxelSize.clone();
    this.names = List.copyOf(names);
    this.groups = List.copyOf(groups);
  }

  /**
   * Adopts arrays already grouped and interleaved: one per group of {@link Volume#GROUP} channels
   * (the last may hold fewer), each of X·Y·Z·(its channels) bytes.
   *
   * @throws IllegalArgumentException naming what disagrees, where the arrays, names or sizes do not
   *     match the dimensions
   */
  public static RawUint8Source ofGroups(
      int[] dims, double[] voxelSize, List<String> names, List<byte[]> groups) {
    long voxels = checkShape(dims, voxelSize, names);
    int channels = names.size();
    if (groups.size() != Volume.groupsOf(channels)) {
      throw new IllegalArgumentException(
          groups.size() + " channel groups for " + channels + " channels");
    }
    for (int g = 0; g < groups.size(); g++) {
      long want = voxels * Volume.channelsInGroup(channels, g);
      if (groups.get(g).length != want) {
        throw new IllegalArgumentException(
            "channel group " + (g + 1) + " has " + groups.get(g).length + " bytes, needs " + want);
      }
    }
    return new RawUint8Source(dims, voxelSize, names, groups);
  }

  /**
   * Interleaves one array per channel ({@code x + X·(y + Y·z)}) into groups; an image of a single
   * channel keeps its array.
   *
   * @throws IllegalArgumentException naming what disagrees, where the arrays, names or sizes do not
   *     match the dimensions
   */
  public static RawUint8Source ofChannels(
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
    return new RawUint8Source(dims, voxelSize, names, groups);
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

  @Override
  public int sizeX() {
    return dims[0];
  }

  @Override
  public int sizeY() {
    return dims[1];
  }

  @Override
  public int sizeZ() {
    return dims[2];
  }

  @Override
  public int channels() {
    return names.size();
  }

  @Override
  public int frames() {
    return 1;
  }

  @Override
  public double[] voxelSize() {
    return voxelSize.clone();
  }

  @Override
  public void readPlane(int t, int c, int z, float[] dest) {
    ChannelLayout l = new ChannelLayout(names.size());
    byte[] d = groups.get(ChannelLayout.group(c));
    int n = l.stride(c);
    int plane = dims[0] * dims[1];
    int at = l.index(c, plane * z);
    for (int i = 0; i < plane; i++, at += n) {
      dest[i] = d[at] & 0xff;
    }
  }

  /** Hands the group's array to the loader, which keeps it: the caller must not change it. */
  @Override
  public byte[] adoptUint8Group(int t, int g) {
    return groups.get(g);
  }

  @Override
  public int bitsPerValue() {
    return 8;
  }

  @Override
  public boolean integerValues() {
    return true;
  }

  @Override
  public double[] fixedRange(int c) {
    return new double[] {0, 255};
  }

  @Override
  public String channelName(int c) {
    return names.get(c);
  }
}
