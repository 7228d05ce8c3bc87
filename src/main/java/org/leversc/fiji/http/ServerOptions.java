package org.leversc.fiji.http;

/**
 * Limits and access control of a figure's server (SPEC §6; the defaults are in docs/SPEC-NOTES.md).
 *
 * @param maxUploadBytes largest {@code /loadfig} body; larger ones are refused (413) before they
 *     are read
 * @param maxJsonBytes largest parameter body, sized or chunked; larger ones are refused (413)
 *     without reading past the limit
 * @param token where not null, every request must carry {@code Authorization: Bearer token}
 * @param maxConcurrentBodies request bodies read at once; a request with a body beyond that is
 *     refused (503) at once, so slow senders cannot take every server thread
 * @param bodyIdleTimeoutMillis how long a request may leave the server waiting for its next byte
 *     (408 after that)
 * @param minBodyBytesPerSecond a body must arrive at least this fast on average (408 otherwise), so
 *     a trickle cannot hold a thread for long either
 * @param openPolicy what {@code POST /open} may open ({@link OpenPolicy#NONE}: nothing)
 */
public record ServerOptions(
    long maxUploadBytes,
    long maxJsonBytes,
    String token,
    int maxConcurrentBodies,
    long bodyIdleTimeoutMillis,
    long minBodyBytesPerSecond,
    OpenPolicy openPolicy) {

  public ServerOptions {
    java.util.Objects.requireNonNull(openPolicy, "openPolicy");
  }

  /** Limits that open nothing by path or URL. */
  public ServerOptions(
      long maxUploadBytes,
      long maxJsonBytes,
      String token,
      int maxConcurrentBodies,
      long bodyIdleTimeoutMillis,
      long minBodyBytesPerSecond) {
    this(
        maxUploadBytes,
        maxJsonBytes,
        token,
        maxConcurrentBodies,
        bodyIdleTimeoutMillis,
        minBodyBytesPerSecond,
        OpenPolicy.NONE);
  }

  /** Environment variable holding the access token (SPEC §6). */
  public static final String TOKEN_VARIABLE = "LEVERSC_TOKEN";

  /** Limits without a token. */
  public ServerOptions(long maxUploadBytes, long maxJsonBytes, String token) {
    this(maxUploadBytes, maxJsonBytes, token, 16, 10_000, 16 << 10);
  }

  /**
   * 2 GiB uploads, 1 MiB parameter bodies, 16 bodies read at once, 10 s without a byte or a body
   * slower than 16 KiB/s refused, and the token from the environment, if set.
   */
  public static ServerOptions fromEnvironment() {
    String token = System.getenv(TOKEN_VARIABLE);
    return new ServerOptions(2L << 30, 1 << 20, token == null || token.isEmpty() ? null : token);
  }

  public ServerOptions withMaxUploadBytes(long bytes) {
    return new ServerOptions(
        bytes,
        maxJsonBytes,
        token,
        maxConcurrentBodies,
        bodyIdleTimeoutMillis,
        minBodyBytesPerSecond,
        openPolicy);
  }

  public ServerOptions withToken(String t) {
    return new ServerOptions(
        maxUploadBytes,
        maxJsonBytes,
        t,
        maxConcurrentBodies,
        bodyIdleTimeoutMillis,
        minBodyBytesPerSecond,
        openPolicy);
  }

  /** The same limits with another bound on bodies read at once, idle time and rate. */
  public ServerOptions withBodyLimits(int concurrent, long idleMillis, long minBytesPerSecond) {
    return new ServerOptions(
        maxUploadBytes, maxJsonBytes, token, concurrent, idleMillis, minBytesPerSecond, openPolicy);
  }

  /** The same limits with another policy for {@code POST /open}. */
  public ServerOptions withOpenPolicy(OpenPolicy p) {
    return new ServerOptions(
        maxUploadBytes,
        maxJsonBytes,
        token,
        maxConcurrentBodies,
        bodyIdleTimeoutMillis,
        minBodyBytesPerSecond,
        p);
  }
}
