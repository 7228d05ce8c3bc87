package org.leversc.fiji.http;

import java.net.Inet6Address;
import java.net.InetAddress;
import java.net.URI;
import java.net.URISyntaxException;
import java.net.UnknownHostException;
import java.util.Arrays;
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
   * services live there), multicast, wildcard and "this network" (0.0.0.0/8) addresses never; where
   * {@code publicOnly}, no address that is not public (loopback, private, shared address space
   * 100.64.0.0/10, unique local and the other special-purpose blocks). An IPv6 address carrying an
   * IPv4 one (IPv4-compatible, IPv4-mapped, NAT64 64:ff9b::/96, 6to4 2002::/16) is judged by the
   * IPv4 address it carries.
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
    InetAddress carried = carriedIpv4(a);
    if (carried != null) {
      String why = addressRefusal(carried, publicOnly);
      return why == null ? null : "an address carrying " + carried.getHostAddress() + ", " + why;
    }
    byte[] b = a.getAddress();
    if (a.isLinkLocalAddress()
        || a.isMulticastAddress()
        || a.isAnyLocalAddress()
        || (b.length == 4 && b[0] == 0)) {
      return "a link-local, multicast or wildcard address, which is never fetched";
    }
    if (publicOnly && (a.isLoopbackAddress() || a.isSiteLocalAddress() || special(b))) {
      return "a loopback, private or other non-public address: list its host in --open-urls to"
          + " allow it";
    }
    return null;
  }

  /**
   * Whether an address lies in a block that is not publicly routed and that the {@link InetAddress}
   * tests miss: shared address space (carrier-grade NAT, where some cloud metadata services live),
   * IETF protocol assignments, benchmarking, reserved and broadcast (IPv4); unique local and
   * local-use NAT64 (IPv6).
   */
  private static boolean special(byte[] b) {
    int b0 = b[0] & 0xFF;
    int b1 = b[1] & 0xFF;
    if (b.length == 4) {
      return (b0 == 100 && (b1 & 0xC0) == 64) // 100.64.0.0/10
          || (b0 == 192 && b1 == 0 && b[2] == 0) // 192.0.0.0/24
          || (b0 == 198 && (b1 & 0xFE) == 18) // 198.18.0.0/15
          || b0 >= 240; // 240.0.0.0/4, 255.255.255.255 included
    }
    return (b0 & 0xFE) == 0xFC // fc00::/7
        || (b0 == 0
            && b1 == 0x64
            && (b[2] & 0xFF) == 0xFF
            && (b[3] & 0xFF) == 0x9B
            && b[4] == 0
            && b[5] == 1); // 64:ff9b:1::/48
  }

  /**
   * The IPv4 address an IPv6 address carries, where it carries one that a connection to it may
   * reach: IPv4-compatible ::a.b.c.d (but :: and ::1), IPv4-mapped ::ffff:a.b.c.d, NAT64
   * 64:ff9b::a.b.c.d, 6to4 2002:aabb:ccdd::/48; null otherwise.
   */
  static InetAddress carriedIpv4(InetAddress a) {
    if (!(a instanceof Inet6Address)) {
      return null;
    }
    byte[] b = a.getAddress();
    int from = -1;
    if (zero(b, 0, 10)
        && (((b[10] & 0xFF) == 0xFF && (b[11] & 0xFF) == 0xFF)
            || (b[10] == 0 && b[11] == 0 && !(zero(b, 12, 15) && (b[15] & 0xFE) == 0)))) {
      from = 12; // compatible (not :: or ::1) or mapped
    } else if (b[0] == 0
        && b[1] == 0x64
        && (b[2] & 0xFF) == 0xFF
        && (b[3] & 0xFF) == 0x9B
        && zero(b, 4, 12)) {
      from = 12; // NAT64, the well-known prefix
    } else if (b[0] == 0x20 && b[1] == 0x02) {
      from = 2; // 6to4
    }
    if (from < 0) {
      return null;
    }
    try {
      return InetAddress.getByAddress(Arrays.copyOfRange(b, from, from + 4));
    } catch (UnknownHostException e) {
      throw new AssertionError(e); // four bytes are always an address
    }
  }

  /** Whether bytes [from, to) of {@code b} are all zero. */
  private static boolean zero(byte[] b, int from, int to) {
    for (int i = from; i < to; i++) {
      if (b[i] != 0) {
        return false;
      }
    }
    return true;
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
