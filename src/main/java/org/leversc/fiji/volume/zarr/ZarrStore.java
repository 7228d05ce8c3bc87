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

  /** Where a key lives, for messages: a file path or a URL. */
  String describe(String key);

  /** Releases connections; does nothing by default. */
  @Override
  default void close() {}
}
