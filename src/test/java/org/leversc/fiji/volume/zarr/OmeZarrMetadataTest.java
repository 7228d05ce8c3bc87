package org.leversc.fiji.volume.zarr;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.leversc.fiji.volume.multires.SourceChannel;

/**
 * How OME-NGFF 0.4 metadata becomes levels, dims, voxel sizes and channels, and what is refused.
 */
class OmeZarrMetadataTest {

  @TempDir Path dir;

  /** A pyramid with the given axes and per-level shapes (array order), values from the index. */
  private Path pyramid(String name, String axes, long[][] shapes, double[][] scales, String omero)
      throws IOException {
    Path root = dir.resolve(name);
    ZarrTestWriter.writeMultiscales(root, axes, scales, omero, null);
    for (int l = 0; l < shapes.length; l++) {
      int[] chunks = new int[axes.length()];
      for (int k = 0; k < chunks.length; k++) {
        chunks[k] = "tc".indexOf(axes.charAt(k)) >= 0 ? 1 : 8;
      }
      ZarrTestWriter.Spec s = new ZarrTestWriter.Spec(shapes[l], chunks);
      int level = l;
      s.values =
          p -> {
            long v = level * 1000;
            for (int k = 0; k < p.length; k++) {
              v += p[k] * (long) Math.pow(10, axes.length() - 1 - k);
            }
            return v % 65536;
          };
      ZarrTestWriter.write(root.resolve(String.valueOf(l)), s);
    }
    return root;
  }

  @Test
  void axesInAnyLayoutGiveXyzDimsChannelsAndTimePoints() throws IOException {
    record Case(String axes, long[] shape, int[] dims, int c, int t) {}
    for (Case k :
        List.of(
            new Case("tczyx", new long[] {3, 2, 5, 6, 7}, new int[] {7, 6, 5}, 2, 3),
            new Case("czyx", new long[] {2, 5, 6, 7}, new int[] {7, 6, 5}, 2, 1),
            new Case("zyx", new long[] {5, 6, 7}, new int[] {7, 6, 5}, 1, 1),
            new Case("tyx", new long[] {4, 6, 7}, new int[] {7, 6, 1}, 1, 4),
            new Case("cyx", new long[] {3, 6, 7}, new int[] {7, 6, 1}, 3, 1),
            new Case("yx", new long[] {6, 7}, new int[] {7, 6, 1}, 1, 1),
            new Case("xyz", new long[] {7, 6, 5}, new int[] {7, 6, 5}, 1, 1))) {
      double[] scale = new double[k.axes.length()];
      java.util.Arrays.fill(scale, 1);
      Path root = pyramid(k.axes, k.axes, new long[][] {k.shape}, new double[][] {scale}, null);
      try (OmeZarrSource src = OmeZarrSource.open(root.toString())) {
        assertArrayEquals(k.dims, src.dims(0), k.axes);
        assertEquals(k.c, src.channels(), k.axes);
        assertEquals(k.t, src.frames(), k.axes);
        // Voxel (x, y, z) = (3, 2, min(1, Z-1)) of the last channel and time point.
        int z = Math.min(1, k.dims[2] - 1);
        float[] out = new float[1];
        src.read(0, k.t - 1, k.c - 1, new int[] {3, 2, z}, new int[] {1, 1, 1}, out);
        long want = 0;
        for (int a = 0; a < k.axes.length(); a++) {
          char axis = k.axes.charAt(a);
          long p =
              switch (axis) {
                case 't' -> k.t - 1;
                case 'c' -> k.c - 1;
                case 'z' -> z;
                case 'y' -> 2;
                default -> 3;
              };
          want += p * (long) Math.pow(10, k.axes.length() - 1 - a);
        }
        assertEquals(want, (long) out[0], k.axes);
      }
    }
  }

  @Test
  void levelsAreFinestFirstWithVoxelSizesFromTheirScales() throws IOException {
    // Listed coarsest first: the reader sorts them.
    Path root = dir.resolve("p");
    ZarrTestWriter.writeMultiscales(
        root, "czyx", new double[][] {{1, 4, 2, 1}, {1, 2, 1, 0.5}}, null, "named");
    ZarrTestWriter.write(
        root.resolve("0"),
        new ZarrTestWriter.Spec(new long[] {1, 4, 8, 10}, new int[] {1, 4, 8, 8}));
    ZarrTestWriter.write(
        root.resolve("1"),
        new ZarrTestWriter.Spec(new long[] {1, 8, 16, 20}, new int[] {1, 4, 8, 8}));
    try (OmeZarrSource src = OmeZarrSource.open(root.toString())) {
      assertEquals("named", src.title());
      assertEquals(2, src.levels());
      assertArrayEquals(new int[] {20, 16, 8}, src.dims(0));
      assertArrayEquals(new int[] {10, 8, 4}, src.dims(1));
      assertArrayEquals(new double[] {0.5, 1, 2}, src.voxelSize(0));
      assertArrayEquals(new double[] {1, 2, 4}, src.voxelSize(1));
      assertEquals("micrometer", src.units()[0]);
      assertEquals("µm", src.unit(), "the unit the viewer shows (SPEC §2)");
      assertEquals("1", src.array(0).path());
      assertArrayEquals(new int[] {1, 4, 8, 8}, src.array(0).chunks());
    }
  }

