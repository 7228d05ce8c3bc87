package org.leversc.fiji.volume.multires;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;

class SourceMetadataTest {

  private static SourceMetadata twoLevels() {
    return new SourceMetadata(
        "img",
        new int[][] {{8, 6, 4}, {4, 3, 2}},
        new double[][] {{1, 1, 2}, {2, 2, 4}},
        2,
        3,
        null,
        true);
  }

  @Test
  void missingChannelInfoIsUnknownPerChannelAndUnitDefaultsToMicrometres() {
    SourceMetadata m = twoLevels();
    assertEquals(List.of(SourceChannel.unknown(), SourceChannel.unknown()), m.channelInfo());
    assertEquals(org.leversc.fiji.math.LengthUnit.MICROMETRE, m.unit());
    assertEquals(2, m.levels());
  }

  @Test
  void arraysAreCopiedInAndOut() {
    int[][] dims = {{8, 6, 4}};
    SourceMetadata m =
        new SourceMetadata("img", dims, new double[][] {{1, 1, 1}}, 1, 1, null, false);
    dims[0][0] = 99;
    assertEquals(8, m.dims(0)[0]);
    m.dims(0)[0] = 99;
    m.dims()[0][0] = 99;
    m.voxelSizes()[0][0] = 99;
    assertEquals(8, m.dims(0)[0]);
    assertEquals(1, m.voxelSize(0)[0]);
  }

  @Test
  void aLevelOutsideTheSourceIsNamed() {
    IllegalArgumentException e =
        assertThrows(IllegalArgumentException.class, () -> twoLevels().dims(2));
    assertEquals("level 2 of 2", e.getMessage());
    assertThrows(IllegalArgumentException.class, () -> twoLevels().voxelSize(-1));
  }

  @Test
  void channelDescriptionsMustMatchTheChannels() {
    IllegalArgumentException e =
        assertThrows(
            IllegalArgumentException.class,
            () ->
                new SourceMetadata(
                    "img",
                    new int[][] {{1, 1, 1}},
                    new double[][] {{1, 1, 1}},
                    2,
                    1,
                    List.of(SourceChannel.unknown()),
                    true));
    assertTrue(e.getMessage().contains("1 channel descriptions for 2"), e.getMessage());
    assertThrows(
        IllegalArgumentException.class,
        () -> new SourceMetadata("img", new int[0][], new double[0][], 1, 1, null, true));
    assertThrows(
        IllegalArgumentException.class,
        () ->
            new SourceMetadata("img", new int[][] {{1, 1, 1}}, new double[2][3], 1, 1, null, true));
  }

  @Test
  void withLevelsAndWithChannelsKeepTheRest() {
    SourceMetadata m =
        new SourceMetadata(
            "img", new int[][] {{8, 8, 8}}, new double[][] {{1, 1, 1}}, 1, 2, null, true, "mm");
    SourceMetadata more =
        m.withLevels(new int[][] {{8, 8, 8}, {4, 4, 4}}, new double[][] {{1, 1, 1}, {2, 2, 2}});
    assertEquals(2, more.levels());
    assertEquals("mm", more.unit());
    assertEquals(2, more.frames());
    assertArrayEquals(new double[] {2, 2, 2}, more.voxelSize(1));
    SourceMetadata labelled =
        m.withChannels(List.of(SourceChannel.unknown(), SourceChannel.labelIds("cells")), false);
    assertEquals(2, labelled.channels());
    assertEquals("cells", labelled.channelInfo().get(1).name());
    assertEquals(false, labelled.integer());
    assertEquals("img", labelled.title());
    assertEquals(m, m.withLevels(m.dims(), m.voxelSizes()));
  }

  @Test
  void sourcesThatDeriveLevelsCarryTheirBaseMetadata() {
    SourceMetadata base =
        new SourceMetadata(
            "img",
            new int[][] {{8, 8, 2}},
            new double[][] {{1, 1, 4}},
            1,
            1,
            List.of(new SourceChannel("a", null, 0, 9, 1, 8)),
            true,
            "nm");
    MultiResolutionSource src =
        new MultiResolutionSource() {
          @Override
          public SourceMetadata sourceMetadata() {
            return base;
          }

          @Override
          public void read(int level, int time, int channel, int[] min, int[] size, float[] out) {}
        };
    DownsampledLevels d = new DownsampledLevels(src, 1);
    assertEquals(2, d.levels());
    assertArrayEquals(new int[] {4, 4, 2}, d.dims(1));
    assertEquals("nm", d.unit());
    assertEquals("a", d.channelInfo().get(0).name());
    assertEquals("img", d.title());
  }
}
