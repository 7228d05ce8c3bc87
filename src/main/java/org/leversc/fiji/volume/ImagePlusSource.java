package org.leversc.fiji.volume;

import ij.CompositeImage;
import ij.ImagePlus;
import ij.ImageStack;
import ij.measure.Calibration;
import ij.process.ImageProcessor;
import ij.process.LUT;
import org.leversc.fiji.math.LengthUnit;

/**
 * An ImageJ hyperstack (C, Z, T; 8-, 16-, 32-bit or RGB) as a voxel source. RGB images become three
 * channels (red, green, blue) per ImageJ channel; calibration gives the voxel size and its unit
 * ("pixel", uncalibrated, is voxels); channel LUTs and display ranges give colours and initial
 * dark/bright levels, except where the display range is ImageJ's default (the type's full range, or
 * for 16- and 32-bit images the displayed slice's min…max, which ImageJ sets on opening): such an
 * image gets the first look (SPEC §2), from the whole stack. A 16-bit image's calibration function
 * (a signed 16-bit image's −32768 offset, or any other) gives its values, as ImageJ shows them.
 */
public final class ImagePlusSource implements VoxelSource {

  private final ImagePlus imp;
  private final ImageStack stack;
  private final boolean rgb;
  private final int channelsIn;
  private final float[] cTable; // 16-bit calibration function, or null

  public ImagePlusSource(ImagePlus imp) {
    if (imp == null) {
      throw new IllegalArgumentException("no image");
    }
    this.imp = imp;
    this.stack = imp.getStack();
    this.rgb = imp.getType() == ImagePlus.COLOR_RGB;
    this.channelsIn = imp.getNChannels();
    Calibration cal = imp.getCalibration();
    this.cTable =
        imp.getBitDepth() == 16 && cal != null && cal.calibrated() ? cal.getCTable() : null;
  }

  /** Loads an ImagePlus with the given options. */
  public static Volume load(ImagePlus imp, LoadOptions options) {
    return VolumeLoader.load(new ImagePlusSource(imp), options);
  }

  @Override
  public int sizeX() {
    return imp.getWidth();
  }

  @Override
  public int sizeY() {
    return imp.getHeight();
  }

  @Override
  public int sizeZ() {
    return imp.getNSlices();
  }

  @Override
  public int channels() {
    return rgb ? 3 * channelsIn : channelsIn;
  }

  @Override
  public int frames() {
    return imp.getNFrames();
  }

  @Override
  public double[] voxelSize() {
    Calibration cal = imp.getCalibration();
    return new double[] {
      positiveOr1(cal.pixelWidth), positiveOr1(cal.pixelHeight), positiveOr1(cal.pixelDepth)
    };
  }

  @Override
  public String unit() {
    String u = imp.getCalibration().getUnit();
    return u == null || u.isBlank() ? LengthUnit.VOXELS : u;
  }

  private static double positiveOr1(double v) {
    return v > 0 && !Double.isInfinite(v) ? v : 1;
  }

  private ImageProcessor processor(int t, int c, int z) {
    int ijChannel = (rgb ? c / 3 : c) + 1;
    return stack.getProcessor(imp.getStackIndex(ijChannel, z + 1, t + 1));
  }

  @Override
  public void readPlane(int t, int c, int z, float[] dest) {
    ImageProcessor ip = processor(t, c, z);
    Object pixels = ip.getPixels();
    if (pixels instanceof byte[] b) {
      for (int i = 0; i < dest.length; i++) {
        dest[i] = b[i] & 0xff;
      }
    } else if (pixels instanceof short[] s && cTable != null) {
      for (int i = 0; i < dest.length; i++) {
        dest[i] = cTable[s[i] & 0xffff];
      }
    } else if (pixels instanceof short[] s) {
      for (int i = 0; i < dest.length; i++) {
        dest[i] = s[i] & 0xffff;
      }
    } else if (pixels instanceof float[] f) {
      System.arraycopy(f, 0, dest, 0, dest.length);
    } else if (pixels instanceof int[] argb) {
      int shift = 16 - 8 * (c % 3);
      for (int i = 0; i < dest.length; i++) {
        dest[i] = (argb[i] >> shift) & 0xff;
      }
    } else {
      throw new IllegalArgumentException("unsupported pixel type " + pixels.getClass());
    }
  }

  /** An 8-bit image's own plane pixels; null for other types. */
  @Override
  public byte[] uint8Plane(int t, int c, int z) {
    return processor(t, c, z).getPixels() instanceof byte[] b ? b : null;
  }

  /** 8 for 8-bit and RGB images, 16 or 32 for the others. */
  @Override
  public int bitsPerValue() {
    int bits = imp.getBitDepth();
    return bits == 24 ? 8 : bits;
  }

  /**
   * True for 8-, 16-bit and RGB images, unless a 16-bit image's calibration function makes
   * fractions (a straight line with integer coefficients, such as signed 16-bit, keeps integers).
   */
  @Override
  public boolean integerValues() {
    if (imp.getBitDepth() == 32) {
      return false;
    }
    if (cTable == null) {
      return true;
    }
    Calibration cal = imp.getCalibration();
    double[] k = cal.getCoefficients();
    return cal.getFunction() == Calibration.STRAIGHT_LINE
        && k != null
        && k.length >= 2
        && k[0] == Math.rint(k[0])
        && k[1] == Math.rint(k[1])
        && k[1] != 0;
  }

  @Override
  public double[] fixedRange(int c) {
    int bits = imp.getBitDepth();
    return bits == 8 || bits == 24 ? new double[] {0, 255} : null;
  }

