package org.leversc.fiji.http;

import java.io.IOException;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import java.util.LinkedHashMap;
import java.util.Locale;
import java.util.Map;

/**
 * A streaming reader of {@code multipart/form-data} bodies: each part's body is an input stream
 * over the request itself, so large parts go straight to their destination without being buffered
 * whole. Malformed or truncated bodies throw {@link HttpError} 400.
 */
final class MultipartReader {

  private static final int BUFFER = 1 << 16;
  private static final int MAX_HEADER_BYTES = 16 << 10;

  private final InputStream in;
  private final byte[] delimiter; // CRLF "--" boundary
  private final int[] shift = new int[256]; // Horspool's bad-character shifts for the delimiter
  private final byte[] buf;
  private int pos;
  private int limit;
  private boolean finished;
  private PartStream current;

  /** One part: its headers (names in lower case) and its body. */
  record Part(Map<String, String> headers, PartStream body) {

    /** The {@code name} of its Content-Disposition, or null. */
    String name() {
      return dispositionParam("name");
    }

    String contentType() {
      return headers.get("content-type");
    }

    private String dispositionParam(String key) {
      String d = headers.get("content-disposition");
      if (d == null) {
        return null;
      }
      for (String piece : d.split(";")) {
        String p = piece.trim();
        int eq = p.indexOf('=');
        if (eq > 0 && p.substring(0, eq).trim().equalsIgnoreCase(key)) {
          String v = p.substring(eq + 1).trim();
          if (v.length() >= 2 && v.startsWith("\"") && v.endsWith("\"")) {
            v = v.substring(1, v.length() - 1);
          }
          return v;
        }
      }
      return null;
    }
  }

  MultipartReader(InputStream in, String boundary) {
    if (boundary == null || boundary.isEmpty() || boundary.length() > 200) {
      throw HttpError.badRequest("multipart boundary missing or too long");
    }
    this.in = in;
    this.delimiter = ("\r\n--" + boundary).getBytes(StandardCharsets.ISO_8859_1);
    this.buf = new byte[BUFFER + delimiter.length + 4];
    int m = delimiter.length;
    java.util.Arrays.fill(shift, m);
    for (int i = 0; i < m - 1; i++) {
      shift[delimiter[i] & 0xff] = m - 1 - i;
    }
  }

  /**
   * The first index in [from, end − delimiter.length] of {@code a} where the delimiter starts, or
   * −1. Horspool's search: large parts move in steps of about the delimiter's length, not byte by
   * byte.
   */
  private int findDelimiter(byte[] a, int from, int end) {
    int m = delimiter.length;
    int last = end - m;
    int i = from;
    while (i <= last) {
      int j = m - 1;
      while (j >= 0 && a[i + j] == delimiter[j]) {
        j--;
      }
      if (j < 0) {
        return i;
      }
      i += shift[a[i + m - 1] & 0xff];
    }
    return -1;
  }

  /** The boundary parameter of a multipart Content-Type, or null. */
  static String boundaryOf(String contentType) {
    if (contentType == null
        || !contentType.toLowerCase(Locale.ROOT).startsWith("multipart/form-data")) {
      return null;
    }
    for (String piece : contentType.split(";")) {
      String p = piece.trim();
      if (p.toLowerCase(Locale.ROOT).startsWith("boundary=")) {
        String b = p.substring("boundary=".length()).trim();
        if (b.length() >= 2 && b.startsWith("\"") && b.endsWith("\"")) {
          b = b.substring(1, b.length() - 1);
        }
        return b;
      }
    }
    return null;
  }

  /**
   * Moves to the next part, skipping what is left of the current one.
   *
   * @return the part, or null after the closing boundary
   */
  Part next() throws IOException {
    if (finished) {
      return null;
    }
    if (current == null) {
      // The body starts with "--boundary": match it as the delimiter without its CRLF.
      skipPreamble();
    } else {
      current.skipRest();
    }
    current = null;
    // After a delimiter: "--" ends the body, CRLF starts a part.
    ensure(2);
    if (limit - pos < 2) {
      throw HttpError.badRequest("multipart body ends without its closing boundary");
    }
    if (buf[pos] == '-' && buf[pos + 1] == '-') {
      finished = true;
      return null;
    }
    if (buf[pos] != '\r' || buf[pos + 1] != '\n') {
      throw HttpError.badRequest("malformed multipart boundary line");
    }
    pos += 2;
    Map<String, String> headers = readHeaders();
    current = new PartStream();
    return new Part(headers, current);
  }

