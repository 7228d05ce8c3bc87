package org.leversc.fiji.http;

import java.net.URI;
import java.net.URISyntaxException;
import java.nio.charset.StandardCharsets;
import java.security.MessageDigest;
import java.util.Locale;
import java.util.Set;

/**
 * The access rules of SPEC §6 as pure functions of header values: Host and Origin are parsed as URL
 * authorities (never matched as text, so {@code localhost:80@evil.com} is evil.com), fetch metadata
 * from other sites is refused, and the bearer token is compared in constant time.
 */
final class LoopbackAccess {

  /** The hosts a request may be addressed to, and an Origin may name. */
  static final Set<String> LOOPBACK_HOSTS = Set.of("localhost", "127.0.0.1", "[::1]");

  private LoopbackAccess() {}

  /** Whether a Host header value is a loopback host with at most a port: host[:port]. */
  static boolean isLoopbackHost(String hostHeader) {
    if (hostHeader == null) {
      return false;
    }
    return isLoopbackAuthority(parse("http://" + hostHeader.trim()));
  }

  /**
   * Whether an Origin header value is a loopback origin: {@code http} or {@code https}, a loopback
   * host, at most a port, and nothing else (no user info, path, query or fragment).
   */
  static boolean isLoopbackOrigin(String origin) {
    URI u = parse(origin.trim());
    if (u == null || u.getScheme() == null) {
      return false;
    }
    String scheme = u.getScheme().toLowerCase(Locale.ROOT);
    return (scheme.equals("http") || scheme.equals("https")) && isLoopbackAuthority(u);
  }

  /**
   * Whether fetch metadata says another site made the browser send the request. Browsers send
   * {@code Sec-Fetch-Site} with every request, {@code <img>} loads included, which carry no Origin;
   * {@code same-origin} and {@code none} (typed in the address bar) pass.
   */
  static boolean isFromAnotherSite(String secFetchSite) {
    if (secFetchSite == null) {
      return false;
    }
    String s = secFetchSite.trim().toLowerCase(Locale.ROOT);
    return s.equals("cross-site") || s.equals("same-site");
  }

  /**
   * Whether an Authorization header carries the token: scheme {@code Bearer} in any case (RFC 7235:
   * schemes are case-insensitive), whitespace, then exactly the token.
   */
  static boolean carriesToken(String authorization, String token) {
    if (authorization == null) {
      return false;
    }
    String a = authorization.trim();
    int space = a.indexOf(' ');
    if (space < 0 || !a.substring(0, space).equalsIgnoreCase("Bearer")) {
      return false;
    }
    return MessageDigest.isEqual(
        a.substring(space + 1).trim().getBytes(StandardCharsets.UTF_8),
        token.getBytes(StandardCharsets.UTF_8));
  }

  private static URI parse(String s) {
    try {
      return new URI(s);
    } catch (URISyntaxException e) {
      return null;
    }
  }

  private static boolean isLoopbackAuthority(URI u) {
    if (u == null
        || u.getHost() == null // a registry-based authority, e.g. [::1]evil.com
        || u.getRawUserInfo() != null
        || u.getRawQuery() != null
        || u.getRawFragment() != null
        || !(u.getRawPath() == null || u.getRawPath().isEmpty())
        || u.getPort() > 65535) {
      return false;
    }
    return LOOPBACK_HOSTS.contains(u.getHost().toLowerCase(Locale.ROOT));
  }
}
