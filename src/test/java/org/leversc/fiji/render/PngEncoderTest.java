package org.leversc.fiji.render;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.io.ByteArrayInputStream;
import java.util.Random;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Test;

class PngEncoderTest {

  private static Frame decode(byte[] png) throws Exception {
    BufferedImage img = ImageIO.read(new ByteArrayInputStream(png));
    int[] px = img.getRGB(0, 0, img.getWidth(), img.getHeight(), null, 0, img.getWidth());
    for (int i = 0; i < px.length; i++) {
      px[i] &= 0xffffff;
    }
    return new Frame(img.getWidth(), img.getHeight(), px);
  }

  @Test
  void everyPixelDecodesBackExactlyAtAnySize() throws Exception {
    Random r = new Random(4);
    for (int[] size : new int[][] {{1, 1}, {3, 7}, {256, 1}, {1, 200}, {513, 300}}) {
      int[] px = new int[size[0] * size[1]];
      for (int i = 0; i < px.length; i++) {
        // Noise, flat runs and gradients: every filter residue from 0 to 255 occurs.
        px[i] =
            switch (i % 4) {
              case 0 -> r.nextInt(1 << 24);
              case 1 -> 0x102030;
              case 2 -> i * 77 & 0xffffff;
              default -> 0xffffff;
            };
      }
      Frame f = new Frame(size[0], size[1], px);
      // Bands are compressed apart and joined: any split must decode to the same pixels.
      for (int bands = 1; bands <= Math.min(5, size[1]); bands++) {
        Frame back = decode(PngEncoder.encode(f, bands));
        assertEquals(f.width(), back.width());
        assertEquals(f.height(), back.height());
        assertArrayEquals(f.rgb(), back.rgb(), size[0] + "×" + size[1] + ", " + bands + " bands");
      }
      assertArrayEquals(f.rgb(), decode(PngEncoder.encode(f)).rgb());
    }
  }

  @Test
  void adlerChecksumsOfPiecesCombineIntoTheWholesOne() {
    Random r = new Random(9);
    for (int round = 0; round < 50; round++) {
      byte[] a = new byte[r.nextInt(100_000)];
      byte[] b = new byte[r.nextInt(100_000)];
      r.nextBytes(a);
      if (round % 2 == 0) {
        java.util.Arrays.fill(b, (byte) 0xff); // large sums, so the modulus matters
      } else {
        r.nextBytes(b);
      }
      java.util.zip.Adler32 whole = new java.util.zip.Adler32();
      whole.update(a);
      whole.update(b);
      java.util.zip.Adler32 pa = new java.util.zip.Adler32();
      pa.update(a);
      java.util.zip.Adler32 pb = new java.util.zip.Adler32();
      pb.update(b);
      assertEquals(
          whole.getValue(), PngEncoder.adlerConcat(pa.getValue(), pb.getValue(), b.length));
    }
  }

  @Test
  void aRenderedFrameIsSmallerThanItsRawPixels() {
    int w = 300;
    int h = 200;
    int[] px = new int[w * h];
    for (int y = 0; y < h; y++) {
      for (int x = 0; x < w; x++) {
        double d = Math.hypot(x - 150, y - 100);
        px[x + w * y] = d < 80 ? (int) (255 * (1 - d / 80)) << 8 : 0x000000;
      }
    }
    byte[] png = PngEncoder.encode(new Frame(w, h, px));
    assertEquals((byte) 0x89, png[0]);
    assertTrue(png.length < w * h * 3 / 10, png.length + " bytes");
  }
}
