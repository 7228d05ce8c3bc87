package org.leversc.fiji.volume.zarr;

import com.fasterxml.jackson.core.JsonLocation;
import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;

/**
 * Metadata files ({@code .zarray}, {@code .zattrs}, {@code zarr.json}) read as JSON, never more
 * than {@link ZarrLimits#maxMetadataBytes()} of them. A file that does not parse is named with
 * where it fails, never with what it holds (it may be something no caller should see).
 */
final class ZarrJson {

  static final ObjectMapper JSON = new ObjectMapper();

  private ZarrJson() {}

  /** The JSON under a key, or null where the store holds nothing there. */
  static JsonNode read(ZarrStore store, String key) throws IOException {
    byte[] bytes = store.get(key, store.limits().maxMetadataBytes());
    if (bytes == null) {
      return null;
    }
    try {
      return JSON.readTree(bytes);
    } catch (JsonProcessingException e) {
      JsonLocation at = e.getLocation();
      throw new IOException(
          "cannot parse "
              + store.describe(key)
              + ": not valid JSON"
              + (at == null
                  ? ""
                  : " (line " + at.getLineNr() + ", column " + at.getColumnNr() + ")"),
          e);
    }
  }
}
