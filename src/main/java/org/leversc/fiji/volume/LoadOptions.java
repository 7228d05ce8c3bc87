package org.leversc.fiji.volume;

/**
 * How the loader stores a volume.
 *
 * @param bitDepth {@link #AUTO} (the default: 8 bits for 8-bit sources, 16 for wider ones unless
 *     only 8 fit the budget at the same resolution, SPEC §2), or 8 or 16 bits for every source
 * @param maxTextureSize largest stored side, e.g. the GL's {@code GL_MAX_3D_TEXTURE_SIZE}
 * @param maxBytes most bytes one time point of all channels may take
 */
public record LoadOptions(int bitDepth, int maxTextureSize, long maxBytes) {

  /**
   * Java arrays are indexed by int; one group of channels ({@link Volume#GROUP} interleaved) must
   * fit one array.
   */
  public static final long MAX_ARRAY_ELEMENTS = Integer.MAX_VALUE - 64;

  /** Bits chosen per source (SPEC §2). */
  public static final int AUTO = 0;

  /**
   * Bits chosen per source, no GL limit known yet (2048, the minimum most desktop GPUs exceed), 2
   * GiB.
   */
  public static final LoadOptions DEFAULT = new LoadOptions(AUTO, 2048, 2L << 30);

  public LoadOptions {
    if (bitDepth != AUTO && bitDepth != 8 && bitDepth != 16) {
      throw new IllegalArgumentException("bitDepth must be 0 (auto), 8 or 16, got " + bitDepth);
    }
    if (maxTextureSize < 1) {
      throw new IllegalArgumentException("maxTextureSize must be ≥ 1");
    }
    if (maxBytes < 1) {
      throw new IllegalArgumentException("maxBytes must be ≥ 1");
    }
  }

  public LoadOptions withBitDepth(int bits) {
    return new LoadOptions(bits, maxTextureSize, maxBytes);
  }

  public LoadOptions withLimits(int textureSize, long bytes) {
    return new LoadOptions(bitDepth, textureSize, bytes);
  }
}
