package org.leversc.fiji.volume.zarr;

import java.net.URI;
import java.nio.file.Path;

/**
 * What a store may reach and how much it may read: every file it opens is checked by its real path
 * (links resolved) just before it is opened, every URL it fetches (each redirect too) before it is
 * asked for. A refusal is an IOException that says only that the place is not one the reader may
 * read, the same whether or not anything is there.
 */
public interface ZarrAccess {

  /** Any file and any URL, with {@link ZarrLimits#DEFAULT} (Fiji's own dialog and scripts). */
  ZarrAccess ANY = unrestricted(ZarrLimits.DEFAULT);

  /** Any file and any URL, with the given limits. */
  static ZarrAccess unrestricted(ZarrLimits limits) {
    return new ZarrAccess() {
      @Override
      public ZarrLimits limits() {
        return limits;
      }

      @Override
      public boolean allowsFile(Path realPath) {
        return true;
      }

      @Override
      public boolean allowsUrl(URI url) {
        return true;
      }
    };
  }

  /** How much a store may read. */
  ZarrLimits limits();

  /** Whether a file may be read, by its real path (absolute, every link resolved). */
  boolean allowsFile(Path realPath);

  /** Whether a URL may be fetched (an absolute http or https URL). */
  boolean allowsUrl(URI url);
}
