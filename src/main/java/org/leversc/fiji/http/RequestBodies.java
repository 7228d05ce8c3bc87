package org.leversc.fiji.http;

import com.fasterxml.jackson.databind.JsonNode;
import java.io.IOException;
import java.io.InputStream;
import java.util.Arrays;
import java.util.concurrent.Semaphore;
import java.util.concurrent.TimeoutException;
import org.eclipse.jetty.http.BadMessageException;
import org.leversc.fiji.params.ParamsJson;

/**
 * How a server reads request bodies without letting one client buy unbounded memory or threads
 * (SPEC §6): a bounded number of bodies are read at once (a blocked read holds a server thread, so
 * slow senders beyond the bound are answered 503 at once instead of queueing for threads), and a
 * body is read up to a hard cap whether it declares a length or is chunked.
 *
 * <p>Uploads ({@code /loadfig}) and small JSON bodies (parameters, {@code /open}) read in lanes of
 * their own, each with the bound: uploads may take minutes each, and sixteen slow ones must not
 * make every parameter change answer 503 meanwhile.
 */
final class RequestBodies {

  private final Lane uploads;
  private final Lane json;

  RequestBodies(int maxConcurrentReads) {
    if (maxConcurrentReads < 1) {
      throw new IllegalArgumentException("at least one body must be readable at a time");
    }
    this.uploads = new Lane(maxConcurrentReads, "uploads");
    this.json = new Lane(maxConcurrentReads, "request bodies");
  }

  /** A permit to read one body; close it once the body is read. */
  interface Permit extends AutoCloseable {
    @Override
    void close();
  }

  /** Bodies of one kind read at once, at most {@code max}. */
  private static final class Lane {
    private final Semaphore readers;
    private final int max;
    private final String what;

    Lane(int max, String what) {
      this.readers = new Semaphore(max);
      this.max = max;
      this.what = what;
    }

    int reading() {
      return max - readers.availablePermits();
    }

    Permit enter() {
      if (!readers.tryAcquire()) {
        throw new HttpError(
            503,
            "the viewer is reading "
                + max
                + " "
                + what
                + " already; send this one again when they are done");
      }
      boolean[] released = {false};
      return () -> {
        if (!released[0]) {
          released[0] = true;
          readers.release();
        }
      };
    }
  }

  /**
   * Takes a permit to read an upload's body, without waiting.
   *
   * @throws HttpError 503 where the uploads' bound is reached
   */
  Permit enterUpload() {
    return uploads.enter();
  }

  /** Uploads whose bodies are being read now (tests wait on it to know a lane is full). */
  int uploadsReading() {
    return uploads.reading();
  }

  /** JSON bodies being read now (tests wait on it to know a lane is full). */
  int jsonBodiesReading() {
    return json.reading();
  }

  /**
   * Takes a permit to read a JSON body, without waiting; uploads never take these.
   *
   * @throws HttpError 503 where the JSON bodies' bound is reached
   */
  Permit enterJson() {
    return json.enter();
  }

  /**
   * Reads a whole body, refusing it (413) as soon as it grows past {@code max} bytes, so a chunked
   * body costs at most {@code max} bytes of memory however long it is.
   *
   * @param declared the Content-Length, or −1 where none was sent
   */
  static byte[] readCapped(InputStream in, long declared, long max) {
    if (declared > max) {
      throw tooLarge(declared + " bytes", max);
    }
    byte[] buf = new byte[(int) Math.min(max + 1, declared >= 0 ? declared + 1 : 8192)];
    int n = 0;
    try {
      while (true) {
        if (n == buf.length) {
          if (n > max) {
            throw tooLarge("more than " + max + " bytes", max);
          }
          buf = Arrays.copyOf(buf, (int) Math.min(max + 1, 2L * buf.length));
        }
        int r = in.read(buf, n, buf.length - n);
        if (r < 0) {
          break;
        }
        n += r;
      }
    } catch (IOException | BadMessageException e) {
      throw unreadable(e);
    }
    if (n > max) {
      throw tooLarge("more than " + max + " bytes", max);
    }
    return n == buf.length ? buf : Arrays.copyOf(buf, n);
  }

  /** Parses a JSON body strictly: one value, nothing after it. */
  static JsonNode parseJson(byte[] bytes) {
    if (bytes.length == 0) {
      throw HttpError.badRequest("empty body: a JSON value is required");
    }
    try {
      return ParamsJson.parse(bytes);
    } catch (IllegalArgumentException e) {
      throw HttpError.badRequest("body is " + e.getMessage());
    }
  }

  /**
   * The error for a body that could not be read: 408 where the client stopped sending (the read
   * timed out, or it sent too slowly), else 400.
   */
  static HttpError unreadable(Throwable e) {
    for (Throwable t = e; t != null; t = t.getCause()) {
      if (t instanceof TimeoutException) {
        return new HttpError(408, "the request body stopped arriving: " + t.getMessage());
      }
      if (t instanceof BadMessageException b) {
        return new HttpError(b.getCode(), "the request body could not be read: " + b.getReason());
      }
    }
    return HttpError.badRequest("the request body could not be read: " + e);
  }

  private static HttpError tooLarge(String size, long max) {
    return new HttpError(
        413, "request body of " + size + " exceeds the limit of " + max + " bytes");
  }
}
