package org.leversc.fiji.volume;

/**
 * How the channels of an image are laid out in memory, in one place: in groups of {@value #GROUP}
 * (an RGBA texture's worth; the last group may hold fewer), one array per group and time point, the
 * group's channels interleaved fastest. Channel {@code c} at voxel {@code i = x + X·(y + Y·z)} is
 * element {@link #index index(c, i)} {@code = slot(c) + stride(c)·i} of group {@link #group
 * group(c)}'s array. This is the layout of a {@code /loadfig} lbin part of four channels and of an
 * R/RG/RGB/RGBA texture alike, so data moves between them without reshuffling.
 *
 * @param channels the image's channel count (≥ 1)
 */
public record ChannelLayout(int channels) {

  /** Channels per group. */
  public static final int GROUP = 4;

  public ChannelLayout {
    if (channels < 1) {
      throw new IllegalArgumentException("an image has at least one channel, got " + channels);
    }
  }

  /** Number of groups (arrays per time point). */
  public int groups() {
    return (channels + GROUP - 1) / GROUP;
  }

  /** The group that holds channel {@code c}. */
  public static int group(int c) {
    return c / GROUP;
  }

  /** Channel {@code c}'s place within its group. */
  public static int slot(int c) {
    return c % GROUP;
  }

  /** The first channel of group {@code g}. */
  public static int first(int g) {
    return GROUP * g;
  }

  /** Channels in group {@code g}: {@value #GROUP}, or fewer in the last group. */
  public int groupChannels(int g) {
    return Math.min(GROUP, channels - GROUP * g);
  }

  /** The distance between channel {@code c}'s values of neighbouring voxels in its array. */
  public int stride(int c) {
    return groupChannels(group(c));
  }

  /** Where channel {@code c} of voxel {@code voxel} is in its group's array. */
  public int index(int c, int voxel) {
    return slot(c) + stride(c) * voxel;
  }

  /** Elements of group {@code g}'s array for {@code voxels} voxels. */
  public long groupLength(int g, long voxels) {
    return voxels * groupChannels(g);
  }
}
