package org.leversc.fiji.volume.multires;

import java.io.IOException;
import org.leversc.fiji.volume.zarr.OmeZarrSource;

/** Opens multiresolution sources by path or URL. */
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