  @Test
  void theParsedMetadataCarriesEveryAxisWithItsRoleAndUnitAndTheLabelImages() throws IOException {
    Path root =
        pyramid(
            "units",
            "tczyx",
            new long[][] {{2, 1, 4, 6, 8}},
            new double[][] {{1, 1, 1, 1, 1}},
            null);
    Files.createDirectories(root.resolve("labels"));
    Files.writeString(
        root.resolve("labels/.zattrs"), "{\"labels\": [\"cells\", \"../outside\", \"nuclei\", 7]}");
    OmeNgffImage image = OmeNgff.read(new DirectoryStore(root));
    assertEquals("tczyx", image.axes().stream().map(a -> "" + a.role()).reduce("", String::concat));
    assertEquals("time", image.axes().get(0).type());
    assertNull(image.unit('t'));
    assertEquals("micrometer", image.unit('z'));
    assertArrayEquals(
        new String[] {"micrometer", "micrometer", "micrometer"}, image.spatialUnits());
    assertEquals(4, image.axisOf('x'));
    assertEquals(List.of("cells", "nuclei"), image.labels());
    assertEquals(1, image.levels().size());
    assertArrayEquals(new long[] {2, 1, 4, 6, 8}, image.levels().get(0).shape());
    assertEquals(2, image.levels().get(0).zarrFormat());
    try (OmeZarrSource src = OmeZarrSource.open(root.toString())) {
      assertEquals(image.labels(), src.metadata().labels());
    }

    // A plain array: the last axes of t, c, z, y, x, no units, no labels.
    Path plain = dir.resolve("plain");
    ZarrTestWriter.write(plain, new ZarrTestWriter.Spec(new long[] {3, 4, 5}, new int[] {2, 2, 2}));
    OmeNgffImage p = OmeNgff.read(new DirectoryStore(plain));
    assertEquals(1, p.axisOf('y'));
    assertEquals(-1, p.axisOf('t'));
    assertArrayEquals(new String[] {null, null, null}, p.spatialUnits());
    assertTrue(p.labels().isEmpty());
  }

  @Test
  void omeroChannelsGiveNamesColoursAndWindows() throws IOException {
    Path root =
        pyramid(
            "o",
            "czyx",
            new long[][] {{3, 2, 8, 8}},
            new double[][] {{1, 1, 1, 1}},
            "{\"channels\": [{\"label\": \"DAPI\", \"color\": \"FF00FF\", \"window\":"
                + " {\"min\": 0, \"max\": 4095, \"start\": 100, \"end\": 2000}},"
                + " {\"label\": \"GFP\", \"color\": \"nonsense\"}]}");
    try (OmeZarrSource src = OmeZarrSource.open(root.toString())) {
      List<SourceChannel> ch = src.channelInfo();
      assertEquals(3, ch.size());
      assertEquals("DAPI", ch.get(0).name());
      assertArrayEquals(new double[] {1, 0, 1}, ch.get(0).color());
      assertEquals(0, ch.get(0).min());
      assertEquals(4095, ch.get(0).max());
      assertEquals(100, ch.get(0).start());
      assertEquals(2000, ch.get(0).end());
      assertEquals("GFP", ch.get(1).name());
      assertNull(ch.get(1).color());
      assertTrue(Double.isNaN(ch.get(1).max()));
      assertNull(ch.get(2).name(), "a channel omero does not list is unknown");
    }
  }

  @Test
  void aPlainArrayIsOneLevelNamedAfterItsDirectory() throws IOException {
    Path root = dir.resolve("plain.zarr");
    ZarrTestWriter.write(
        root, new ZarrTestWriter.Spec(new long[] {2, 3, 4, 5}, new int[] {1, 2, 2, 2}));
    try (OmeZarrSource src = OmeZarrSource.open(root.toString() + "/")) {
      assertEquals("plain.zarr", src.title());
      assertEquals(1, src.levels());
      assertEquals(2, src.channels());
      assertArrayEquals(new int[] {5, 4, 3}, src.dims(0));
      assertArrayEquals(new double[] {1, 1, 1}, src.voxelSize(0));
    }
  }

  @Test
  void aBioformats2rawRootOpensItsFirstImage() throws IOException {
    Path root = dir.resolve("b2r");
    Files.createDirectories(root);
    Files.writeString(root.resolve(".zattrs"), "{\"bioformats2raw.layout\": 3}");
    Files.writeString(root.resolve(".zgroup"), "{\"zarr_format\": 2}");
    ZarrTestWriter.writeMultiscales(
        root.resolve("0"), "zyx", new double[][] {{1, 1, 1}}, null, null);
    ZarrTestWriter.write(
        root.resolve("0/0"), new ZarrTestWriter.Spec(new long[] {3, 4, 5}, new int[] {2, 2, 2}));
    try (OmeZarrSource src = OmeZarrSource.open(root.toString())) {
      assertArrayEquals(new int[] {5, 4, 3}, src.dims(0));
    }
  }

