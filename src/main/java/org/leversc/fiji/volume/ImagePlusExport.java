package org.leversc.fiji.volume;

import ij.CompositeImage;
import ij.IJ;
import ij.ImagePlus;
import ij.ImageStack;
import ij.measure.Calibration;
import ij.process.ByteProcessor;
import ij.process.LUT;
import java.awt.Color;

/** Volumes as ImageJ images: 8-bit hyperstacks with the channels' colours as LUTs. */
public final class ImagePlusExport {

  private ImagePlusExport() {}

  /** An 8-bit (C, Z, T) hyperstack of a source's values, normalized as the loader does. */
  public static ImagePlus toImagePlus(VoxelSource source, String title) {
    Volume v =
        VolumeLoader.load(
            source, LoadOptions.DEFAULT.withBitDepth(8).withLimits(65535, Long.MAX_VALUE));
    int nx = v.sizeX();
    int ny = v.sizeY();
    ImageStack stack = new ImageStack(nx, ny);
    for (int t = 0; t < v.frames(); t++) {
      for (int z = 0; z < v.sizeZ(); z++) {
        for (int c = 0; c < v.channels(); c++) {
          byte[] plane = new byte[nx * ny];
          v.copyChannel(t, c, z * nx * ny, plane);
          stack.addSlice(v.channelInfo().get(c).name(), new ByteProcessor(nx, ny, plane));
        }
      }
    }
    ImagePlus imp = IJ.createHyperStack(title, nx, ny, v.channels(), v.sizeZ(), v.frames(), 8);
    imp.setStack(stack, v.channels(), v.sizeZ(), v.frames());
    Calibration cal = imp.getCalibration();
    double[] s = v.geometry().voxelSize();
    cal.pixelWidth = s[0];
    cal.pixelHeight = s[1];
    cal.pixelDepth = s[2];
    cal.setUnit("micron");
    if (v.channels() == 1) {
      ChannelInfo ci = v.channelInfo().get(0);
      imp.setDisplayRange(ci.dark() * 255, ci.bright() * 255);
      return imp;
    }
    CompositeImage ci = new CompositeImage(imp, IJ.COMPOSITE);
    for (int c = 0; c < v.channels(); c++) {
      ChannelInfo info = v.channelInfo().get(c);
      double[] rgb = info.color();
      LUT lut = LUT.createLutFromColor(new Color((float) rgb[0], (float) rgb[1], (float) rgb[2]));
      lut.min = info.dark() * 255;
      lut.max = info.bright() * 255;
      ci.setChannelLut(lut, c + 1);
    }
    return ci;
  }
}
