package org.leversc.fiji;

import java.io.IOException;
import java.io.InputStream;
import java.util.Properties;

/** The product's name and version, as built. */
public final class Version {

  public static final String NAME = "Leversc Viewer for Fiji";

  private Version() {}

  /** The Maven project version written at build time, or "unknown". */
  public static String version() {
    try (InputStream in = Version.class.getResourceAsStream("version.properties")) {
      if (in == null) {
        return "unknown";
      }
      Properties p = new Properties();
      p.load(in);
      return p.getProperty("version", "unknown");
    } catch (IOException e) {
      return "unknown";
    }
  }
}
