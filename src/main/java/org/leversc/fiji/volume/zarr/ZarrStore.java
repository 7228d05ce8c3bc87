package org.leversc.fiji.volume.zarr;

import java.io.IOException;

/**
 * A key–value view of a Zarr hierarchy: keys are '/'-separated paths relative to the root ({@code
 * "0/.zarray"}, {@code "0/1.0.3"}). Implementations are thread-safe.
 */
public interface ZarrStore extends AutoCloseable {

  /**
   * The bytes stored under a key, or null where the store holds nothing there (a missing chunk).
   *
   * @throws IOException where the key exists but cannot be read, naming where
   */
  byte[] get(String key) throws IOException;

  /**
   * The bytes stored under a key, or null where the store holds nothing there, refused where they
   * are more than {@code maxBytes}. The stores of this package refuse before reading more than
   * that; this default reads the whole value first.
   *
   * @throws IOException where the value is larger, or cannot be read
   */
  default byte[] get(String key, long maxBytes) throws IOException {
    byte[] all = get(key);
    if (all != null && all.length > maxBytes) {
      throw tooLarge(describe(key), maxBytes);
    }
    return all;
  }

  /**
   * {@code length} bytes from {@code offset} of the value under a key (a part of a Zarr v3 shard),
   * or null where the store holds nothing there. This default reads the whole value.
   *
   * @throws IOException where the value is shorter or cannot be read
   */
  default byte[] getRange(String key, long offset, int length) throws IOException {
    byte[] all = get(key);
    if (all == null) {
      return null;
    }
    if (offset < 0 || offset + length > all.length) {
      throw new IOException(
          describe(key) + " holds " + all.length + " bytes, not " + offset + " + " + length);
    }
    return java.util.Arrays.copyOfRange(all, (int) offset, (int) offset + length);
  }

  /**
   * The last {@code length} bytes of the value under a key (a shard's index), or null where the
   * store holds nothing there. This default reads the whole value.
   *
   * @throws IOException where the value is shorter or cannot be read
   */
  default byte[] getSuffix(String key, int length) throws IOException {
    byte[] all = get(key);
    if (all == null) {
      return null;
    }
    if (length > all.length) {
      throw new IOException(describe(key) + " holds " + all.length + " bytes, not " + length);
    }
    return java.util.Arrays.copyOfRange(all, all.length - length, all.length);
  }

  /** Where a key lives, for messages: a file path or a URL. */
  String describe(String key);

  /** What this store's readers may allocate and wait for; {@link ZarrLimits#DEFAULT} by default. */
  default ZarrLimits limits() {
    return ZarrLimits.DEFAULT;
  }

  /**
   * Ends the open of this store (see {@link
   * org.leversc.fiji.volume.multires.MultiResolutionSource#finishOpen()}): throws where what it
   * fetched refuses it (an http store past its {@link FetchBudget}), else releases the open's
   * bounds. Does nothing by default.
   */
  default void finishOpen() throws IOException {}

  /**
   * Checks that {@code bytes} the open commits to read once it is finished fit its bounds (an http
   * store's {@link FetchBudget#reserve}). Does nothing by default.
   *
   * @param what what reads them, for the message
   */
  default void reserveOpen(long bytes, String what) throws IOException {}

  /** Releases connections; does nothing by default. */
  @Override
  default void close() {}

  /** The error for a value larger than a reader takes. */
  static IOException tooLarge(String where, long maxBytes) {
    return new IOException(where + " holds more than the " + maxBytes + " bytes it may take");
  }
}
