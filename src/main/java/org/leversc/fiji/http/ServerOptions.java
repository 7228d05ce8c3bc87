package org.leversc.fiji.http;

/**
 * Limits and access control of a figure's server.
 *
 * @param maxUploadBytes largest {@code /loadfig} body; larger ones are refused (413) before they
 *     are read
 * @param maxJsonBytes largest parameter body
 * @param token where not null, every request must carry {@code Authorization: Bearer token}
 */
public record ServerOptions(long maxUploadBytes, long maxJsonBytes, String token) {

  /** Environment variable holding the access token (SPEC §6). */
  public static final String TOKEN_VARIABLE = "LEVERSC_TOKEN";

  /** 2 GiB uploads, 1 MiB parameter bodies, and the token from the environment, if set. */
  public static ServerOptions fromEnvironment() {
    String token = System.getenv(TOKEN_VARIABLE);
    return new ServerOptions(2L << 30, 1 << 20, token == null || token.isEmpty() ? null : token);
  }

  public ServerOptions withMaxUploadBytes(long bytes) {
    return new ServerOptions(bytes, maxJsonBytes, token);
  }

  public ServerOptions withToken(String t) {
    return new ServerOptions(maxUploadBytes, maxJsonBytes, t);
  }
}
