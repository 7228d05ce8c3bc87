package org.leversc.fiji.volume.zarr;

import java.io.IOException;
import java.net.URI;
import java.nio.ByteBuffer;
import java.nio.charset.StandardCharsets;
import java.util.Arrays;
import java.util.Locale;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.TimeoutException;
import javax.net.ssl.SSLContext;
import org.eclipse.jetty.client.HttpClient;
import org.eclipse.jetty.client.api.Request;
import org.eclipse.jetty.client.api.Response;
import org.eclipse.jetty.client.api.Result;
import org.eclipse.jetty.client.http.HttpClientTransportOverHTTP;
import org.eclipse.jetty.http.HttpField;
import org.eclipse.jetty.http.HttpHeader;
import org.eclipse.jetty.http.HttpMethod;
import org.eclipse.jetty.io.ClientConnector;
import org.eclipse.jetty.util.ssl.SslContextFactory;
import org.eclipse.jetty.util.thread.QueuedThreadPool;
import org.eclipse.jetty.util.thread.ScheduledExecutorScheduler;

/**
 * A Zarr hierarchy served over http(s): a key is a URL below the base. 404 and 410 mean the store
 * holds nothing there (a missing chunk reads as the fill value); any other status but 200 is an
 * error naming the URL and the status.
 *
 * <p>Every request is bounded: the connection must open within the limits' connect timeout and the
 * whole answer, body included, arrive within the read timeout (a server that trickles bytes is cut
 * off); a body is refused as soon as it grows past the bytes the caller takes (declared or not), so
 * a server sending endless data costs no more than that (its headers at most {@link
 * #MAX_HEADER_BYTES}); all the requests of one open together take no more than the access's {@link
 * FetchBudget}. Redirects are followed by hand, at most {@link #MAX_REDIRECTS}, each checked
 * against the store's {@link ZarrAccess} before it is asked for, as the base URL was. Bodies are
 * taken as sent (no transparent decompression, which would let a small answer inflate past every
 * bound).
 *
 * <p>Connections go only where the access allows: a host is looked up once per connection and the
 * connection goes to exactly the addresses checked ({@link CheckedAddresses}), so a name cannot
 * answer one address to the check and another to the connection. https verifies the server's
 * certificate against the host name of the URL, which is also the name sent in SNI.
 */
public final class HttpStore implements ZarrStore {

  /** How many redirects one request may follow. */
  static final int MAX_REDIRECTS = 5;

  /** The most an answer's status line and headers may take. */
  static final int MAX_HEADER_BYTES = 64 << 10;

  /** How much of a declared body is allocated before any of it arrives. */
  private static final int PRESIZE = 8 << 20;

  /** How much of an answer that is neither 200 nor 206 is taken (and dropped) at most. */
  private static final int MAX_OTHER_BODY = 64 << 10;

  private final String base;
  private final ZarrAccess access;
  private final HttpClient client;

  /**
   * A store that may fetch any URL ({@link ZarrAccess#ANY}).
   *
   * @param url the hierarchy's root, http or https
   */
  public HttpStore(String url) {
    this(url, ZarrAccess.ANY);
  }

  /**
   * @param url the hierarchy's root, http or https
   * @param access which URLs may be fetched (the root's, and every redirect's), which addresses
   *     connected to (hosts looked up with its {@link ZarrAccess#resolver()}), and how much
   * @throws IllegalArgumentException where it is not an http(s) URL
   */
  public HttpStore(String url, ZarrAccess access) {
    this(url, access, access.resolver(), null);
  }

  /**
   * As {@link #HttpStore(String, ZarrAccess)}, looking hosts up with {@code resolver} and trusting
   * the certificates {@code tls} trusts (null: the system's).
   */
  HttpStore(String url, ZarrAccess access, HostResolver resolver, SSLContext tls) {
    URI uri = URI.create(url);
    if (!httpScheme(uri)) {
      throw new IllegalArgumentException("not an http(s) URL: " + url);
    }
    this.base = url.endsWith("/") ? url : url + "/";
    this.access = access;
    this.client = newClient(access, resolver, tls);
  }

