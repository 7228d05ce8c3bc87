package org.leversc.fiji.volume;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.leversc.fiji.math.Vec3;

class VolumeLoaderTest {

  /** A float source whose value at (t, c, x, y, z) is given by a function. */
  record FunctionSource(int x, int y, int z, int c, int t, double[] size, Fn fn)
      implements VoxelSource {
    interface Fn {
      float at(int t, int c, int x, int y, int z);
    }

    public int sizeX() {
      return x;
    }

    public int sizeY() {
      return y;
    }

    public int sizeZ() {
      return z;
    }

    public int channels() {
      return c;
    }

    public int frames() {
      return t;
    }

    public double[] voxelSize() {
      return size.clone();
    }

    public void readPlane(int tt, int cc, int zz, float[] dest) {
      for (int yy = 0; yy < y; yy++) {
        for (int xx = 0; xx < x; xx++) {
          dest[xx + x * yy] = fn.at(tt, cc, xx, yy, zz);
        }
      }
    }

    public String channelName(int cc) {
      return null;
    }
  }

  @Test
  void channelsAreStoredFourToAGroupInterleavedAtEitherDepth() {
    // Six channels: one group of four and one of two, channel k of a group at k + n·voxel.
    int[] dims = {3, 2, 5};
    FunctionSource src =
        new FunctionSource(
            3,
            2,
            5,
            6,
            2,
            new double[] {1, 1, 1},
            (t, c, x, y, z) -> t + c + 2 * x + 6 * y + 12 * z);
    for (int bits : new int[] {8, 16}) {
      Volume v = VolumeLoader.load(src, LoadOptions.DEFAULT.withBitDepth(bits));
      assertEquals(2, v.groups());
      assertEquals(4, v.groupChannels(0));
      assertEquals(2, v.groupChannels(1));
      for (int t = 0; t < 2; t++) {
        for (int c = 0; c < 6; c++) {
          int n = v.groupChannels(c / 4);
          for (int i = 0; i < 30; i++) {
            int stored =
                bits == 8
                    ? v.groupBytes(t, c / 4)[c % 4 + n * i] & 0xff
                    : v.groupShorts(t, c / 4)[c % 4 + n * i] & 0xffff;
            assertEquals(v.raw(t, c, i), stored, bits + " bits, t " + t + ", c " + c);
            int x = i % 3;
            int y = i / 3 % 2;
            int z = i / 6;
            double want = (t + c + 2 * x + 6 * y + 12 * z - c) / (1.0 + 2 * 2 + 6 + 12 * 4);
            assertEquals(want, v.value(t, c, x, y, z), 0.5 / v.maxRaw() + 1e-12);
          }
        }
      }
      if (bits == 8) {
        byte[] plane = new byte[6];
        v.copyChannel(1, 5, 6 * 3, plane);
        for (int i = 0; i < 6; i++) {
          assertEquals(v.raw(1, 5, 18 + i), plane[i] & 0xff);
        }
        assertEquals(v.raw(0, 2, 29), v.channelBytes(0, 2)[29] & 0xff);
      }
    }
    assertEquals(3, Volume.groupsOf(9));
    assertEquals(dims[0], VolumeLoader.load(src).sizeX());
  }

  @Test
  void rawUint8PassesThroughUnchanged() {
    byte[] a = new byte[2 * 3 * 4];
    for (int i = 0; i < a.length; i++) {
      a[i] = (byte) (i * 11);
    }
    Volume v =
        VolumeLoader.load(
            RawUint8Source.ofChannels(
                new int[] {2, 3, 4}, new double[] {1, 1, 1}, List.of("a"), List.of(a)));
    assertArrayEquals(a, v.groupBytes(0, 0));
    assertSame(a, v.groupBytes(0, 0), "uint8 uploads are adopted, not copied");
    assertNull(v.note());
    assertEquals("a", v.channelInfo().get(0).name());
    assertArrayEquals(new double[] {1, 1, 1}, v.channelInfo().get(0).color());
  }

  @Test
  void wideDataMapsEachChannelsMinAndMaxOverAllTimePointsOntoTheTextureRange() {
    // Channel 0 spans 100…300 across two time points, channel 1 is −1…1.
    FunctionSource src =
        new FunctionSource(
            4,
            1,
            1,
            2,
            2,
            new double[] {1, 1, 1},
            (t, c, x, y, z) -> c == 0 ? 100 + 100 * t + 33.3f * x : (x - 1.5f) / 1.5f);
    Volume v = VolumeLoader.load(src, LoadOptions.DEFAULT.withBitDepth(8));
    assertEquals(0, v.raw(0, 0, 0));
    assertEquals(255, v.raw(1, 0, 3)); // 300 is only reached at t = 1
    assertEquals(Math.round(99.9 / (299.9 - 100) * 255), v.raw(0, 0, 3));
    assertEquals(0, v.raw(0, 1, 0));
    assertEquals(255, v.raw(0, 1, 3));
    Volume wide = VolumeLoader.load(src, LoadOptions.DEFAULT.withBitDepth(16));
    assertEquals(65535, wide.raw(1, 0, 3));
    // x = 1 → (−1/3 + 1) / 2 of the range
    assertEquals(Math.round(65535 / 3.0), wide.raw(0, 1, 1));
  }

  @Test
  void constantAndNaNChannelsLoadAsZero() {
    Volume v =
        VolumeLoader.load(
            new FunctionSource(
                3, 2, 2, 2, 1, new double[] {1, 1, 1}, (t, c, x, y, z) -> c == 0 ? 7 : Float.NaN));
    for (int i = 0; i < 12; i++) {
      assertEquals(0, v.raw(0, 0, i));
      assertEquals(0, v.raw(0, 1, i));
    }
  }

