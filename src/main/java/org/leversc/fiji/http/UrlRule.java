package org.leversc.fiji.http;

import java.net.Inet6Address;
import java.net.InetAddress;
import java.net.URI;
import java.net.URISyntaxException;
import java.net.UnknownHostException;
import java.util.Locale;

/**
 * One entry of {@code --open-urls}: a host ({@code example.org}, {@code 127.0.0.1:8000}: both
 * schemes, any path) or a URL prefix ({@code https://example.org/data/}: that scheme, host and
 * port, paths at or below that path, segment by segment, so {@code /data} does not allow {@code
 * /database}).
 */
final class UrlRule {

  /**
   * A URL as it is matched: scheme and host lower case, the port filled in, the path normalized.
   */
  record Target(String scheme, String host, int port, String path) {

    /** The target of an http(s) URL, or null where it is not one (or its path escapes with ..). */
    static Target of(URI u) {
      if (u.getScheme() == null || u.getHost() == null) {
        return null;
      }
      String scheme = u.getScheme().toLowerCase(Locale.ROOT);
      if (!scheme.equals("http") && !scheme.equals("https")) {
        return null;
      }
      String raw = u.getRawPath() == null || u.getRawPath().isEmpty() ? "/" : u.getRawPath();
      String lower = raw.toLowerCase(Locale.ROOT);
      // Encoded dots and slashes could be decoded into ".." by a server after the prefix check.
      if (lower.contains("%2e") || lower.contains("%2f") || lower.contains("%5c")) {
        return null;
      }
      String path = URI.create("http://h" + raw).normalize().getRawPath();
      if (path.startsWith("/..") || path.contains("/../")) {
        return null;
      }
      int port = u.getPort() >= 0 ? u.getPort() : scheme.equals("https") ? 443 : 80;
      return new Target(scheme, UrlRule.host(u.getHost()), port, path);
    }
  }

  private final String scheme; // null: either
  private final String host;
  private final int port; // −1: the scheme's default... or any, for a bare host
  private final String path; // "" for a bare host

  private UrlRule(String scheme, String host, int port, String path) {
    this.scheme = scheme;
    this.host = host;
    this.port = port;
    this.path = path;
  }

  private static String host(String h) {
    String out = h.toLowerCase(Locale.ROOT);
    if (out.startsWith("[") && out.endsWith("]")) {
      out = out.substring(1, out.length() - 1);
    }
    return out;
  }

  /**
   * Parses an entry.
   *
   * @throws IllegalArgumentException saying why it is neither a host nor an http(s) URL prefix
   */
  static UrlRule parse(String entry) {
    boolean url = entry.contains("://");
    URI u;
    try {
      u = new URI(url ? entry : "http://" + entry);
    } catch (URISyntaxException e) {
      throw new IllegalArgumentException("not a host or an http(s) URL prefix: " + entry);
    }
    if (u.getHost() == null || u.getRawQuery() != null || u.getRawFragment() != null) {
      throw new IllegalArgumentException("not a host or an http(s) URL prefix: " + entry);
    }
    if (!url) {
      if (u.getRawPath() != null && !u.getRawPath().isEmpty()) {
        throw new IllegalArgumentException(
            "a host has no path (give a URL prefix, http(s)://…, for that): " + entry);
      }
      return new UrlRule(null, host(u.getHost()), u.getPort(), "");
    }
    Target t = Target.of(u);
    if (t == null) {
      throw new IllegalArgumentException("not an http(s) URL prefix: " + entry);
    }
    return new UrlRule(t.scheme(), t.host(), t.port(), t.path());
  }

  boolean matches(Target t) {
    if (!t.host().equals(host)) {
      return false;
    }
    if (scheme == null) {
      return port < 0 || port == t.port();
    }
    if (!scheme.equals(t.scheme()) || port != t.port()) {
      return false;
    }
    if (path.endsWith("/")) {
      return t.path().startsWith(path) || t.path().equals(path.substring(0, path.length() - 1));
    }
    return t.path().equals(path) || t.path().startsWith(path + "/");
  }

  /**
   * Why a host's addresses may not be fetched, or null where they may: link-local (cloud metadata
   * services live there), multicast and wildcard addresses never; where {@code publicOnly},
   * loopback and private addresses neither.
   */
  static String addressRefusal(String host, boolean publicOnly) {
    InetAddress[] all;
    try {
      all = InetAddress.getAllByName(host);
    } catch (UnknownHostException e) {
      return null; // nothing to reach: the fetch fails and says so
    }
    for (InetAddress a : all) {
      String why = addressRefusal(a, publicOnly);
      if (why != null) {
        return "resolves to " + why;
      }
    }
    return null;
  }

  /**
   * Why an address may not be connected to, or null where it may (the same rules as {@link
   * #addressRefusal(String, boolean)}, for the one address a connection goes to).
   */
  static String addressRefusal(InetAddress a, boolean publicOnly) {
    if (a.isLinkLocalAddress() || a.isMulticastAddress() || a.isAnyLocalAddress()) {
      return "a link-local, multicast or wildcard address, which is never fetched";
    }
    if (publicOnly && (a.isLoopbackAddress() || a.isSiteLocalAddress() || uniqueLocal(a))) {
      return "a loopback or private address: list its host in --open-urls to allow it";
    }
    return null;
  }

  private static boolean uniqueLocal(InetAddress a) {
    return a instanceof Inet6Address && (a.getAddress()[0] & 0xFE) == 0xFC;
  }

  @Override
  public String toString() {
    if (scheme == null) {
      String h = host.contains(":") ? "[" + host + "]" : host;
      return port < 0 ? h : h + ":" + port;
    }
    String h = host.contains(":") ? "[" + host + "]" : host;
    return scheme + "://" + h + ":" + port + path;
  }
}
