package org.leversc.fiji.volume;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import net.imglib2.Cursor;
import net.imglib2.img.array.ArrayImg;
import net.imglib2.img.array.ArrayImgs;
import net.imglib2.img.basictypeaccess.array.FloatArray;
import net.imglib2.img.basictypeaccess.array.ShortArray;
import net.imglib2.type.numeric.integer.UnsignedShortType;
import net.imglib2.type.numeric.real.FloatType;
import net.imglib2.view.Views;
import org.junit.jupiter.api.Test;

class ImgLib2SourceTest {

  @Test
  void threeDimensionalImagesLoadAsOneChannel() {
    ArrayImg<UnsignedShortType, ShortArray> img = ArrayImgs.unsignedShorts(4, 3, 2);
    Cursor<UnsignedShortType> cur = img.localizingCursor();
    while (cur.hasNext()) {
      cur.fwd();
      cur.get().set(cur.getIntPosition(0) + 10 * cur.getIntPosition(2));
    }
    Volume v = ImgLib2Source.load(img, "XYZ", new double[] {1, 1, 2}, LoadOptions.DEFAULT);
    assertEquals(1, v.channels());
    assertEquals(16, v.bitDepth(), "uint16 data is stored at 16 bits");
    assertEquals(0, v.value(0, 0, 0, 0, 0));
    assertEquals(1, v.value(0, 0, 3, 2, 1));
    assertEquals(13, v.sourceValue(0, 0, 3, 2, 1), "raw values are kept exactly");
    assertEquals(2.0, v.sourceGeometry().voxelSize(2));
  }

  @Test
  void channelAndTimeAxesFollowTheNamedOrder() {
    // Dimensions X=3, Y=2, C=2, Z=2, T=2 (ImageJ's XYCZT).
    ArrayImg<FloatType, FloatArray> img = ArrayImgs.floats(3, 2, 2, 2, 2);
    Cursor<FloatType> cur = img.localizingCursor();
    while (cur.hasNext()) {
      cur.fwd();
      int c = cur.getIntPosition(2);
      int z = cur.getIntPosition(3);
      int t = cur.getIntPosition(4);
      cur.get().set(c == 0 ? z + 2 * t : -cur.getIntPosition(0));
    }
    Volume v = ImgLib2Source.load(img, "XYCZT", new double[] {1, 1, 1}, LoadOptions.DEFAULT);
    assertEquals(2, v.channels());
    assertEquals(2, v.frames());
    assertEquals(2, v.sizeZ());
    assertEquals(0, v.value(0, 0, 0, 0, 0));
    assertEquals(1, v.value(1, 0, 2, 1, 1)); // z=1, t=1 → 3, the maximum
    assertEquals(3, v.sourceValue(1, 0, 2, 1, 1));
    assertEquals(1, v.value(0, 1, 0, 0, 0)); // −x is largest at x=0
    assertEquals(0, v.value(0, 1, 2, 0, 0));
    assertEquals(-2, v.sourceValue(0, 1, 2, 0, 0));
  }

  @Test
  void intervalsWithAnOffsetAreReadFromTheirMinimum() {
    ArrayImg<FloatType, FloatArray> img = ArrayImgs.floats(6, 6, 6);
    Cursor<FloatType> cur = img.localizingCursor();
    while (cur.hasNext()) {
      cur.fwd();
      cur.get().set(cur.getIntPosition(0));
    }
    var view = Views.interval(img, new long[] {2, 0, 0}, new long[] {4, 5, 5});
    Volume v = ImgLib2Source.load(view, "XYZ", new double[] {1, 1, 1}, LoadOptions.DEFAULT);
    assertEquals(3, v.sizeX());
    assertEquals(0, v.value(0, 0, 0, 0, 0));
    assertEquals(1, v.value(0, 0, 2, 0, 0));
    assertEquals(4, v.sourceValue(0, 0, 2, 0, 0));
  }

  @Test
  void badAxisNamesAreExplained() {
    ArrayImg<FloatType, FloatArray> img = ArrayImgs.floats(2, 2, 2);
    var e =
        assertThrows(
            IllegalArgumentException.class,
            () -> new ImgLib2Source<>(img, "XY", new double[] {1, 1, 1}));
    assertTrue(e.getMessage().contains("3"), e.getMessage());
    assertThrows(
        IllegalArgumentException.class,
        () -> new ImgLib2Source<>(img, "XYQ", new double[] {1, 1, 1}));
    assertThrows(
        IllegalArgumentException.class,
        () -> new ImgLib2Source<>(img, "XXZ", new double[] {1, 1, 1}));
    assertThrows(
        IllegalArgumentException.class,
        () -> new ImgLib2Source<>(img, "ZCT", new double[] {1, 1, 1}));
  }
}
