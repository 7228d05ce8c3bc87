package org.leversc.fiji.volume.zarr;

import java.io.IOException;
import java.net.URI;
import java.net.http.HttpClient;
import java.net.http.HttpRequest;
import java.net.http.HttpResponse;
import java.net.http.HttpTimeoutException;
import java.time.Duration;

/**
 * A Zarr hierarchy served over http(s): a key is a URL below the base. 404 and 410 mean the store
 * holds nothing there (a missing chunk reads as the fill value); any other status but 200 is an
 * error naming the URL and the status.
 */
public final class HttpStore implements ZarrStore {

  /** How long a connection may take to open. */
  static final Duration CONNECT_TIMEOUT = Duration.ofSeconds(10);

  /** How long one request may take, answer included. */
  static final Duration REQUEST_TIMEOUT = Duration.ofSeconds(60);

  private final String base;
  private final HttpClient client;

  /**
   * @param url the hierarchy's root, http or https
   */
  public HttpStore(String url) {
    URI uri = URI.create(url);
    String scheme = uri.getScheme() == null ? "" : uri.getScheme().toLowerCase();
    if (!scheme.equals("http") && !scheme.equals("https")) {
      throw new IllegalArgumentException("not an http(s) URL: " + url);
    }
    this.base = url.endsWith("/") ? url : url + "/";
    this.client =
        HttpClient.newBuilder()
            .connectTimeout(CONNECT_TIMEOUT)
            .followRedirects(HttpClient.Redirect.NORMAL)
            .build();
  }

  @Override
  public byte[] get(String key) throws IOException {
    String url = describe(key);
    HttpRequest request =
        HttpRequest.newBuilder(URI.create(url)).timeout(REQUEST_TIMEOUT).GET().build();
    HttpResponse<byte[]> response;
    try {
      response = client.send(request, HttpResponse.BodyHandlers.ofByteArray());
    } catch (HttpTimeoutException e) {
      throw new IOException("timed out reading " + url, e);
    } catch (InterruptedException e) {
      Thread.currentThread().interrupt();
      throw new IOException("interrupted reading " + url, e);
    } catch (IOException e) {
      throw new IOException("cannot read " + url + ": " + e, e);
    }
    int status = response.statusCode();
    if (status == 404 || status == 410) {
      return null;
    }
    if (status != 200) {
      throw new IOException("HTTP " + status + " reading " + url);
    }
    return response.body();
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