  private void skipPreamble() throws IOException {
    byte[] first = new byte[delimiter.length - 2];
    System.arraycopy(delimiter, 2, first, 0, first.length);
    ensure(first.length);
    if (limit - pos >= first.length && startsWith(first, pos)) {
      pos += first.length;
      return;
    }
    // Otherwise a preamble precedes the first delimiter (CRLF--boundary).
    PartStream preamble = new PartStream();
    preamble.skipRest();
  }

  private boolean startsWith(byte[] what, int at) {
    for (int i = 0; i < what.length; i++) {
      if (buf[at + i] != what[i]) {
        return false;
      }
    }
    return true;
  }

  private Map<String, String> readHeaders() throws IOException {
    Map<String, String> headers = new LinkedHashMap<>();
    int total = 0;
    while (true) {
      String line = readLine();
      total += line.length() + 2;
      if (total > MAX_HEADER_BYTES) {
        throw HttpError.badRequest("multipart part headers too long");
      }
      if (line.isEmpty()) {
        return headers;
      }
      int colon = line.indexOf(':');
      if (colon <= 0) {
        throw HttpError.badRequest("malformed multipart header line: " + abbreviate(line));
      }
      headers.put(
          line.substring(0, colon).trim().toLowerCase(Locale.ROOT),
          line.substring(colon + 1).trim());
    }
  }

  private String readLine() throws IOException {
    StringBuilder sb = new StringBuilder();
    while (true) {
      ensure(2);
      if (limit - pos < 2) {
        throw HttpError.badRequest("multipart body ends inside part headers");
      }
      if (buf[pos] == '\r' && buf[pos + 1] == '\n') {
        pos += 2;
        return sb.toString();
      }
      sb.append((char) (buf[pos++] & 0xff));
      if (sb.length() > MAX_HEADER_BYTES) {
        throw HttpError.badRequest("multipart part headers too long");
      }
    }
  }

  private static String abbreviate(String s) {
    return s.length() > 80 ? s.substring(0, 80) + "…" : s;
  }

  /** Makes at least {@code n} bytes available unless the stream ends first. */
  private void ensure(int n) throws IOException {
    if (limit - pos >= n) {
      return;
    }
    System.arraycopy(buf, pos, buf, 0, limit - pos);
    limit -= pos;
    pos = 0;
    while (limit < n) {
      int r = in.read(buf, limit, buf.length - limit);
      if (r < 0) {
        return;
      }
      limit += r;
    }
  }

  /** Reads once more into the free end of the buffer, so that parts move in large chunks. */
  private void topUp() throws IOException {
    System.arraycopy(buf, pos, buf, 0, limit - pos);
    limit -= pos;
    pos = 0;
    int r = in.read(buf, limit, buf.length - limit);
    if (r > 0) {
      limit += r;
    }
  }

  /** The body of one part: ends where the next delimiter starts. */
  final class PartStream extends InputStream {
    private boolean ended;

    @Override
    public int read() throws IOException {
      byte[] one = new byte[1];
      int n = read(one, 0, 1);
      return n < 0 ? -1 : one[0] & 0xff;
    }

    @Override
    public int read(byte[] b, int off, int len) throws IOException {
      if (ended) {
        return -1;
      }
      if (len == 0) {
        return 0;
      }
      ensure(delimiter.length);
      if (limit - pos < BUFFER / 4) {
        topUp();
      }
      if (limit - pos < delimiter.length) {
        throw HttpError.badRequest("multipart body is truncated (no closing boundary)");
      }
      return take(b, off, len);
    }

    /**
     * Hands over part data already in the buffer, which holds at least a delimiter's length: up to
     * the next delimiter, or all but the last delimiter length − 1 bytes (they may start one).
     */
    private int take(byte[] b, int off, int len) {
      int i = findDelimiter(buf, pos, limit);
      if (i == pos) {
        pos += delimiter.length;
        ended = true;
        return -1;
      }
      int n = Math.min(len, (i > pos ? i : limit - delimiter.length + 1) - pos);
      System.arraycopy(buf, pos, b, off, n);
      pos += n;
      return n;
    }

