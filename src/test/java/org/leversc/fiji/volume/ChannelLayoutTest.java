package org.leversc.fiji.volume;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

class ChannelLayoutTest {

  @Test
  void channelsGoFourToAGroupInterleavedFastestTheLastGroupShorter() {
    ChannelLayout l = new ChannelLayout(6);
    assertEquals(2, l.groups());
    assertEquals(4, l.groupChannels(0));
    assertEquals(2, l.groupChannels(1));
    assertEquals(1, ChannelLayout.group(5));
    assertEquals(1, ChannelLayout.slot(5));
    assertEquals(4, ChannelLayout.first(1));
    assertEquals(2, l.stride(5));
    assertEquals(3 + 4 * 10, l.index(3, 10)); // an lbin part of four: c + 4·voxel
    assertEquals(1 + 2 * 10, l.index(5, 10));
    assertEquals(20, l.groupLength(1, 10));
    assertThrows(IllegalArgumentException.class, () -> new ChannelLayout(0));
  }

  @Test
  void theVolumeReadsEveryChannelWhereTheLayoutPutsIt() {
    int voxels = 3 * 2 * 2;
    List<byte[]> planar = new ArrayList<>();
    for (int c = 0; c < 7; c++) {
      byte[] b = new byte[voxels];
      for (int i = 0; i < voxels; i++) {
        b[i] = (byte) (10 * c + i);
      }
      planar.add(b);
    }
    Volume v =
        VolumeLoader.load(
            RawUint8Source.ofChannels(
                new int[] {3, 2, 2},
                new double[] {1, 1, 1},
                List.of("a", "b", "c", "d", "e", "f", "g"),
                planar));
    ChannelLayout l = v.layout();
    for (int c = 0; c < 7; c++) {
      byte[] group = v.groupBytes(0, ChannelLayout.group(c));
      assertEquals(l.groupLength(ChannelLayout.group(c), voxels), group.length);
      for (int i = 0; i < voxels; i++) {
        assertEquals(10 * c + i, group[l.index(c, i)] & 0xff);
        assertEquals(10 * c + i, v.raw(0, c, i));
      }
    }
  }
}
