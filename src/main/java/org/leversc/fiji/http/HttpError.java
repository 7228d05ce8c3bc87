package org.leversc.fiji.http;

/** A request refused with a status and a message; answered as {@code {"error": message}}. */
public final class HttpError extends RuntimeException {

  private final int status;

  public HttpError(int status, String message) {
    super(message);
    this.status = status;
  }

  public int status() {
    return status;
  }

  static HttpError badRequest(String message) {
    return new HttpError(400, message);
  }
}
