package org.leversc.fiji.volume.zarr;

import java.io.IOException;
import org.leversc.fiji.volume.multires.MultiResolutionSource;

/**
 * Opens multiresolution sources by path or URL. It lives with the readers, so that the
 * multiresolution core ({@code volume.multires}) does not depend on any one format.
 */
public final class Sources {

  private Sources() {}

  /**
   * Opens the multiresolution image at a local directory or an http(s) URL: an OME-Zarr image
   * (OME-NGFF 0.4 on Zarr v2, 0.5 on Zarr v3) or a plain Zarr array ({@link OmeZarrSource}).
   *
   * @throws IOException where nothing there can be read as a multiresolution image, saying why
   */
  public static MultiResolutionSource open(String pathOrUrl) throws IOException {
    if (pathOrUrl == null || pathOrUrl.isBlank()) {
      throw new IOException("no path or URL given");
    }
    return OmeZarrSource.open(pathOrUrl.strip());
  }
}