  @Override
  public String channelName(int c) {
    if (rgb) {
      String comp = new String[] {"red", "green", "blue"}[c % 3];
      return channelsIn == 1 ? comp : "Channel " + (c / 3 + 1) + " " + comp;
    }
    // A hyperstack's first slice label of each channel names it, where set.
    String label = stack.getSliceLabel(imp.getStackIndex(c + 1, 1, 1));
    if (label != null && !label.isBlank() && !label.contains("\n")) {
      return label.trim();
    }
    return "Channel " + (c + 1);
  }

  @Override
  public double[] channelColor(int c) {
    if (rgb) {
      double[] col = new double[3];
      col[c % 3] = 1;
      return col;
    }
    LUT lut = lut(c);
    if (lut == null) {
      return null;
    }
    return new double[] {
      lut.getRed(255) / 255.0, lut.getGreen(255) / 255.0, lut.getBlue(255) / 255.0
    };
  }

  /**
   * An ImageJ LUT that is neither one colour's ramp (the channel's solid colour) nor a label LUT
   * comes through as a custom map.
   */
  @Override
  public org.leversc.fiji.math.ColorMap channelMap(int c) {
    byte[][] t = lutBytes(c);
    if (t == null || org.leversc.fiji.math.ColorMap.isRamp(t[0], t[1], t[2]) || labelChannel(c)) {
      return null;
    }
    float[] rgb = new float[3 * 256];
    for (int k = 0; k < 256; k++) {
      for (int j = 0; j < 3; j++) {
        rgb[3 * k + j] = (t[j][k] & 0xff) / 255f;
      }
    }
    return org.leversc.fiji.math.ColorMap.custom(org.leversc.fiji.math.ColorMap.CUSTOM, rgb);
  }

  /**
   * A label LUT (glasbey-type) on integer data marks the channel as labels: entry 0 black and
   * neighbouring entries far apart in colour on average (a smooth LUT steps a few levels from one
   * entry to the next, a label LUT about a hundred).
   */
  @Override
  public boolean labelChannel(int c) {
    byte[][] t = lutBytes(c);
    if (t == null || imp.getBitDepth() == 32) {
      return false;
    }
    if ((t[0][0] | t[1][0] | t[2][0]) != 0) {
      return false;
    }
    long steps = 0;
    for (int k = 1; k < 255; k++) {
      for (int j = 0; j < 3; j++) {
        steps += Math.abs((t[j][k + 1] & 0xff) - (t[j][k] & 0xff));
      }
    }
    return steps / 254.0 > LABEL_LUT_STEP;
  }

  /**
   * The mean colour step (summed over r, g, b) between LUT entries above which it is a label LUT.
   */
  static final double LABEL_LUT_STEP = 60;

  /** The channel LUT's 256 entries per component, or null where there is none (RGB images). */
  private byte[][] lutBytes(int c) {
    if (rgb) {
      return null;
    }
    LUT lut = lut(c);
    if (lut == null || lut.getMapSize() != 256) {
      return null;
    }
    byte[][] t = new byte[3][256];
    lut.getReds(t[0]);
    lut.getGreens(t[1]);
    lut.getBlues(t[2]);
    return t;
  }

  /**
   * The channel's display range in its values (through the calibration function), or null where it
   * is ImageJ's default (see the class comment), so that the loader chooses the first look.
   */
  @Override
  public double[] displayRange(int c) {
    if (rgb) {
      return null;
    }
    LUT lut = lut(c);
    double[] raw = null;
    if (imp instanceof CompositeImage && lut != null) {
      raw = new double[] {lut.min, lut.max};
    } else if (channelsIn == 1) {
      raw = new double[] {imp.getDisplayRangeMin(), imp.getDisplayRangeMax()};
    }
    if (raw == null || isDefaultRange(c, raw)) {
      return null;
    }
    if (cTable == null) {
      return raw;
    }
    double a = calibrated(raw[0]);
    double b = calibrated(raw[1]);
    return new double[] {Math.min(a, b), Math.max(a, b)};
  }

  private double calibrated(double raw) {
    int i = (int) Math.max(0, Math.min(cTable.length - 1, Math.round(raw)));
    return cTable[i];
  }

  /**
   * Whether a display range (in stored pixel values) is what ImageJ sets by itself: the type's full
   * range, or for 16- and 32-bit the min…max of the slice shown when the image was displayed.
   */
  private boolean isDefaultRange(int c, double[] range) {
    int bits = imp.getBitDepth();
    double top = bits == 16 ? 65535 : 255;
    if (bits != 32 && range[0] <= 0 && range[1] >= top) {
      return true;
    }
    if (bits != 16 && bits != 32) {
      return false;
    }
    int ijChannel = c + 1;
    int z = Math.max(1, Math.min(imp.getNSlices(), imp.getSlice()));
    int t = Math.max(1, Math.min(imp.getNFrames(), imp.getFrame()));
    ImageProcessor ip = stack.getProcessor(imp.getStackIndex(ijChannel, z, t));
    double min = Double.POSITIVE_INFINITY;
    double max = Double.NEGATIVE_INFINITY;
    Object px = ip.getPixels();
    if (px instanceof short[] s) {
      for (short v : s) {
        int u = v & 0xffff;
        min = Math.min(min, u);
        max = Math.max(max, u);
      }
    } else if (px instanceof float[] f) {
      for (float v : f) {
        if (!Float.isNaN(v)) {
          min = Math.min(min, v);
          max = Math.max(max, v);
        }
      }
    }
    double tol = bits == 32 ? 1e-6 * Math.max(1, Math.abs(max - min)) : 0.5;
    return Math.abs(range[0] - min) <= tol && Math.abs(range[1] - max) <= tol;
  }

  private LUT lut(int c) {
    if (imp instanceof CompositeImage ci) {
      return ci.getChannelLut(c + 1);
    }
    if (channelsIn == 1) {
      return imp.getProcessor().getLut();
    }
    return null;
  }
}