  @Test
  void oversizedVolumesAreDownsampledToTheTextureLimitKeepingTheOriginalGrid() {
    FunctionSource src =
        new FunctionSource(40, 20, 10, 1, 1, new double[] {0.5, 0.5, 2}, (t, c, x, y, z) -> x);
    Volume v = VolumeLoader.load(src, LoadOptions.DEFAULT.withLimits(16, 1L << 30));
    assertEquals(16, v.sizeX());
    assertEquals(16, v.sizeY());
    assertEquals(10, v.sizeZ());
    assertTrue(v.isDownsampled());
    assertNotNull(v.note());
    assertTrue(v.note().contains("40×20×10"), v.note());
    assertArrayEquals(new int[] {40, 20, 10}, v.sourceGeometry().dims());
    // Same world box: stored voxel i covers source voxels [2.5 i, 2.5 (i+1)), so the source
    // coordinate 2.5 i + 0.75 lies at its centre.
    assertEquals(v.sourceGeometry().halfExtents(), v.geometry().halfExtents());
    assertEquals(3, v.sourceToStored(new Vec3(2.5 * 3 + 0.75, 0, 0)).x(), 1e-12);
    assertEquals(0, v.sourceToStored(new Vec3(-0.5, 0, 0)).x() + 0.5, 1e-12);
    // Box averaging of a ramp keeps the ramp: stored x=3 averages source x 7…9 (integer data at
    // 16 bits is stored as raw − min).
    assertEquals(8, v.raw(0, 0, 3));
    assertEquals(8.0 / 39, v.value(0, 0, 3, 0, 0), 1e-15);
  }

  @Test
  void volumesOverTheByteBudgetShrinkUniformly() {
    int[] t =
        VolumeLoader.fittedDims(
            new int[] {512, 512, 256}, 2, LoadOptions.DEFAULT.withLimits(2048, 16L << 20));
    long bytes = (long) t[0] * t[1] * t[2] * 2;
    assertTrue(bytes <= 16L << 20, "fits: " + bytes);
    assertTrue(bytes > (16L << 20) / 2, "not shrunk more than needed: " + bytes);
    assertEquals(2.0, (double) t[0] / t[2], 0.05);
  }

  @Test
  void valuesAtSourceReadTheNearestStoredVoxel() {
    FunctionSource src =
        new FunctionSource(8, 8, 8, 1, 1, new double[] {1, 1, 1}, (t, c, x, y, z) -> z);
    Volume v = VolumeLoader.load(src);
    assertArrayEquals(new double[] {5 / 7.0}, v.valuesAtSource(0, new Vec3(2, 3, 4.6)), 1e-12);
    assertNull(v.valuesAtSource(0, new Vec3(-1, 0, 0)));
  }

  @Test
  void rawSourcesRefuseMismatchedSizes() {
    IllegalArgumentException e =
        assertThrows(
            IllegalArgumentException.class,
            () ->
                RawUint8Source.ofChannels(
                    new int[] {2, 2, 2},
                    new double[] {1, 1, 1},
                    List.of("a"),
                    List.of(new byte[7])));
    assertTrue(e.getMessage().contains("7 bytes"), e.getMessage());
    assertThrows(
        IllegalArgumentException.class,
        () ->
            RawUint8Source.ofChannels(
                new int[] {2, 2, 2},
                new double[] {1, 1, 1},
                List.of("a", "b"),
                List.of(new byte[8])));
  }

  @Test
  void absurdlyAnisotropicVoxelsAreRefusedNamingPixelPhysicalSize() {
    for (double[] size :
        new double[][] {{1, 1, 1e-300}, {1e300, 1, 1}, {1, 2.0001e4, 2}, {1, Double.NaN, 1}}) {
      FunctionSource s = new FunctionSource(4, 4, 4, 1, 1, size, (t, c, x, y, z) -> x + y + z);
      IllegalArgumentException e =
          assertThrows(IllegalArgumentException.class, () -> VolumeLoader.load(s));
      assertTrue(e.getMessage().startsWith("PixelPhysicalSize"), e.getMessage());
    }
    // At the limit, an image loads.
    FunctionSource ok =
        new FunctionSource(
            4,
            4,
            4,
            1,
            1,
            new double[] {1, 1, 1 / VolumeLoader.MAX_ANISOTROPY},
            (t, c, x, y, z) -> x);
    assertEquals(4, VolumeLoader.load(ok).sizeZ());
  }

  @Test
  void aDownsampledLabelChannelKeepsIdsInsteadOfAveragingThem() {
    int n = 20;
    VoxelSource labels =
        new VoxelSource() {
          public int sizeX() {
            return n;
          }

          public int sizeY() {
            return n;
          }

          public int sizeZ() {
            return n;
          }

          public int channels() {
            return 1;
          }

          public int frames() {
            return 1;
          }

          public double[] voxelSize() {
            return new double[] {1, 1, 1};
          }

          public void readPlane(int t, int c, int z, float[] dest) {
            for (int i = 0; i < dest.length; i++) {
              dest[i] = (i % n) < n / 2 ? 3 : 1000; // two ids side by side
            }
          }

          public String channelName(int c) {
            return "ids";
          }

          public boolean labelChannel(int c) {
            return true;
          }
        };
    Volume v = VolumeLoader.load(labels, LoadOptions.DEFAULT.withLimits(7, 1L << 30));
    assertTrue(v.sizeX() < n, "downsampled");
    java.util.Set<Double> ids = new java.util.TreeSet<>();
    for (int x = 0; x < v.sizeX(); x++) {
      ids.add(v.sourceValue(0, 0, x, 1, 1));
    }
    assertEquals(java.util.Set.of(3.0, 1000.0), ids);
    assertTrue(v.channelInfo().get(0).labels());
  }
}