  private static HttpClient newClient(ZarrAccess access, HostResolver resolver, SSLContext tls) {
    // The client side of TLS verifies the certificate against the URL's host name ("HTTPS"
    // endpoint identification is its default) and sends that name in SNI.
    SslContextFactory.Client ssl = new SslContextFactory.Client();
    if (tls != null) {
      ssl.setSslContext(tls);
    }
    ClientConnector connector = new ClientConnector();
    connector.setSslContextFactory(ssl);
    connector.setSelectors(1);
    HttpClient c = new HttpClient(new HttpClientTransportOverHTTP(connector));
    QueuedThreadPool threads = new QueuedThreadPool(16, 1, 30_000);
    threads.setName("leversc-http");
    threads.setDaemon(true);
    threads.setReservedThreads(0);
    c.setExecutor(threads);
    c.setScheduler(new ScheduledExecutorScheduler("leversc-http-timer", true));
    c.setSocketAddressResolver(new CheckedAddresses(access, resolver, threads));
    c.setConnectTimeout(access.limits().connectTimeout().toMillis());
    c.setAddressResolutionTimeout(access.limits().connectTimeout().toMillis());
    c.setIdleTimeout(30_000);
    c.setFollowRedirects(false);
    c.getContentDecoderFactories().clear();
    // Jetty's client takes headers without limit by default: a server sending endless headers
    // would grow the heap until the read timeout.
    c.setMaxResponseHeadersSize(MAX_HEADER_BYTES);
    c.setUserAgentField(new HttpField(HttpHeader.USER_AGENT, "leversc-fiji"));
    c.setMaxConnectionsPerDestination(16);
    try {
      c.start();
    } catch (Exception e) {
      throw new IllegalStateException("cannot start the http client: " + e, e);
    }
    return c;
  }

  private static boolean httpScheme(URI uri) {
    String scheme = uri.getScheme() == null ? "" : uri.getScheme().toLowerCase(Locale.ROOT);
    return (scheme.equals("http") || scheme.equals("https")) && uri.getHost() != null;
  }

  @Override
  public ZarrLimits limits() {
    return access.limits();
  }

  @Override
  public byte[] get(String key) throws IOException {
    return get(key, Integer.MAX_VALUE - 64);
  }

  @Override
  public byte[] get(String key, long maxBytes) throws IOException {
    return fetch(key, null, -1, maxBytes);
  }

  @Override
  public byte[] getRange(String key, long offset, int length) throws IOException {
    return fetch(key, "bytes=" + offset + "-" + (offset + length - 1), length, length);
  }

  @Override
  public byte[] getSuffix(String key, int length) throws IOException {
    return fetch(key, "bytes=-" + length, length, length);
  }

  /**
   * GET, with a Range header where {@code range} is not null: 206 answers the part; a server that
   * ignores the header (200) answers the whole value, and the part is cut from it (that whole value
   * bounded by {@code maxBytes} too, with room for what comes before the part).
   */
  private byte[] fetch(String key, String range, int length, long maxBytes) throws IOException {
    String url = describe(key);
    URI uri;
    try {
      uri = URI.create(url);
    } catch (IllegalArgumentException e) {
      throw new IOException("not a URL: " + url, e);
    }
    // A server that ignores the Range header answers the whole value (a shard): bounded by where
    // the part ends, or by the largest chunk this store takes, whichever is more.
    long maxWhole = Math.max(maxBytes, limits().maxChunkBytes());
    if (range != null && !range.startsWith("bytes=-")) {
      long from = Long.parseLong(range.substring(6, range.indexOf('-')));
      maxWhole = Math.max(maxWhole, from + maxBytes);
    }
    Answer answer = send(uri, url, range, range == null ? maxBytes : maxWhole);
    int status = answer.status;
    if (status == 404 || status == 410) {
      return null;
    }
    byte[] body = answer.body;
    if (range != null && status == 206) {
      if (body.length != length) {
        throw new IOException(
            url
                + " answered "
                + body.length
                + " bytes for the range "
                + range
                + " ("
                + length
                + ")");
      }
      return body;
    }
    if (status != 200) {
      throw new IOException(
          "HTTP " + status + " reading " + url + (range == null ? "" : " (" + range + ")"));
    }
    if (range == null) {
      return body;
    }
    long from =
        range.startsWith("bytes=-")
            ? body.length - length
            : Long.parseLong(range.substring(6, range.indexOf('-')));
    if (from < 0 || from + length > body.length) {
      throw new IOException(url + " holds " + body.length + " bytes, not the range " + range);
    }
    return java.util.Arrays.copyOfRange(body, (int) from, (int) from + length);
  }

