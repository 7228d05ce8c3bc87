package org.leversc.fiji.volume.zarr;

import java.io.IOException;
import java.net.URI;
import java.net.http.HttpClient;
import java.net.http.HttpRequest;
import java.net.http.HttpResponse;
import java.nio.ByteBuffer;
import java.time.Duration;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.CancellationException;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.CompletionStage;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.Flow;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.TimeoutException;

/**
 * A Zarr hierarchy served over http(s): a key is a URL below the base. 404 and 410 mean the store
 * holds nothing there (a missing chunk reads as the fill value); any other status but 200 is an
 * error naming the URL and the status.
 *
 * <p>Every request is bounded: the connection must open within the limits' connect timeout and the
 * whole answer, body included, arrive within the read timeout (a server that trickles bytes is cut
 * off); a body is refused as soon as it grows past the bytes the caller takes (declared or not), so
 * a server sending endless data costs no more than that. Redirects are followed by hand, at most
 * {@link #MAX_REDIRECTS}, each checked against the store's {@link ZarrAccess} before it is asked
 * for, as the base URL was.
 */
public final class HttpStore implements ZarrStore {

  /** How many redirects one request may follow. */
  static final int MAX_REDIRECTS = 5;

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
   * @param access which URLs may be fetched (the root's, and every redirect's), and how much
   * @throws IllegalArgumentException where it is not an http(s) URL
   */
  public HttpStore(String url, ZarrAccess access) {
    URI uri = URI.create(url);
    if (!httpScheme(uri)) {
      throw new IllegalArgumentException("not an http(s) URL: " + url);
    }
    this.base = url.endsWith("/") ? url : url + "/";
    this.access = access;
    this.client =
        HttpClient.newBuilder()
            .connectTimeout(access.limits().connectTimeout())
            .followRedirects(HttpClient.Redirect.NEVER)
            .build();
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
      HttpRequest.Builder builder =
          HttpRequest.newBuilder(at).timeout(Duration.ofMillis(timeoutMillis())).GET();
      if (range != null) {
        builder.header("Range", range);
      }
      Answer a = exchange(builder.build(), url, maxBytes);
      if (a.status / 100 == 3 && a.status != 304) {
        if (hop >= MAX_REDIRECTS) {
          throw new IOException(url + " redirects more than " + MAX_REDIRECTS + " times");
        }
        String location = new String(a.body, java.nio.charset.StandardCharsets.ISO_8859_1);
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
  private Answer exchange(HttpRequest request, String url, long maxBytes) throws IOException {
    FetchBudget budget = access.budget();
    CompletableFuture<HttpResponse<byte[]>> future =
        client.sendAsync(request, info -> handle(info, maxBytes, budget, url));
    Runnable done = budget.inFlight(why -> future.cancel(true));
    long timeout = timeoutMillis();
    try {
      HttpResponse<byte[]> r = future.get(timeout, TimeUnit.MILLISECONDS);
      return new Answer(r.statusCode(), r.body());
    } catch (TimeoutException e) {
      future.cancel(true);
      budget.check(url); // the open's time, where that was shorter
      throw new IOException(
          "timed out reading " + url + " (no whole answer within " + timeout + " ms)", e);
    } catch (InterruptedException e) {
      future.cancel(true);
      Thread.currentThread().interrupt();
      throw new IOException("interrupted reading " + url, e);
    } catch (CancellationException e) {
      budget.check(url); // cancelled with the open
      throw new IOException("reading " + url + " was cancelled", e);
    } catch (ExecutionException e) {
      Throwable cause = e.getCause();
      if (cause instanceof FetchBudget.Exceeded x) {
        throw new FetchBudget.Exceeded(x.getMessage());
      }
      if (cause instanceof TooLarge) {
        throw ZarrStore.tooLarge(url, maxBytes);
      }
      if (cause instanceof java.net.http.HttpTimeoutException) {
        throw new IOException("timed out reading " + url, cause);
      }
      throw new IOException("cannot read " + url + ": " + cause, cause);
    } finally {
      done.run();
    }
  }

  /** One request's time: the read timeout, or what is left of the open's time where less. */
  private long timeoutMillis() {
    return Math.min(access.limits().readTimeout().toMillis(), access.budget().millisLeft());
  }

  private static HttpResponse.BodySubscriber<byte[]> handle(
      HttpResponse.ResponseInfo info, long maxBytes, FetchBudget budget, String url) {
    int status = info.statusCode();
    if (status / 100 == 3) {
      List<String> location = info.headers().allValues("location");
      byte[] where =
          location.isEmpty()
              ? new byte[0]
              : location.get(0).getBytes(java.nio.charset.StandardCharsets.ISO_8859_1);
      return HttpResponse.BodySubscribers.replacing(where);
    }
    if (status != 200 && status != 206) {
      return HttpResponse.BodySubscribers.replacing(new byte[0]);
    }
    long declared = info.headers().firstValueAsLong("content-length").orElse(-1);
    if (declared > maxBytes) {
      return new Capped(0, true, budget, url);
    }
    return new Capped(maxBytes, false, budget, url);
  }

  /** Refuses a body larger than the caller takes. */
  private static final class TooLarge extends IOException {
    TooLarge() {
      super("too large");
    }
  }

  /** Collects a body up to a number of bytes, cancelling the exchange as soon as it is more. */
  private static final class Capped implements HttpResponse.BodySubscriber<byte[]> {
    private final long max;
    private final boolean refuseAtOnce;
    private final CompletableFuture<byte[]> result = new CompletableFuture<>();
    private final java.io.ByteArrayOutputStream bytes = new java.io.ByteArrayOutputStream();
    private final FetchBudget budget;
    private final String url;
    private Flow.Subscription subscription;

    Capped(long max, boolean refuseAtOnce, FetchBudget budget, String url) {
      this.max = max;
      this.refuseAtOnce = refuseAtOnce;
      this.budget = budget;
      this.url = url;
    }

    @Override
    public CompletionStage<byte[]> getBody() {
      return result;
    }

    @Override
    public void onSubscribe(Flow.Subscription s) {
      subscription = s;
      if (refuseAtOnce) {
        s.cancel();
        result.completeExceptionally(new TooLarge());
        return;
      }
      s.request(Long.MAX_VALUE);
    }

    @Override
    public void onNext(List<ByteBuffer> items) {
      if (result.isDone()) {
        return;
      }
      for (ByteBuffer b : items) {
        if (bytes.size() + (long) b.remaining() > max) {
          subscription.cancel();
          result.completeExceptionally(new TooLarge());
          return;
        }
        try {
          budget.charge(b.remaining(), url);
        } catch (IOException e) {
          subscription.cancel();
          result.completeExceptionally(e);
          return;
        }
        byte[] chunk = new byte[b.remaining()];
        b.get(chunk);
        bytes.write(chunk, 0, chunk.length);
      }
    }

    @Override
    public void onError(Throwable t) {
      result.completeExceptionally(t);
    }

    @Override
    public void onComplete() {
      result.complete(bytes.toByteArray());
    }
  }

  /** Throws where the open this store serves may fetch no more (past its {@link FetchBudget}). */
  @Override
  public void verifyOpen() throws IOException {
    access.budget().check(null);
  }

  @Override
  public String describe(String key) {
    return base + key;
  }

  @Override
  public void close() {
    // HttpClient gained close() only in Java 21; its threads end once it is unreachable.
  }
}
