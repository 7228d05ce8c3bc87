package org.leversc.fiji.http;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.IOException;
import java.util.concurrent.Semaphore;
import org.leversc.fiji.figure.Figure;
import org.leversc.fiji.figure.MultiResolutionShower;
import org.leversc.fiji.params.FigureState;
import org.leversc.fiji.volume.Volume;
import org.leversc.fiji.volume.multires.MultiResolutionSource;

/**
 * {@code POST /open} (SPEC §2a): {@code {"path": "<directory or URL>"}} checked against the
 * figure's {@link OpenPolicy}, opened as a multiresolution source and shown; the answer is the new
 * {@code /info} image, as {@code /loadfig} answers. Where anything fails the image shown stays. One
 * open runs at a time per figure (opening reads metadata, possibly over the network).
 */
final class OpenRequest {

  /** Opens a checked location as a source ({@code Sources::open}; tests give a fake). */
  @FunctionalInterface
  interface Opener {
    MultiResolutionSource open(String location) throws IOException;
  }

  private final Figure figure;
  private final OpenPolicy policy;
  private final Opener opener;
  private final MultiResolutionShower shower;
  private final Semaphore running = new Semaphore(1);

  OpenRequest(Figure figure, OpenPolicy policy, Opener opener, MultiResolutionShower shower) {
    this.figure = figure;
    this.policy = policy;
    this.opener = opener;
    this.shower = shower;
  }

  /** The requested path or URL of a body. */
  static String path(JsonNode body) {
    if (!body.isObject()) {
      throw HttpError.badRequest("body must be a JSON object {\"path\": \"<directory or URL>\"}");
    }
    JsonNode p = body.get("path");
    if (p == null || !p.isTextual()) {
      throw HttpError.badRequest("path must be a string (a directory or an http(s) URL), got " + p);
    }
    return p.asText();
  }

  /** Opens and shows what the body names; answers the new /info image. */
  ObjectNode open(JsonNode body) {
    String location = policy.check(path(body));
    if (!running.tryAcquire()) {
      throw new HttpError(503, "figure " + figure.number() + " is opening another image already");
    }
    try {
      MultiResolutionSource source;
      try {
        source = opener.open(location);
      } catch (IOException | RuntimeException e) {
        throw new HttpError(422, "cannot open " + location + ": " + e.getMessage());
      }
      Volume v;
      try {
        v = shower.show(figure, source, new FigureState.ImageLink(source.title(), source));
      } catch (UnsupportedOperationException e) {
        source.close();
        throw new HttpError(501, e.getMessage());
      } catch (IllegalArgumentException e) {
        source.close();
        throw HttpError.badRequest("cannot show " + location + ": " + e.getMessage());
      } catch (RuntimeException | Error e) {
        source.close();
        throw e;
      }
      // The levels of the image as the figure shows it (which may add coarser levels than the
      // source has), unless another image replaced it meanwhile.
      FigureState now = figure.state();
      return now.link().source() == source
          ? FigureServer.imageInfo(figure, now)
          : FigureServer.imageInfo(v, source.resolutionLevels());
    } finally {
      running.release();
    }
  }
}
