package org.leversc.fiji.render;

import java.awt.image.BufferedImage;
import java.awt.image.DataBufferInt;
import java.awt.image.DirectColorModel;
import java.awt.image.Raster;
import java.awt.image.WritableRaster;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;

/**
 * A rendered frame: packed 0xRRGGBB pixels, row-major, top row first.
 *
 * @param width pixels per row
 * @param height rows
 * @param rgb width·height packed pixels
 */
public record Frame(int width, int height, int[] rgb) {

  public Frame {
    if (rgb.length != width * height) {
      throw new IllegalArgumentException("pixel count does not match " + width + "×" + height);
    }
  }

  /** A frame with its own copy of the pixels. */
  public Frame copy() {
    return new Frame(width, height, rgb.clone());
  }

  public int pixel(int x, int y) {
    return rgb[x + width * y];
  }

  /** Component 0 (red), 1 (green) or 2 (blue) of a pixel, 0…255. */
  public int component(int x, int y, int c) {
    return (pixel(x, y) >> (16 - 8 * c)) & 0xff;
  }

  /** The frame as an RGB image that shares its pixels (no copy): do not draw into it. */
  public BufferedImage toImage() {
    DirectColorModel cm = new DirectColorModel(24, 0xff0000, 0x00ff00, 0x0000ff);
    WritableRaster raster =
        Raster.createPackedRaster(
            new DataBufferInt(rgb, rgb.length), width, height, width, cm.getMasks(), null);
    return new BufferedImage(cm, raster, false, null);
  }

  /** The frame as a PNG file's bytes ({@link PngEncoder}). */
  public byte[] png() {
    return PngEncoder.encode(this);
  }

  public void writePng(Path file) throws IOException {
    Files.write(file, png());
  }

  /** How many pixels differ from the uniform colour of pixel (0, 0). */
  public int countDifferentFrom(int packed) {
    int n = 0;
    for (int p : rgb) {
      if (p != packed) {
        n++;
      }
    }
    return n;
  }

  /**
   * Per-component absolute differences to another frame of the same size.
   *
   * @return {mean, 99th percentile, max} in 8-bit levels
   */
  public double[] difference(Frame other) {
    if (other.width != width || other.height != height) {
      throw new IllegalArgumentException("frames differ in size");
    }
    int[] d = new int[rgb.length * 3];
    long sum = 0;
    for (int i = 0; i < rgb.length; i++) {
      for (int c = 0; c < 3; c++) {
        int shift = 16 - 8 * c;
        int v = Math.abs(((rgb[i] >> shift) & 0xff) - ((other.rgb[i] >> shift) & 0xff));
        d[i * 3 + c] = v;
        sum += v;
      }
    }
    Arrays.sort(d);
    double p99 = d[Math.min(d.length - 1, (int) Math.ceil(0.99 * d.length) - 1)];
    return new double[] {(double) sum / d.length, p99, d[d.length - 1]};
  }
}
