package org.leversc.fiji.volume.zarr;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.leversc.fiji.params.FigureState;
import org.leversc.fiji.volume.Volume;
import org.leversc.fiji.volume.multires.CacheBudgets;
import org.leversc.fiji.volume.multires.MultiResolutionImage;

/**
 * An OME-Zarr image with a {@code labels} group, as the ome-zarr library writes it ({@code
 * labels/.zattrs} listing the label images, each a multiscale image with {@code image-label}
 * metadata): its label images open as label channels after the image's own.
 */
class OmeZarrLabelsTest {

  @TempDir Path dir;

  private static final long[][] SHAPES = {{2, 6, 16, 20}, {2, 3, 8, 10}};
  private static final double[][] SCALES = {{1, 1, 0.5, 0.5}, {1, 2, 1, 1}};

  /** Ids in blocks of 4 × 4 × 2 voxels, 0 in the first columns, up to a few hundred. */
  static long id(long z, long y, long x) {
    return x < 4 ? 0 : (1 + x / 4 + 5 * (y / 4) + 25 * (z / 2)) * 7 % 500;
  }

  private Path image(boolean withLabels, long[] labelShape0) throws IOException {
    Path root = dir.resolve(withLabels ? "with" : "without");
    ZarrTestWriter.writeMultiscales(root, "czyx", SCALES, null, null);
    for (int l = 0; l < 2; l++) {
      ZarrTestWriter.Spec s = new ZarrTestWriter.Spec(SHAPES[l], new int[] {1, 4, 8, 8});
      s.values = p -> 100 + p[0] * 50 + p[3];
      ZarrTestWriter.write(root.resolve(String.valueOf(l)), s);
    }
    if (withLabels) {
      Path labels = root.resolve("labels");
      Files.createDirectories(labels);
      Files.writeString(labels.resolve(".zgroup"), "{\"zarr_format\": 2}");
      Files.writeString(labels.resolve(".zattrs"), "{\"labels\": [\"nuclei\", \"missing\"]}");
      Path nuclei = labels.resolve("nuclei");
      ZarrTestWriter.writeMultiscales(
          nuclei, "zyx", new double[][] {{1, 0.5, 0.5}, {2, 1, 1}}, null, "nuclei");
      // The image-label metadata the ome-zarr library adds beside multiscales.
      var attrs =
          (com.fasterxml.jackson.databind.node.ObjectNode)
              ZarrTestWriter.JSON.readTree(nuclei.resolve(".zattrs").toFile());
      attrs
          .putObject("image-label")
          .put("version", "0.4")
          .putObject("source")
          .put("image", "../../");
      Files.write(nuclei.resolve(".zattrs"), ZarrTestWriter.JSON.writeValueAsBytes(attrs));
      long[][] shapes = {labelShape0, {3, 8, 10}};
      for (int l = 0; l < 2; l++) {
        int level = l;
        ZarrTestWriter.Spec s = new ZarrTestWriter.Spec(shapes[l], new int[] {4, 8, 8});
        s.dtype = "<u2";
        s.values = p -> level == 0 ? id(p[0], p[1], p[2]) : id(2 * p[0], 2 * p[1], 2 * p[2]);
        ZarrTestWriter.write(nuclei.resolve(String.valueOf(l)), s);
      }
    }
    return root;
  }

  @Test
  void aLabelsGroupOpensAsLabelChannels() throws IOException {
    OmeZarrSource s = OmeZarrSource.open(image(true, new long[] {6, 16, 20}).toString());
    assertEquals(3, s.channels(), "two channels and the nuclei (the missing label is left out)");
    assertTrue(s.channelInfo().get(2).labels());
    assertEquals("nuclei", s.channelInfo().get(2).name());
    assertFalse(s.channelInfo().get(0).labels());
    float[] out = new float[20];
    s.read(0, 0, 2, new int[] {0, 5, 3}, new int[] {20, 1, 1}, out);
    for (int x = 0; x < 20; x++) {
      assertEquals(id(3, 5, x), out[x], 0.0, "x " + x);
    }
    try (MultiResolutionImage img =
        MultiResolutionImage.open(s, new CacheBudgets(16L << 20, 16L << 20))) {
      Volume v = img.volume();
      FigureState state = FigureState.of(v);
      assertTrue(state.render().get(2).labels(), "a label channel");
      assertFalse(state.render().get(0).labels());
      double[] raw = img.raw(0, 9, 6, 4);
      assertEquals(id(4, 6, 9), raw[2], 0.0, "level 0's id");
    }
  }

  @Test
  void aLabelImageOfAnotherShapeIsLeftOut() throws IOException {
    OmeZarrSource s = OmeZarrSource.open(image(true, new long[] {6, 16, 18}).toString());
    assertEquals(2, s.channels());
    assertEquals(2, OmeZarrSource.open(image(false, null).toString()).channels());
  }
}
