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
    return fetch(key, null, -1);
  }

  @Override
  public byte[] getRange(String key, long offset, int length) throws IOException {
    return fetch(key, "bytes=" + offset + "-" + (offset + length - 1), length);
  }

  @Override
  public byte[] getSuffix(String key, int length) throws IOException {
    return fetch(key, "bytes=-" + length, length);
  }

  /**
   * GET, with a Range header where {@code range} is not null: 206 answers the part; a server that
   * ignores the header (200) answers the whole value, and the part is cut from it.
   */
  private byte[] fetch(String key, String range, int length) throws IOException {
    String url = describe(key);
    URI uri;
    try {
      uri = URI.create(url);
    } catch (IllegalArgumentException e) {
      throw new IOException("not a URL: " + url, e);
    }
    HttpRequest.Builder builder = HttpRequest.newBuilder(uri).timeout(REQUEST_TIMEOUT).GET();
    if (range != null) {
      builder.header("Range", range);
    }
    HttpRequest request = builder.build();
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
    byte[] body = response.body();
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

  @Override
  public String describe(String key) {
    return base + key;
  }

  @Override
  public void close() {
    // HttpClient gained close() only in Java 21; its threads end once it is unreachable.
  }
}