  private IOException refused(Path root) {
    return assertThrows(IOException.class, () -> Sources.open(root.toString()));
  }

  private Path arrayWith(String name, String field, String json) throws IOException {
    Path root = dir.resolve(name);
    ZarrTestWriter.write(root, new ZarrTestWriter.Spec(new long[] {3, 4, 5}, new int[] {2, 2, 2}));
    var meta =
        (com.fasterxml.jackson.databind.node.ObjectNode)
            ZarrTestWriter.JSON.readTree(root.resolve(".zarray").toFile());
    meta.set(field, ZarrTestWriter.JSON.readTree(json));
    Files.write(root.resolve(".zarray"), ZarrTestWriter.JSON.writeValueAsBytes(meta));
    return root;
  }

  @Test
  void whatTheReaderDoesNotTakeIsRefusedSayingWhat() throws IOException {
    assertTrue(refused(arrayWith("d", "dtype", "\"<i4\"")).getMessage().contains("dtype \"<i4\""));
    assertTrue(refused(arrayWith("o", "order", "\"K\"")).getMessage().contains("order \"K\""));
    assertTrue(
        refused(arrayWith("f", "filters", "[{\"id\": \"delta\", \"dtype\": \"<u2\"}]"))
            .getMessage()
            .contains("filters"));
    assertTrue(
        refused(arrayWith("c", "compressor", "{\"id\": \"lzma\"}"))
            .getMessage()
            .contains("compressor \"lzma\""));
    assertTrue(
        refused(arrayWith("s", "dimension_separator", "\"-\""))
            .getMessage()
            .contains("dimension_separator"));
    IOException big = refused(arrayWith("big", "shape", "[3, 4, 70000]"));
    assertTrue(big.getMessage().contains("X = 70000"), big.getMessage());

    Path v3 = dir.resolve("v3");
    Files.createDirectories(v3);
    Files.writeString(v3.resolve("zarr.json"), "{\"zarr_format\": 3, \"node_type\": \"group\"}");
    assertTrue(
        refused(v3).getMessage().contains("zarr.json has no multiscales"),
        refused(v3).getMessage());
    Files.writeString(
        v3.resolve("zarr.json"),
        "{\"zarr_format\": 3, \"node_type\": \"array\", \"shape\": [4, 4],"
            + " \"data_type\": \"uint32\", \"chunk_grid\": {\"name\": \"regular\","
            + " \"configuration\": {\"chunk_shape\": [2, 2]}}, \"fill_value\": 0,"
            + " \"codecs\": [{\"name\": \"bytes\"}]}");
    assertTrue(refused(v3).getMessage().contains("data_type \"uint32\""), refused(v3).getMessage());

    Path empty = dir.resolve("empty");
    Files.createDirectories(empty);
    assertTrue(refused(empty).getMessage().contains("no OME-Zarr multiscales"));
    assertTrue(
        refused(dir.resolve("absent")).getMessage().contains("not a directory"),
        "a path that is not there");

    Path badAxes = pyramid("ax", "zyx", new long[][] {{3, 4, 5}}, new double[][] {{1, 1, 1}}, null);
    String attrs =
        Files.readString(badAxes.resolve(".zattrs"))
            .replace("\"z\"", "\"q\"")
            .replace("\"space\"", "\"other\"");
    Files.writeString(badAxes.resolve(".zattrs"), attrs);
    assertTrue(refused(badAxes).getMessage().contains("is not one of t, c, z, y, x"));
  }

  @Test
  void fortranOrderArraysReadTheSameValues() throws IOException {
    // Written in C order, then the same values stored transposed with order F.
    Path c = dir.resolve("c");
    ZarrTestWriter.Spec s = new ZarrTestWriter.Spec(new long[] {3, 4, 5}, new int[] {3, 4, 5});
    s.values = p -> p[0] * 100 + p[1] * 10 + p[2];
    ZarrTestWriter.write(c, s);
    Path f = dir.resolve("f");
    Files.createDirectories(f);
    Files.writeString(
        f.resolve(".zarray"), Files.readString(c.resolve(".zarray")).replace("\"C\"", "\"F\""));
    byte[] raw = new byte[60 * 2];
    for (int z = 0; z < 3; z++) {
      for (int y = 0; y < 4; y++) {
        for (int x = 0; x < 5; x++) {
          ZarrTestWriter.store(raw, z + 3 * (y + 4 * x), "<u2", z * 100 + y * 10 + x);
        }
      }
    }
    Files.write(f.resolve("0.0.0"), raw);
    try (OmeZarrSource a = OmeZarrSource.open(c.toString());
        OmeZarrSource b = OmeZarrSource.open(f.toString())) {
      float[] va = new float[60];
      float[] vb = new float[60];
      a.read(0, 0, 0, new int[3], new int[] {5, 4, 3}, va);
      b.read(0, 0, 0, new int[3], new int[] {5, 4, 3}, vb);
      assertArrayEquals(va, vb);
      assertEquals(234, va[4 + 5 * (3 + 4 * 2)]);
    }
  }
}
