package org.leversc.fiji.http;

import com.fasterxml.jackson.databind.node.TextNode;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.net.Socket;
import java.nio.charset.StandardCharsets;
import java.util.LinkedHashMap;
import java.util.Locale;
import java.util.Map;

/** HTTP/1.1 over a plain socket, so tests control every header and byte. */
final class RawHttp {

  /** A response: status, headers (lower-case names), body. */
  record Response(int status, Map<String, String> headers, byte[] body) {
    String text() {
      return new String(body, StandardCharsets.UTF_8);
    }
  }

  private RawHttp() {}

  static Response get(int port, String path) throws IOException {
    return request(port, "GET", path, Map.of(), null);
  }

  static Response post(int port, String path, String contentType, byte[] body) throws IOException {
    return request(port, "POST", path, Map.of("Content-Type", contentType), body);
  }

  static Response postJson(int port, String path, String json) throws IOException {
    return post(port, path, "application/json", json.getBytes(StandardCharsets.UTF_8));
  }

  /** {@code POST /open} of one location, a path or a URL, sent as the JSON string it is. */
  static Response open(int port, String location) throws IOException {
    return postJson(port, "/open", "{\"path\": " + new TextNode(location) + "}");
  }

  /** A request with Host localhost:port unless {@code headers} names another. */
  static Response request(
      int port, String method, String path, Map<String, String> headers, byte[] body)
      throws IOException {
    Map<String, String> h = new LinkedHashMap<>();
    h.put("Host", "localhost:" + port);
    h.putAll(headers);
    if (body != null && !h.containsKey("Content-Length")) {
      h.put("Content-Length", Integer.toString(body.length));
    }
    h.put("Connection", "close");
    StringBuilder head = new StringBuilder(method + " " + path + " HTTP/1.1\r\n");
    h.forEach(
        (k, v) -> {
          if (v != null) {
            head.append(k).append(": ").append(v).append("\r\n");
          }
        });
    head.append("\r\n");
    try (Socket s = new Socket("127.0.0.1", port)) {
      s.setSoTimeout(60_000);
      OutputStream out = s.getOutputStream();
      out.write(head.toString().getBytes(StandardCharsets.ISO_8859_1));
      if (body != null) {
        out.write(body);
      }
      out.flush();
      return read(s.getInputStream());
    }
  }

  /** Sends raw bytes and half-closes, then reads the answer (for truncated bodies). */
  static Response raw(int port, byte[] bytes, boolean shutdownOutput) throws IOException {
    try (Socket s = new Socket("127.0.0.1", port)) {
      s.setSoTimeout(60_000);
      s.getOutputStream().write(bytes);
      s.getOutputStream().flush();
      if (shutdownOutput) {
        s.shutdownOutput();
      }
      return read(s.getInputStream());
    }
  }

  /** Reads one response: headers, then the body its framing says, not waiting for EOF. */
  static Response read(InputStream in) throws IOException {
    ByteArrayOutputStream head = new ByteArrayOutputStream();
    int matched = 0;
    while (matched < 4) {
      int c = in.read();
      if (c < 0) {
        throw new IOException("no HTTP response (" + head.size() + " bytes)");
      }
      head.write(c);
      matched = (c == (matched % 2 == 0 ? '\r' : '\n')) ? matched + 1 : (c == '\r' ? 1 : 0);
    }
    String[] lines = head.toString(StandardCharsets.ISO_8859_1).trim().split("\r\n");
    int status = Integer.parseInt(lines[0].split(" ")[1]);
    Map<String, String> headers = new LinkedHashMap<>();
    for (int i = 1; i < lines.length; i++) {
      int c = lines[i].indexOf(':');
      headers.put(
          lines[i].substring(0, c).trim().toLowerCase(Locale.ROOT),
          lines[i].substring(c + 1).trim());
    }
    byte[] body;
    if (headers.containsKey("content-length")) {
      body = in.readNBytes(Integer.parseInt(headers.get("content-length")));
    } else if ("chunked".equalsIgnoreCase(headers.get("transfer-encoding"))) {
      body = readChunked(in);
    } else {
      body = in.readAllBytes();
    }
    return new Response(status, headers, body);
  }

  private static byte[] readChunked(InputStream in) throws IOException {
    ByteArrayOutputStream out = new ByteArrayOutputStream();
    while (true) {
      StringBuilder line = new StringBuilder();
      int c;
      while ((c = in.read()) >= 0 && c != '\n') {
        line.append((char) c);
      }
      int size = Integer.parseInt(line.toString().trim().split(";")[0], 16);
      if (size == 0) {
        return out.toByteArray();
      }
      out.writeBytes(in.readNBytes(size));
      in.readNBytes(2);
    }
  }

  static int indexOf(byte[] hay, byte[] needle) {
    outer:
    for (int i = 0; i + needle.length <= hay.length; i++) {
      for (int j = 0; j < needle.length; j++) {
        if (hay[i + j] != needle[j]) {
          continue outer;
        }
      }
      return i;
    }
    return -1;
  }
}