  private record Answer(int status, byte[] body) {}

  /** One GET, following redirects by hand, each checked; the body only for 200 and 206. */
  private Answer send(URI uri, String url, String range, long maxBytes) throws IOException {
    URI at = uri;
    for (int hop = 0; ; hop++) {
      access.budget().check(url);
      if (!httpScheme(at) || !access.allowsUrl(at)) {
        throw new IOException(
            (hop == 0 ? url : url + " redirects to " + at)
                + ", which is not a URL this viewer may read");
      }
      Answer a = exchange(at, url, range, maxBytes);
      if (a.status / 100 == 3 && a.status != 304) {
        if (hop >= MAX_REDIRECTS) {
          throw new IOException(url + " redirects more than " + MAX_REDIRECTS + " times");
        }
        String location = new String(a.body, StandardCharsets.ISO_8859_1);
        try {
          at = at.resolve(location);
        } catch (IllegalArgumentException e) {
          throw new IOException(url + " redirects to a bad location", e);
        }
        continue;
      }
      return a;
    }
  }

  /**
   * Sends a request and takes its answer within the read timeout: a 3xx answers its Location as the
   * body; 200 and 206 their body, at most {@code maxBytes}; other statuses no body.
   */
  private Answer exchange(URI at, String url, String range, long maxBytes) throws IOException {
    FetchBudget budget = access.budget();
    long timeout = timeoutMillis();
    Request request =
        client
            .newRequest(at)
            .method(HttpMethod.GET)
            .followRedirects(false)
            .timeout(timeout, TimeUnit.MILLISECONDS);
    if (range != null) {
      request.headers(h -> h.put(HttpHeader.RANGE, range));
    }
    Collector answer = new Collector(maxBytes, budget, url);
    Runnable done = budget.inFlight(request::abort);
    try {
      request.send(answer);
      // The client ends the exchange at its timeout; waiting a little longer only guards that.
      return answer.result.get(timeout + 5_000, TimeUnit.MILLISECONDS);
    } catch (TimeoutException e) {
      request.abort(e);
      throw new IOException(
          "timed out reading " + url + " (no whole answer within " + timeout + " ms)", e);
    } catch (InterruptedException e) {
      request.abort(e);
      Thread.currentThread().interrupt();
      throw new IOException("interrupted reading " + url, e);
    } catch (ExecutionException e) {
      throw failure(e.getCause(), url, maxBytes, timeout);
    } finally {
      done.run();
    }
  }

  /** What a failed exchange says, as the reader reports it. */
  private IOException failure(Throwable cause, String url, long maxBytes, long timeout) {
    if (cause instanceof FetchBudget.Exceeded x) {
      return new FetchBudget.Exceeded(x.getMessage());
    }
    if (cause instanceof TooLarge) {
      return ZarrStore.tooLarge(url, maxBytes);
    }
    if (cause instanceof CheckedAddresses.Refused r) {
      return new IOException(url + " is not a URL this viewer may read: " + r.getMessage(), cause);
    }
    if (cause instanceof TimeoutException) {
      try {
        access.budget().check(url); // the open's time, where that was shorter
      } catch (IOException spent) {
        return spent;
      }
      return new IOException(
          "timed out reading " + url + " (no whole answer within " + timeout + " ms)", cause);
    }
    return new IOException("cannot read " + url + ": " + cause, cause);
  }

