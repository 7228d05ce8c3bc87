package org.leversc.fiji.volume.multires;

/**
 * The byte budgets of a figure's brick caches (SPEC §2a): bricks held on the GPU and in RAM, and
 * bricks uploaded to the GPU for one frame.
 *
 * @param gpuBytes bytes of brick data the GPU brick pool may hold, > 0
 * @param ramBytes bytes of decoded bricks the RAM cache may hold, > 0
 * @param uploadBytes bytes of bricks one frame may upload to the GPU, > 0 (the rest follow in the
 *     next frames; at least one brick a frame goes up whatever this says)
 */
public record CacheBudgets(long gpuBytes, long ramBytes, long uploadBytes) {

  /** GPU budget where the driver reports no video memory. */
  public static final long DEFAULT_GPU_BYTES = 1L << 30;

  /** Bytes of bricks one frame uploads at most, by default. */
  public static final long DEFAULT_UPLOAD_BYTES = 64L << 20;

  public CacheBudgets {
    if (gpuBytes <= 0 || ramBytes <= 0 || uploadBytes <= 0) {
      throw new IllegalArgumentException(
          "cache budgets must be > 0 bytes, got gpu "
              + gpuBytes
              + ", ram "
              + ramBytes
              + ", upload "
              + uploadBytes);
    }
  }

  /** GPU and RAM budgets with the default per-frame upload. */
  public CacheBudgets(long gpuBytes, long ramBytes) {
    this(gpuBytes, ramBytes, DEFAULT_UPLOAD_BYTES);
  }

  /** The defaults: 1 GiB on the GPU, a quarter of the JVM's maximum heap in RAM. */
  public static CacheBudgets defaults() {
    return new CacheBudgets(DEFAULT_GPU_BYTES, Runtime.getRuntime().maxMemory() / 4);
  }

  /**
   * Parses a size as the command line gives it: a number of bytes with an optional suffix k, m, g
   * or t (powers of 1024, either case), e.g. {@code 256m}.
   *
   * @throws IllegalArgumentException naming the text where it is not a positive size
   */
  public static long parseBytes(String text) {
    String t = text.trim().toLowerCase(java.util.Locale.ROOT);
    long unit = 1;
    if (!t.isEmpty()) {
      switch (t.charAt(t.length() - 1)) {
        case 'k' -> unit = 1L << 10;
        case 'm' -> unit = 1L << 20;
        case 'g' -> unit = 1L << 30;
        case 't' -> unit = 1L << 40;
        default -> unit = 1;
      }
    }
    String digits = unit == 1 ? t : t.substring(0, t.length() - 1);
    try {
      long n = Long.parseLong(digits);
      if (n <= 0 || n > Long.MAX_VALUE / unit) {
        throw new NumberFormatException();
      }
      return n * unit;
    } catch (NumberFormatException e) {
      throw new IllegalArgumentException(
          "not a size in bytes (a positive number, optionally followed by k, m, g or t): " + text);
    }
  }

  public CacheBudgets withGpuBytes(long b) {
    return new CacheBudgets(b, ramBytes, uploadBytes);
  }

  public CacheBudgets withRamBytes(long b) {
    return new CacheBudgets(gpuBytes, b, uploadBytes);
  }
}
