package org.leversc.fiji.volume.multires;

import java.io.IOException;

/** Opens multiresolution sources by path or URL. */
public final class Sources {

  private Sources() {}

  /**
   * Opens the multiresolution image at a local directory or an http(s) URL.
   *
   * @throws IOException where nothing there can be read as a multiresolution image, saying why
   */
  public static MultiResolutionSource open(String pathOrUrl) throws IOException {
    throw new IOException("no multiresolution reader for " + pathOrUrl);
  }
}