  /** One request's time: the read timeout, or what is left of the open's time where less. */
  private long timeoutMillis() {
    return Math.min(access.limits().readTimeout().toMillis(), access.budget().millisLeft());
  }

  /** Refuses a body larger than the caller takes. */
  private static final class TooLarge extends IOException {
    TooLarge() {
      super("too large");
    }
  }

  /**
   * Takes an answer: a 3xx's Location, the body of 200 and 206 up to a number of bytes (aborting
   * the exchange as soon as it is more, or declared more), every body byte counted against the
   * budget; other answers' bodies are dropped (at most {@link #MAX_OTHER_BODY} of them).
   */
  private static final class Collector extends Response.Listener.Adapter {
    final CompletableFuture<Answer> result = new CompletableFuture<>();
    private final long max;
    private final FetchBudget budget;
    private final String url;

    /** The body so far, grown as it arrives (sized for a declared length, up to a point). */
    private byte[] bytes = new byte[0];

    private int length;

    /** The most the body may take: {@code max}, or less where the answer declared less. */
    private long cap;

    private long received;
    private int status;
    private byte[] location = new byte[0];

    Collector(long max, FetchBudget budget, String url) {
      this.max = Math.min(max, Integer.MAX_VALUE - 64); // no larger array can be made
      this.cap = this.max;
      this.budget = budget;
      this.url = url;
    }

    private boolean kept() {
      return status == 200 || status == 206;
    }

    @Override
    public void onHeaders(Response response) {
      status = response.getStatus();
      if (status / 100 == 3) {
        String where = response.getHeaders().get(HttpHeader.LOCATION);
        location = where == null ? new byte[0] : where.getBytes(StandardCharsets.ISO_8859_1);
      }
      long declared = response.getHeaders().getLongField(HttpHeader.CONTENT_LENGTH);
      if (kept() && declared > max) {
        response.abort(new TooLarge());
      } else if (kept() && declared > 0) {
        // Sized for what is declared, but never more ahead of what has arrived than a little:
        // a server may declare much and send little.
        bytes = new byte[(int) Math.min(declared, PRESIZE)];
        cap = declared;
      }
    }

    @Override
    public void onContent(Response response, ByteBuffer content) {
      int n = content.remaining();
      received += n;
      if (received > (kept() ? max : MAX_OTHER_BODY)) {
        response.abort(new TooLarge());
        return;
      }
      try {
        budget.charge(n, url);
      } catch (IOException e) {
        response.abort(e);
        return;
      }
      if (kept()) {
        if (length + n > bytes.length) {
          // Doubling, up to what the body may take (received ≤ max: the size fits an int).
          long grown = Math.max(length + (long) n, Math.min(cap, 2L * bytes.length));
          bytes = Arrays.copyOf(bytes, (int) grown);
        }
        content.get(bytes, length, n);
        length += n;
      } else {
        content.position(content.limit());
      }
    }

    @Override
    public void onComplete(Result r) {
      if (r.isFailed()) {
        result.completeExceptionally(r.getFailure());
        return;
      }
      byte[] body =
          status / 100 == 3
              ? location
              : !kept()
                  ? new byte[0]
                  : length == bytes.length ? bytes : Arrays.copyOf(bytes, length);
      result.complete(new Answer(status, body));
    }
  }

  /**
   * Throws where the open this store serves went past its {@link FetchBudget}; else releases the
   * budget before the image is shown, so that the first frame's brick reads never count against it.
   */
  @Override
  public void finishOpen() throws IOException {
    FetchBudget budget = access.budget();
    budget.check(null);
    budget.release();
  }

  /** The open's {@link FetchBudget#reserve}: what it reads after the release must fit it now. */
  @Override
  public void reserveOpen(long bytes, String what) throws IOException {
    access.budget().reserve(bytes, what);
  }

  @Override
  public String describe(String key) {
    return base + key;
  }

  /** Stops the client: its connections are closed and its threads end. */
  @Override
  public void close() {
    try {
      client.stop();
    } catch (Exception e) {
      // closing: nothing left to do with a client that failed to stop
    }
  }
}
