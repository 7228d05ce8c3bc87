package org.leversc.fiji.http;

import com.fasterxml.jackson.databind.node.ObjectNode;
import jakarta.servlet.http.HttpServletRequest;
import jakarta.servlet.http.HttpServletResponse;
import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.charset.StandardCharsets;
import org.eclipse.jetty.http.HttpFields;
import org.eclipse.jetty.http.HttpHeader;
import org.eclipse.jetty.http.HttpStatus;
import org.eclipse.jetty.server.Request;
import org.eclipse.jetty.server.handler.ErrorHandler;
import org.leversc.fiji.params.ParamsJson;

/**
 * Jetty's own errors as {@code {"error": "…"}} (SPEC §6: every error is JSON): requests Jetty
 * refuses before any route sees them (a malformed request line 400, a URI too long 414, headers too
 * large 431) and anything the servlet layer answers itself.
 */
final class JsonErrorHandler extends ErrorHandler {

  /** The error body for a status and Jetty's reason. */
  static byte[] body(int status, String reason) {
    ObjectNode o = ParamsJson.object();
    String text = HttpStatus.getMessage(status);
    o.put("error", reason == null || reason.isBlank() ? text : text + ": " + reason);
    return o.toString().getBytes(StandardCharsets.UTF_8);
  }

  @Override
  public ByteBuffer badMessageError(int status, String reason, HttpFields.Mutable fields) {
    fields.put(HttpHeader.CONTENT_TYPE, "application/json");
    return ByteBuffer.wrap(body(status, reason));
  }

  @Override
  protected void generateAcceptableResponse(
      Request baseRequest,
      HttpServletRequest request,
      HttpServletResponse response,
      int code,
      String message)
      throws IOException {
    baseRequest.setHandled(true);
    byte[] b = body(code, message);
    response.setContentType("application/json");
    response.setContentLength(b.length);
    response.getOutputStream().write(b);
  }
}