    /**
     * Large reads bypass the buffer: the request's bytes land in {@code b} itself and are searched
     * for the delimiter there, so a big part costs the scan but no extra copy. What follows a
     * delimiter found in {@code b}, and a possible start of one at the end, go back to the buffer.
     */
    @Override
    public int readNBytes(byte[] b, int off, int len) throws IOException {
      java.util.Objects.checkFromIndexSize(off, len, b.length);
      int m = delimiter.length;
      int done = 0;
      while (done < len && !ended) {
        int n;
        if (limit - pos >= m) {
          n = take(b, off + done, len - done);
        } else if (len - done < BUFFER) {
          n = read(b, off + done, len - done);
        } else {
          n = readDirect(b, off + done, len - done);
        }
        if (n < 0) {
          break;
        }
        done += n;
      }
      return done;
    }

    /** One read from the request into {@code b}; the buffer holds fewer than m bytes. */
    private int readDirect(byte[] b, int start, int len) throws IOException {
      int m = delimiter.length;
      int k = limit - pos;
      System.arraycopy(buf, pos, b, start, k);
      pos = 0;
      limit = 0;
      // At most a buffer's worth, so what follows a delimiter found here fits the buffer.
      int r = in.read(b, start + k, Math.min(len, BUFFER) - k);
      if (r < 0) {
        System.arraycopy(b, start, buf, 0, k);
        limit = k;
        throw HttpError.badRequest("multipart body is truncated (no closing boundary)");
      }
      int end = start + k + r;
      int i = findDelimiter(b, start, end);
      if (i >= 0) {
        limit = end - i - m;
        System.arraycopy(b, i + m, buf, 0, limit);
        ended = true;
        return i - start;
      }
      int keep = Math.min(m - 1, end - start);
      System.arraycopy(b, end - keep, buf, 0, keep);
      limit = keep;
      return end - keep - start;
    }

    /**
     * Reads the {@code len} bytes the part declares it holds (as an lbin header does), straight
     * from the request, and looks for the delimiter only where the part should end: binary data is
     * not searched byte by byte, which would cost about a fifth of a large upload. Where the
     * delimiter does not follow, the part is found to end where a strict reader would end it:
     * sooner (the return value then says where, and the body is not read further) or later (then
     * {@code len} is returned and the part's further bytes remain to be read).
     *
     * @return the part's length if it is shorter than {@code len}, else {@code len}
     */
    int readDeclared(byte[] b, int off, int len) throws IOException {
      java.util.Objects.checkFromIndexSize(off, len, b.length);
      if (ended) {
        return 0;
      }
      int m = delimiter.length;
      int done = Math.min(limit - pos, len);
      System.arraycopy(buf, pos, b, off, done);
      pos += done;
      while (done < len) {
        int r = in.read(b, off + done, len - done);
        if (r < 0) {
          break;
        }
        done += r;
      }
      ensure(m);
      if (done == len && limit - pos >= m && startsWith(delimiter, pos)) {
        pos += m;
        ended = true;
        return len;
      }
      // Not as declared. A delimiter wholly inside what was read ends the part there; one may
      // also start in its last m − 1 bytes and go on in the buffer.
      int i = findDelimiter(b, off, off + done);
      int tail = Math.min(m - 1, done);
      byte[] seam = new byte[tail + Math.min(m, limit - pos)];
      System.arraycopy(b, off + done - tail, seam, 0, tail);
      System.arraycopy(buf, pos, seam, tail, seam.length - tail);
      int j = i >= 0 ? -1 : findDelimiter(seam, 0, seam.length);
      if (i >= 0 || j >= 0) {
        ended = true;
        finished = true; // what follows was read as data: nothing more can be parsed
        return i >= 0 ? i - off : done - tail + j;
      }
      if (done < len) {
        throw HttpError.badRequest("multipart body is truncated (no closing boundary)");
      }
      return len; // longer than declared: the rest is read as usual
    }

    void skipRest() throws IOException {
      byte[] sink = new byte[8192];
      while (read(sink, 0, sink.length) >= 0) {
        // discard
      }
    }
  }
}
