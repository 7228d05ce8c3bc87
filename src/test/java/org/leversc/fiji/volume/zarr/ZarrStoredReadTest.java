package org.leversc.fiji.volume.zarr;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.leversc.fiji.volume.multires.MultiResolutionSource;

/**
 * Integer arrays read as stored 16-bit values straight from their chunks (never through float) give
 * what the float read and the exact mapping give, missing chunks and clamping included.
 */
class ZarrStoredReadTest {

  @TempDir Path dir;

  @ParameterizedTest
  @ValueSource(strings = {"|u1", "|i1", "<u2", ">u2", "<i2", ">i2"})
  void storedValuesAreRawMinusTheOffsetClampedAsTheFloatPathStoresThem(String dtype)
      throws Exception {
    Path array = dir.resolve("a");
    ZarrTestWriter.Spec s =
        new ZarrTestWriter.Spec(new long[] {2, 13, 21, 19}, new int[] {1, 8, 16, 12});
    s.dtype = dtype;
    s.fill = "3";
    s.values = p -> ZarrArrayReadTest.value(dtype, p[0], p[1], p[2], p[3]);
    s.skip = c -> c[1] == 1 && c[2] == 0; // missing chunks read as the fill value
    ZarrTestWriter.write(array, s);
    try (OmeZarrSource src = OmeZarrSource.open(array.toString())) {
      int[] min = {2, 3, 1};
      int[] size = {15, 17, 12};
      int n = size[0] * size[1] * size[2];
      for (int c = 0; c < 2; c++) {
        float[] f = new float[n];
        src.read(0, 0, c, min, size, f);
        boolean signed = dtype.contains("i");
        boolean oneByte = dtype.endsWith("1");
        // Some values fall below the offset (stored as 0), some above offset + full (as full).
        long offset = signed ? (oneByte ? -50 : -200) : 40;
        int full = oneByte ? (signed ? 100 : 200) : (signed ? 20000 : 40000);
        short[] stored = new short[n];
        src.readStored(0, 0, c, min, size, offset, full, stored);
        int clampedLow = 0;
        int clampedHigh = 0;
        for (int i = 0; i < n; i++) {
          int want = MultiResolutionSource.storedOf(Math.round((double) f[i]), offset, full);
          assertEquals(want, stored[i] & 0xFFFF, dtype + " channel " + c + " voxel " + i);
          clampedLow += want == 0 ? 1 : 0;
          clampedHigh += want == full ? 1 : 0;
        }
        assertTrue(clampedLow > 0 && clampedHigh > 0, "both clamps are exercised");
      }
    }
  }
}
