package org.leversc.fiji.ui;

import org.leversc.fiji.volume.VoxelSource;

/** A small volume of several channels with long names (a ramp per channel). */
final class ManyChannels implements VoxelSource {

  private final int channels;

  ManyChannels(int channels) {
    this.channels = channels;
  }

  public int sizeX() {
    return 24;
  }

  public int sizeY() {
    return 20;
  }

  public int sizeZ() {
    return 10;
  }

  public int channels() {
    return channels;
  }

  public int frames() {
    return 1;
  }

  public double[] voxelSize() {
    return new double[] {1, 1, 2};
  }

  public void readPlane(int t, int c, int z, float[] dest) {
    for (int i = 0; i < dest.length; i++) {
      dest[i] = (i % 24) * (c + 1) + z;
    }
  }

  public String channelName(int c) {
    return "A rather long channel name " + (c + 1);
  }
}
