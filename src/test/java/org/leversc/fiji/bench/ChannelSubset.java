package org.leversc.fiji.bench;

import org.leversc.fiji.volume.VoxelSource;

/** The first channels of a source, repeated to reach a channel count. */
final class ChannelSubset implements VoxelSource {

  private final VoxelSource source;
  private final int channels;

  ChannelSubset(VoxelSource source, int channels) {
    this.source = source;
    this.channels = channels;
  }

  public int sizeX() {
    return source.sizeX();
  }

  public int sizeY() {
    return source.sizeY();
  }

  public int sizeZ() {
    return source.sizeZ();
  }

  public int channels() {
    return channels;
  }

  public int frames() {
    return source.frames();
  }

  public double[] voxelSize() {
    return source.voxelSize();
  }

  public void readPlane(int t, int c, int z, float[] dest) {
    source.readPlane(t, c % source.channels(), z, dest);
  }

  public String channelName(int c) {
    return "channel " + (c + 1);
  }
}
