package org.leversc.fiji.volume.zarr;

import java.io.IOException;
import java.net.URI;
import java.nio.ByteBuffer;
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
 * #MAX_HEADER_BYTES}); a range is read no further than its end, even from a server that ignores the
 * Range header and answers the whole value; all the requests of one open together take no more than
 * the access's {@link FetchBudget}. Redirects are followed by hand, at most {@link #MAX_REDIRECTS},
 * each checked against the store's {@link ZarrAccess} before it is asked for, as the base URL was.
 * Bodies are taken as sent (no transparent decompression, which would let a small answer inflate
 * past every bound).
 *
 * <p>Connections go only where the access allows: a host is looked up once per connection (the
 * lookup bounded by the connect timeout) and the connection goes to exactly the addresses checked
 * ({@link CheckedAddresses}), so a name cannot answer one address to the check and another to the
 * connection. https verifies the server's certificate against the host name of the URL, which is
 * also the name sent in SNI.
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
  private final CheckedAddresses addresses;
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
    ScheduledExecutorScheduler timer = new ScheduledExecutorScheduler("leversc-http-timer", true);
    // The client's own resolution timeout binds only its own resolver: the checked one times its
    // lookups itself, by the connect timeout.
    this.addresses =
        new CheckedAddresses(access, resolver, timer, access.limits().connectTimeout().toMillis());
    this.client = newClient(access, addresses, timer, tls);
  }

  private static HttpClient newClient(
      ZarrAccess access,
      CheckedAddresses addresses,
      ScheduledExecutorScheduler timer,
      SSLContext tls) {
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
    c.setScheduler(timer);
    c.setSocketAddressResolver(addresses);
    c.setConnectTimeout(access.limits().connectTimeout().toMillis());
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
    return fetch(key, null, maxBytes);
  }

  @Override
  public byte[] getRange(String key, long offset, int length) throws IOException {
    return fetch(key, new Part(offset, length), length);
  }

  @Override
  public byte[] getSuffix(String key, int length) throws IOException {
    // A server that ignores the Range header sends the whole value (a shard), which is read
    // through to its end: bounded by the largest chunk this store takes.
    return fetch(key, new Part(-1, length), Math.max(length, limits().maxChunkBytes()));
  }

  /** A part of a value: {@code length} bytes from {@code from}, or its last ones where from < 0. */
  private record Part(long from, int length) {
    String header() {
      return from < 0 ? "bytes=-" + length : "bytes=" + from + "-" + (from + length - 1);
    }
  }

  /**
   * GET, with a Range header where {@code part} is not null: 206 answers the part; a server that
   * ignores the header (200) answers the whole value, of which only the part is kept.
   *
   * @param maxBytes the most body bytes read: of the whole value, or of a whole value answering a
   *     suffix request (a 206, or a 200 answering a range from an offset, is bounded by the part)
   */
  private byte[] fetch(String key, Part part, long maxBytes) throws IOException {
    String url = describe(key);
    URI uri;
    try {
      uri = URI.create(url);
    } catch (IllegalArgumentException e) {
      throw new IOException("not a URL: " + url, e);
    }
    Answer answer = send(uri, url, part, maxBytes);
    int status = answer.status;
    if (status == 404 || status == 410) {
      return null;
    }
    if (status == 200 || (part != null && status == 206)) {
      return answer.body;
    }
    throw new IOException(
        "HTTP " + status + " reading " + url + (part == null ? "" : " (" + part.header() + ")"));
  }

  /** A status, its body (200 and 206), and a redirect's Location (null where it has none). */
  private record Answer(int status, byte[] body, String location) {}

  /** One GET, following redirects by hand, each checked; the body only for 200 and 206. */
  private Answer send(URI uri, String url, Part part, long maxBytes) throws IOException {
    URI at = uri;
    for (int hop = 0; ; hop++) {
      access.budget().check(url);
      if (!httpScheme(at) || !access.allowsUrl(at)) {
        throw new IOException(
            (hop == 0 ? url : url + " redirects to " + at)
                + ", which is not a URL this viewer may read");
      }
      Answer a = exchange(at, url, part, maxBytes);
      if (a.status / 100 == 3 && a.status != 304) {
        if (hop >= MAX_REDIRECTS) {
          throw new IOException(url + " redirects more than " + MAX_REDIRECTS + " times");
        }
        String location = a.location;
        if (location == null || location.isBlank()) {
          // Resolving nothing against the key's URL would fetch its directory in its stead.
          throw new IOException(
              (hop == 0 ? url : url + " (redirected to " + at + ")")
                  + " answered HTTP "
                  + a.status
                  + " with no Location to go to");
        }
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
   * Sends a request and takes its answer within the read timeout: a 3xx answers its Location; 200
   * and 206 their body as {@link Collector} keeps it; other statuses no body.
   */
  private Answer exchange(URI at, String url, Part part, long maxBytes) throws IOException {
    FetchBudget budget = access.budget();
    long timeout = timeoutMillis();
    Request request =
        client
            .newRequest(at)
            .method(HttpMethod.GET)
            .followRedirects(false)
            .timeout(timeout, TimeUnit.MILLISECONDS);
    if (part != null) {
      request.headers(h -> h.put(HttpHeader.RANGE, part.header()));
    }
    Collector answer = new Collector(maxBytes, part, budget, url);
    Runnable done = budget.inFlight(request::abort);
    try {
      request.send(answer);
      // The client ends the exchange at its timeout; waiting a little longer only guards that.
      return answer.result.get(timeout + 5_000, TimeUnit.MILLISECONDS);
    } catch (TimeoutException e) {
      request.abort(e);
      throw timedOut(url, timeout, e);
    } catch (InterruptedException e) {
      request.abort(e);
      Thread.currentThread().interrupt();
      throw new IOException("interrupted reading " + url, e);
    } catch (ExecutionException e) {
      throw failure(e.getCause(), url, timeout);
    } finally {
      done.run();
    }
  }

  /** What a failed exchange says, as the reader reports it. */
  private IOException failure(Throwable cause, String url, long timeout) {
    if (cause instanceof FetchBudget.Exceeded x) {
      return new FetchBudget.Exceeded(x.getMessage());
    }
    if (cause instanceof TooLarge x) {
      return ZarrStore.tooLarge(url, x.limit);
    }
    if (cause instanceof BadAnswer x) {
      return new IOException(x.getMessage(), x);
    }
    if (cause instanceof CheckedAddresses.TimedOut t) {
      return new IOException("cannot read " + url + ": " + t.getMessage(), cause);
    }
    if (cause instanceof CheckedAddresses.Refused r) {
      return new IOException(url + " is not a URL this viewer may read: " + r.getMessage(), cause);
    }
    if (cause instanceof TimeoutException) {
      if (timeout < access.limits().readTimeout().toMillis()) {
        return access.budget().outOfTime(url); // the open's time bounded this request
      }
      return timedOut(url, timeout, cause);
    }
    return new IOException("cannot read " + url + ": " + cause, cause);
  }

  private static IOException timedOut(String url, long timeout, Throwable cause) {
    return new IOException(
        "timed out reading " + url + " (no whole answer within " + timeout + " ms)", cause);
  }

  /** One request's time: the read timeout, or what is left of the open's time where less. */
  private long timeoutMillis() {
    return Math.min(access.limits().readTimeout().toMillis(), access.budget().millisLeft());
  }

  /** Refuses a body larger than the caller takes. */
  private static final class TooLarge extends IOException {
    final long limit;

    TooLarge(long limit) {
      super("more than " + limit + " bytes");
      this.limit = limit;
    }
  }

  /** Refuses an answer that is not the part asked for, saying why. */
  private static final class BadAnswer extends IOException {
    BadAnswer(String message) {
      super(message);
    }
  }

  /** Ends an exchange whose answer is complete before its body is (the part has arrived). */
  private static final class Enough extends IOException {
    Enough() {
      super("the part asked for has arrived");
    }
  }

  /**
   * Takes an answer: a 3xx's Location; the body of a 200 up to a number of bytes, or, for a range
   * request, the part of it asked for (a 206 no more than the part, a 200 only the part, read no
   * further than the part's end; a 200 answering a suffix request through to its end, up to that
   * number of bytes, keeping its last ones), aborting the exchange as soon as the body is more than
   * it may be, or declared more. Every body byte is counted against the budget; other answers'
   * bodies are dropped (at most {@link #MAX_OTHER_BODY} of them are read).
   */
  private static final class Collector extends Response.Listener.Adapter {
    final CompletableFuture<Answer> result = new CompletableFuture<>();
    private final long max;
    private final Part part;
    private final FetchBudget budget;
    private final String url;

    private int status;
    private String location;

    /** Whether the body is kept (a 200, or a 206 answering a range request). */
    private boolean kept;

    /** Body bytes dropped before those kept (a 200 answering a range from an offset). */
    private long skip;

    /** The most body bytes kept. */
    private long keep;

    /** Past this many body bytes the answer is refused. */
    private long limit;

    /** Whether the answer is complete once the kept bytes have arrived (the rest is not read). */
    private boolean enough;

    /** Whether the last {@link #keep} bytes are kept (a 200 answering a suffix request). */
    private boolean tail;

    /** The bytes kept so far, grown as they arrive (a ring of {@link #keep} bytes for a tail). */
    private byte[] bytes = new byte[0];

    /** How many of {@link #bytes} hold body bytes (for a tail: where the ring is written next). */
    private int length;

    /**
     * The most {@link #bytes} may grow to: {@link #keep}, or less where the answer declared less.
     */
    private long cap;

    private long received;

    Collector(long max, Part part, FetchBudget budget, String url) {
      this.max = Math.min(max, Integer.MAX_VALUE - 64); // no larger array can be made
      this.part = part;
      this.budget = budget;
      this.url = url;
    }

    @Override
    public void onHeaders(Response response) {
      status = response.getStatus();
      if (status / 100 == 3) {
        location = response.getHeaders().get(HttpHeader.LOCATION);
      }
      if (status == 200 && part == null) {
        kept = true;
        keep = max;
        limit = max;
      } else if (status == 206 && part != null) {
        kept = true;
        keep = part.length();
        limit = keep;
      } else if (status == 200 && part != null && part.from() >= 0) {
        // The whole value, of which only the part is kept: read no further than its end.
        kept = true;
        skip = part.from();
        keep = part.length();
        limit = Long.MAX_VALUE;
        enough = true;
      } else if (status == 200 && part != null) {
        kept = true;
        tail = true;
        keep = part.length();
        limit = max;
      }
      if (!kept) {
        return;
      }
      long declared = response.getHeaders().getLongField(HttpHeader.CONTENT_LENGTH);
      if (declared > limit) {
        response.abort(past());
        return;
      }
      cap = declared >= 0 ? Math.min(keep, Math.max(0, declared - skip)) : keep;
      if (!tail) {
        // Sized for what is declared, but never more ahead of what has arrived than a little:
        // a server may declare much and send little.
        bytes = new byte[(int) Math.min(cap, PRESIZE)];
      }
    }

    /** Why the body is refused once it is more than {@link #limit}. */
    private IOException past() {
      if (status == 206) {
        return new BadAnswer(
            url + " answered more than " + keep + " bytes for the range " + part.header());
      }
      return new TooLarge(limit);
    }

    @Override
    public void onContent(Response response, ByteBuffer content) {
      int n = content.remaining();
      long before = received;
      received += n;
      if (kept && received > limit) {
        response.abort(past());
        return;
      }
      try {
        budget.charge(n, url);
      } catch (IOException e) {
        response.abort(e);
        return;
      }
      if (!kept) {
        content.position(content.limit());
        if (received > MAX_OTHER_BODY) {
          // The status is all that is taken from such an answer: no need to read the rest.
          finish();
          response.abort(new Enough());
        }
        return;
      }
      if (tail) {
        ring(content);
        return;
      }
      long from = Math.max(before, skip);
      long to = Math.min(received, skip + keep);
      if (to > from) {
        content.position(content.position() + (int) (from - before));
        append(content, (int) (to - from));
      }
      content.position(content.limit());
      if (enough && received >= skip + keep) {
        finish();
        response.abort(new Enough());
      }
    }

    private void append(ByteBuffer content, int n) {
      if (length + n > bytes.length) {
        // Doubling, up to what is kept at most (length + n ≤ keep: the size fits an int).
        long grown = Math.max(length + (long) n, Math.min(cap, 2L * bytes.length));
        bytes = Arrays.copyOf(bytes, (int) grown);
      }
      content.get(bytes, length, n);
      length += n;
    }

    /** Writes the body into a ring of the last {@link #keep} bytes. */
    private void ring(ByteBuffer content) {
      if (keep == 0) {
        content.position(content.limit());
        return;
      }
      if (bytes.length == 0) {
        bytes = new byte[(int) keep];
      }
      while (content.hasRemaining()) {
        int n = Math.min(content.remaining(), bytes.length - length);
        content.get(bytes, length, n);
        length = (length + n) % bytes.length;
      }
    }

    @Override
    public void onComplete(Result r) {
      if (result.isDone()) {
        return; // answered before the body ended
      }
      if (r.isFailed()) {
        result.completeExceptionally(r.getFailure());
        return;
      }
      finish();
    }

    /** Answers what has arrived, or refuses it where it is not the part asked for. */
    private void finish() {
      byte[] body;
      if (!kept) {
        body = new byte[0];
      } else if (tail) {
        if (received < keep) {
          result.completeExceptionally(notThePart());
          return;
        }
        body = new byte[(int) keep];
        System.arraycopy(bytes, length, body, 0, bytes.length - length);
        System.arraycopy(bytes, 0, body, bytes.length - length, length);
      } else {
        if (status == 206 && length != keep) {
          result.completeExceptionally(
              new BadAnswer(
                  url
                      + " answered "
                      + length
                      + " bytes for the range "
                      + part.header()
                      + " ("
                      + keep
                      + ")"));
          return;
        }
        if (status == 200 && part != null && length < keep) {
          result.completeExceptionally(notThePart());
          return;
        }
        body = length == bytes.length ? bytes : Arrays.copyOf(bytes, length);
      }
      result.complete(new Answer(status, body, location));
    }

    private BadAnswer notThePart() {
      return new BadAnswer(url + " holds " + received + " bytes, not the range " + part.header());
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
    addresses.close();
  }
}
