package org.leversc.fiji.volume.zarr;

import java.time.Duration;

/**
 * How much a store may make the reader allocate or wait, whatever its metadata says: every read is
 * bounded before anything is allocated, and a bound is met by an {@link java.io.IOException} naming
 * it, never by running out of memory.
 *
 * @param maxMetadataBytes the largest metadata file ({@code .zarray}, {@code .zattrs}, {@code
 *     zarr.json}) read
 * @param maxChunkBytes the largest decoded chunk (or shard index) an array may declare; a stored
 *     chunk may be a little larger (compression overhead), see {@link #maxStoredBytes(long)}
 * @param connectTimeout how long an http(s) connection may take to open
 * @param readTimeout how long one http(s) request may take, body included
 */
public record ZarrLimits(
    long maxMetadataBytes, long maxChunkBytes, Duration connectTimeout, Duration readTimeout) {

  /**
   * The limits every store has unless told otherwise: metadata files up to 16 MiB, chunks up to 256
   * MiB decoded (the system property {@code leversc.zarr.maxChunkBytes} changes it), connections in
   * 10 s, requests in 60 s.
   */
  public static final ZarrLimits DEFAULT =
      new ZarrLimits(
          16L << 20,
          Long.getLong("leversc.zarr.maxChunkBytes", 256L << 20),
          Duration.ofSeconds(10),
          Duration.ofSeconds(60));

  public ZarrLimits {
    if (maxMetadataBytes < 1 || maxChunkBytes < 1) {
      throw new IllegalArgumentException("limits must be ≥ 1 byte");
    }
    if (connectTimeout.isNegative()
        || connectTimeout.isZero()
        || readTimeout.isNegative()
        || readTimeout.isZero()) {
      throw new IllegalArgumentException("timeouts must be > 0");
    }
  }

  /** These limits with another largest decoded chunk. */
  public ZarrLimits withMaxChunkBytes(long bytes) {
    return new ZarrLimits(maxMetadataBytes, bytes, connectTimeout, readTimeout);
  }

  /** These limits with other timeouts. */
  public ZarrLimits withTimeouts(Duration connect, Duration read) {
    return new ZarrLimits(maxMetadataBytes, maxChunkBytes, connect, read);
  }

  /** These limits with another largest metadata file. */
  public ZarrLimits withMaxMetadataBytes(long bytes) {
    return new ZarrLimits(bytes, maxChunkBytes, connectTimeout, readTimeout);
  }

  /**
   * The most stored bytes a chunk that decodes to {@code decodedBytes} may take: the decoded size
   * plus what any of the codecs may add to data that does not compress (well under 1/8 and 64 KiB).
   */
  public static long maxStoredBytes(long decodedBytes) {
    return decodedBytes + decodedBytes / 8 + 65536;
  }
}
