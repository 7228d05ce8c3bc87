package org.leversc.fiji.volume;

import java.util.Locale;
import net.imglib2.RandomAccess;
import net.imglib2.RandomAccessibleInterval;
import net.imglib2.type.numeric.RealType;

/**
 * An imglib2 image as a voxel source. Plain imglib2 carries no axis metadata, so the caller names
 * the axes in dimension order with the letters X, Y, Z, C and T (e.g. "XYZ", "XYZC", "XYCZT"); X
 * and Y are required, the others default to a size of 1. Every channel is normalized from its own
 * min and max, as SPEC §2 does for 16/32-bit data.
 */
public final class ImgLib2Source<T extends RealType<T>> implements VoxelSource {

  private final RandomAccessibleInterval<T> image;
  private final double[] voxelSize;
  private final int[] axisDim; // X, Y, Z, C, T → image dimension
  private final long[] min;
  private final int[] size = new int[5];

  /**
   * The image dimension of each of X, Y, Z, C and T (−1 where absent) from axis letters in
   * dimension order, e.g. "XYCZT".
   *
   * @throws IllegalArgumentException where a letter is not one of them, is given twice, or X or Y
   *     is missing
   */
  public static int[] axisDimensions(String axes) {
    String a = axes.toUpperCase(Locale.ROOT);
    int[] axisDim = {-1, -1, -1, -1, -1};
    for (int d = 0; d < a.length(); d++) {
      int role = "XYZCT".indexOf(a.charAt(d));
      if (role < 0) {
        throw new IllegalArgumentException(
            "axes \"" + axes + "\": '" + a.charAt(d) + "' is not one of X, Y, Z, C, T");
      }
      if (axisDim[role] >= 0) {
        throw new IllegalArgumentException("axes \"" + axes + "\" name " + a.charAt(d) + " twice");
      }
      axisDim[role] = d;
    }
    if (axisDim[0] < 0 || axisDim[1] < 0) {
      throw new IllegalArgumentException("axes \"" + axes + "\" must include X and Y");
    }
    return axisDim;
  }

  /**
   * @param image the image
   * @param axes one letter per dimension, from X, Y, Z, C, T, each at most once
   * @param voxelSize [sx, sy, sz]
   */
  public ImgLib2Source(RandomAccessibleInterval<T> image, String axes, double[] voxelSize) {
    String a = axes.toUpperCase(Locale.ROOT);
    if (a.length() != image.numDimensions()) {
      throw new IllegalArgumentException(
          "axes \""
              + axes
              + "\" name "
              + a.length()
              + " dimensions, the image has "
              + image.numDimensions());
    }
    this.axisDim = axisDimensions(axes);
    if (voxelSize.length != 3) {
      throw new IllegalArgumentException("voxelSize needs 3 entries");
    }
    this.image = image;
    this.voxelSize = voxelSize.clone();
    this.min = image.minAsLongArray();
    for (int r = 0; r < 5; r++) {
      size[r] = axisDim[r] < 0 ? 1 : Math.toIntExact(image.dimension(axisDim[r]));
    }
  }

  /** 8 for types of at most 256 values (uint8, bits), else 32. */
  @Override
  public int bitsPerValue() {
    T t = image.getType();
    return t instanceof net.imglib2.type.numeric.IntegerType<?>
            && t.getMaxValue() - t.getMinValue() <= 255
        ? 8
        : 32;
  }

  @Override
  public boolean integerValues() {
    return image.getType() instanceof net.imglib2.type.numeric.IntegerType<?>;
  }

  /** Loads an image whose axes are named by {@code axes}. */
  public static <T extends RealType<T>> Volume load(
      RandomAccessibleInterval<T> image, String axes, double[] voxelSize, LoadOptions options) {
    return VolumeLoader.load(new ImgLib2Source<>(image, axes, voxelSize), options);
  }

  @Override
  public int sizeX() {
    return size[0];
  }

  @Override
  public int sizeY() {
    return size[1];
  }

  @Override
  public int sizeZ() {
    return size[2];
  }

  @Override
  public int channels() {
    return size[3];
  }

  @Override
  public int frames() {
    return size[4];
  }

  @Override
  public double[] voxelSize() {
    return voxelSize.clone();
  }

  @Override
  public void readPlane(int t, int c, int z, float[] dest) {
    RandomAccess<T> ra = image.randomAccess();
    long[] pos = min.clone();
    set(pos, 2, z);
    set(pos, 3, c);
    set(pos, 4, t);
    int dx = axisDim[0];
    int dy = axisDim[1];
    int i = 0;
    for (int y = 0; y < size[1]; y++) {
      pos[dy] = min[dy] + y;
      pos[dx] = min[dx];
      ra.setPosition(pos);
      for (int x = 0; x < size[0]; x++) {
        dest[i++] = ra.get().getRealFloat();
        ra.fwd(dx);
      }
    }
  }

  private void set(long[] pos, int role, int value) {
    if (axisDim[role] >= 0) {
      pos[axisDim[role]] = min[axisDim[role]] + value;
    }
  }

  @Override
  public String channelName(int c) {
    return "Channel " + (c + 1);
  }
}
