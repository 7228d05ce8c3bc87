package org.leversc.fiji.http;

import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.JsonNodeFactory;
import com.fasterxml.jackson.databind.node.ObjectNode;
import io.javalin.Javalin;
import io.javalin.http.Context;
import io.javalin.http.Handler;
import io.javalin.http.HttpResponseException;
import io.javalin.util.JavalinBindException;
import java.io.IOException;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import org.eclipse.jetty.http.BadMessageException;
import org.leversc.fiji.Version;
import org.leversc.fiji.figure.Capture;
import org.leversc.fiji.figure.Figure;
import org.leversc.fiji.figure.FigureBusyException;
import org.leversc.fiji.figure.MultiResolutionShower;
import org.leversc.fiji.figure.PickResult;
import org.leversc.fiji.params.FigureState;
import org.leversc.fiji.params.ImageLevels;
import org.leversc.fiji.params.InvalidParameterException;
import org.leversc.fiji.params.ParamsJson;
import org.leversc.fiji.render.DrawingUnavailableException;
import org.leversc.fiji.render.Frame;
import org.leversc.fiji.volume.ChannelInfo;
import org.leversc.fiji.volume.Volume;
import org.leversc.fiji.volume.multires.CacheBudgets;
import org.leversc.fiji.volume.zarr.ZarrAccess;

/**
 * Serves one figure over HTTP on the loopback interface (SPEC §6): parameters, image upload, frame
 * capture and picking. Requests from foreign hosts or origins are refused; no CORS headers are
 * sent; bodies over the limits are refused before they are read.
 */
public final class FigureServer implements AutoCloseable {

  /** Figure N listens on BASE_PORT + N. */
  public static final int BASE_PORT = 3000;

  /** Names the fields a parameter POST accepted but ignored (SPEC §5), comma-separated. */
  public static final String IGNORED_HEADER = "X-Leversc-Ignored";

  /** How long /drawComplete waits for an outstanding frame before answering false. */
  static final long DRAW_COMPLETE_WAIT_MS = 250;

  private final Figure figure;

  /** Memory that unfinished uploads may hold (SPEC §6). */
  private final UploadBudget uploads = UploadBudget.ofHeapShare();

  private final ServerOptions options;
  private final RequestBodies bodies;
  private final OpenRequest opens;
  private final BrowserView browser;
  private final Javalin app;
  private final int port;

  /** "METHOD /path" of every route registered, in order (the API reference test reads it). */
  private final List<String> routeList = new CopyOnWriteArrayList<>();

  private FigureServer(
      Figure figure,
      ServerOptions options,
      int requestedPort,
      MultiResolutionShower shower,
      OpenRequest.Opener opener) {
    this.figure = figure;
    this.options = options;
    this.bodies = new RequestBodies(options.maxConcurrentBodies());
    this.opens = new OpenRequest(figure, options.openPolicy(), opener, shower);
    this.browser = new BrowserView(figure, options.bodyIdleTimeoutMillis());
    this.app =
        Javalin.create(
            config -> {
              config.showJavalinBanner = false;
              config.events.handlerAdded(
                  h -> {
                    if (h.getHttpMethod().isHttpMethod()) {
                      routeList.add(h.getHttpMethod() + " " + h.getPath());
                    }
                  });
              config.events.wsHandlerAdded(h -> routeList.add("WS " + h.getPath()));
              config.http.maxRequestSize = options.maxJsonBytes();
              config.http.prefer405over404 = true;
              config.startupWatcherEnabled = false;
              // Loopback only: compressing costs both ends CPU and saves no time (PNG is
              // compressed already, raw frames are for speed), and every length stays exact.
              config.http.disableCompression();
              // Run the checks as soon as the headers arrive, so that an oversized or foreign
              // request is refused without waiting for its body.
              config.jetty.modifyHttpConfiguration(
                  h -> {
                    h.setDelayDispatchUntilContent(false);
                    // A blocked read gives up after this long without a byte (408); with the
                    // bound on bodies read at once and their least rate (MinRateInputStream),
                    // slow senders cannot hold the threads others need.
                    h.setIdleTimeout(options.bodyIdleTimeoutMillis());
                  });
              // Errors Jetty answers itself (bad request lines, 414, 431, …) are JSON too.
              config.jetty.modifyServer(server -> server.setErrorHandler(new JsonErrorHandler()));
              config.jetty.modifyServletContextHandler(
                  handler -> handler.setErrorHandler(new JsonErrorHandler()));
            });
    routes();
    try {
      app.start("127.0.0.1", requestedPort);
    } catch (JavalinBindException e) {
      app.stop();
      browser.close();
      throw new IllegalStateException(
          "port "
              + requestedPort
              + " is in use: is another viewer already serving figure "
              + (requestedPort - BASE_PORT)
              + "?",
          e);
    }
    this.port = app.port();
  }

  /**
   * Starts serving a figure.
   *
   * @param port the port, or 0 for any free one (tests)
   * @throws IllegalStateException where the port is taken
   */
  public static FigureServer start(Figure figure, int port, ServerOptions options) {
    return start(figure, port, options, MultiResolutionShower.standard(CacheBudgets.defaults()));
  }

  /**
   * Starts serving a figure whose {@code POST /open} shows sources with {@code shower} (carrying
   * the figure's cache budgets).
   */
  public static FigureServer start(
      Figure figure, int port, ServerOptions options, MultiResolutionShower shower) {
    // Every file and URL the reader touches is checked against the policy, not only the one named.
    ZarrAccess access = options.openPolicy().access();
    return start(figure, port, options, shower, OpenRequest.Opener.zarr(access));
  }

  /**
   * As {@link #start(Figure, int, ServerOptions, MultiResolutionShower)}, opening with {@code
   * opener} (tests).
   */
  static FigureServer start(
      Figure figure,
      int port,
      ServerOptions options,
      MultiResolutionShower shower,
      OpenRequest.Opener opener) {
    return new FigureServer(figure, options, port, shower, opener);
  }

  /** The port listened on. */
  public int port() {
    return port;
  }

  /** Bytes that unfinished uploads hold now; tests wait on it to know a stalled upload was read. */
  long uploadBytesHeld() {
    return uploads.held();
  }

  /** Uploads whose bodies are being read now; tests wait on it to know the lane is full. */
  int uploadsReading() {
    return bodies.uploadsReading();
  }

  /** JSON bodies being read now; tests wait on it to know that lane is full. */
  int jsonBodiesReading() {
    return bodies.jsonBodiesReading();
  }

  public Figure figure() {
    return figure;
  }

  /** "METHOD /path" of every route this server answers ("WS /path" for a websocket). */
  List<String> registeredRoutes() {
    return List.copyOf(routeList);
  }

  private void routes() {
    app.before(this::checkAccess);
    app.get("/info", guarded(ctx -> json(ctx, info())));
    app.post("/loadfig", guarded(this::loadfig));
    app.post("/open", guarded(ctx -> json(ctx, opens.open(body(ctx)))));
    for (String kind : ParamsJson.KINDS) {
      parameterRoutes(kind);
    }
    app.get(
        "/drawComplete",
        guarded(
            ctx ->
                json(
                    ctx,
                    JsonNodeFactory.instance.booleanNode(
                        figure.drawComplete(DRAW_COMPLETE_WAIT_MS)))));
    app.get("/screenCap", guarded(this::screenCap));
    app.get("/pick", guarded(this::pick));
    browser.register(app, this::guarded);

    app.exception(HttpError.class, (e, ctx) -> error(ctx, e.status(), e.getMessage()));
    app.exception(InvalidParameterException.class, (e, ctx) -> error(ctx, 400, e.getMessage()));
    app.exception(
        FigureBusyException.class,
        (e, ctx) -> {
          ctx.header("Retry-After", "1");
          error(ctx, 503, e.getMessage());
        });
    app.exception(
        DrawingUnavailableException.class,
        (e, ctx) -> {
          // The machine's, not the request's: no Retry-After (waiting a second does not bring a
          // display back); the message names the cause and what to do.
          System.err.println(
              "figure " + figure.number() + ": " + ctx.path() + ": " + e.getMessage());
          unavailable(ctx, e.getMessage());
        });
    app.exception(
        HttpResponseException.class, (e, ctx) -> error(ctx, e.getStatus(), e.getMessage()));
    app.exception(
        BadMessageException.class,
        (e, ctx) -> error(ctx, e.getCode(), RequestBodies.unreadable(e).getMessage()));
    app.exception(
        Exception.class,
        (e, ctx) -> {
          System.err.println("figure " + figure.number() + ": " + ctx.path() + " failed: " + e);
          error(ctx, 500, "internal error: " + e);
        });
    app.error(404, ctx -> errorIfEmpty(ctx, "no such endpoint: " + ctx.path()));
    app.error(405, ctx -> errorIfEmpty(ctx, ctx.method() + " is not allowed on " + ctx.path()));
  }

  /** GET answers the set; POST applies a (partial) update, then answers the whole set. */
  private void parameterRoutes(String kind) {
    app.get("/" + kind, guarded(ctx -> json(ctx, ParamsJson.read(figure.state(), kind))));
    app.post(
        "/" + kind,
        guarded(
            ctx -> {
              JsonNode update = body(ctx);
              FigureState now = figure.model().update(s -> ParamsJson.merge(s, kind, update));
              // Accepted, but a typo must show (SPEC §5): the header and the log name them.
              List<String> ignored = ParamsJson.ignoredFields(now, kind, update);
              if (!ignored.isEmpty()) {
                ctx.header(IGNORED_HEADER, String.join(", ", ignored));
                figure.note("POST /" + kind + " ignored unknown fields: " + ignored);
              }
              json(ctx, ParamsJson.read(now, kind));
            }));
  }

  /**
   * A route whose running out of memory is answered as JSON (Javalin maps exceptions, not errors,
   * and would answer an empty 500); the image shown stays, since nothing is replaced before a new
   * image is whole.
   */
  private Handler guarded(Handler h) {
    return ctx -> {
      try {
        h.handle(ctx);
      } catch (OutOfMemoryError e) {
        System.err.println("figure " + figure.number() + ": " + ctx.path() + " ran out of memory");
        throw new HttpError(
            500, "the viewer ran out of memory serving " + ctx.path() + ": " + e.getMessage());
      }
    };
  }

  /** Host, Origin, fetch site, token and size checks, in that order, before any route runs. */
  private void checkAccess(Context ctx) {
    String host = ctx.header("Host");
    if (!LoopbackAccess.isLoopbackHost(host)) {
      throw new HttpError(403, "requests must be addressed to localhost, got Host " + host);
    }
    String origin = ctx.header("Origin");
    if (origin != null && !LoopbackAccess.isLoopbackOrigin(origin)) {
      throw new HttpError(403, "cross-origin requests are refused (Origin " + origin + ")");
    }
    String site = ctx.header("Sec-Fetch-Site");
    if (BrowserView.isPage(ctx)) {
      return; // the browser view's static page: see BrowserView
    }
    if (LoopbackAccess.isFromAnotherSite(site)) {
      throw new HttpError(
          403, "requests made by another site's page are refused (Sec-Fetch-Site " + site + ")");
    }
    if (options.token() != null) {
      if (!LoopbackAccess.carriesToken(ctx.header("Authorization"), options.token())) {
        throw new HttpError(
            401,
            "this viewer requires Authorization: Bearer <" + ServerOptions.TOKEN_VARIABLE + ">");
      }
    }
    long length = ctx.req().getContentLengthLong();
    long max = "/loadfig".equals(ctx.path()) ? options.maxUploadBytes() : options.maxJsonBytes();
    if (length > max) {
      throw new HttpError(
          413, "request body of " + length + " bytes exceeds the limit of " + max + " bytes");
    }
  }

  /** A JSON body, read under a permit and the cap, and parsed strictly (one value). */
  private JsonNode body(Context ctx) {
    long declared = ctx.req().getContentLengthLong();
    if (declared == 0) {
      throw HttpError.badRequest("empty body: a JSON value is required");
    }
    byte[] bytes;
    try (RequestBodies.Permit p = bodies.enterJson()) {
      bytes = RequestBodies.readCapped(body(ctx, Long.MAX_VALUE), declared, options.maxJsonBytes());
    }
    return RequestBodies.parseJson(bytes);
  }

  /** The body as a stream, refused (413) past {@code max} bytes or (408) when it arrives slowly. */
  private InputStream body(Context ctx, long max) {
    try {
      return new LimitedInputStream(
          new MinRateInputStream(ctx.req().getInputStream(), options.minBodyBytesPerSecond()), max);
    } catch (IOException e) {
      throw RequestBodies.unreadable(e);
    }
  }

  private ObjectNode info() {
    ObjectNode o = ParamsJson.object();
    o.put("name", Version.NAME);
    o.put("version", Version.version());
    o.put("figure", figure.number());
    o.put("title", figure.title());
    o.put("port", port);
    o.put("renderer", figure.rendererDescription());
    o.put("pid", ProcessHandle.current().pid());
    o.put("window", figure.windowShown()); // SPEC §9: whether a viewer window shows it
    FigureState s = figure.state();
    Volume v = s.volume();
    o.set("image", v == null ? null : imageInfo(figure, s));
    return o;
  }

  /**
   * The {@code /info} image of the image a state shows: for a multiresolution image also {@code
   * OutOfCore}, {@code PreviewFilled} and, where bricks could not be read, {@code Errors} saying
   * which.
   */
  static ObjectNode imageInfo(Figure figure, FigureState s) {
    ObjectNode image = imageInfo(s.volume(), ImageLevels.of(s));
    if (s.isMultiResolution()) {
      image.put("OutOfCore", true);
      image.put("PreviewFilled", figure.previewFilled(s)); // < 1 while it fills behind
      String errors = figure.brickErrors(s); // a corrupt or unreadable chunk
      if (errors != null) {
        image.put("Errors", errors);
      }
    }
    return image;
  }

  /**
   * The {@code /info} image of a volume whose resolution levels are {@code levels} ([X, Y, Z] each,
   * finest first; for an in-core image the original grid alone).
   */
  static ObjectNode imageInfo(Volume v, java.util.List<int[]> levels) {
    ObjectNode img = ParamsJson.object();
    ArrayNode dims = img.putArray("Dimensions");
    for (int d : v.sourceGeometry().dims()) {
      dims.add(d);
    }
    img.put("NumberOfChannels", v.channels());
    ArrayNode names = img.putArray("ChannelNames");
    for (ChannelInfo c : v.channelInfo()) {
      names.add(c.name());
    }
    ArrayNode size = img.putArray("PixelPhysicalSize");
    for (double s : v.sourceGeometry().voxelSize()) {
      size.add(s);
    }
    img.put("PhysicalUnit", v.unit());
    img.put("NumberOfFrames", v.frames());
    if (v.isDownsampled()) {
      ArrayNode stored = img.putArray("StoredDimensions");
      for (int d : v.geometry().dims()) {
        stored.add(d);
      }
    }
    img.put("StoredBits", v.bitDepth());
    ArrayNode ranges = img.putArray("ValueRange");
    ArrayNode exact = img.putArray("ExactValues");
    for (ChannelInfo c : v.channelInfo()) {
      ranges.addArray().add(c.min()).add(c.max());
      exact.add(c.exact());
    }
    if (v.note() != null) {
      img.put("Note", v.note());
    }
    ArrayNode lv = img.putArray("ResolutionLevels");
    for (int[] d : levels) {
      lv.addArray().add(d[0]).add(d[1]).add(d[2]);
    }
    return img;
  }

  private void loadfig(Context ctx) throws IOException {
    long length = ctx.req().getContentLengthLong();
    String time = ctx.queryParam("time");
    int t = time == null ? -1 : intParam("time", time);
    if (time != null && t < 0) {
      throw HttpError.badRequest("time must be ≥ 0, got " + t);
    }
    InputStream in = body(ctx, options.maxUploadBytes());
    Volume v;
    try (UploadBudget.Lease lease = uploads.lease()) {
      LoadfigRequest.Upload up;
      try (RequestBodies.Permit p = bodies.enterUpload()) {
        up =
            LoadfigRequest.read(
                in, ctx.contentType(), length, options.maxUploadBytes(), lease, time != null);
      } catch (IOException e) {
        throw RequestBodies.unreadable(e);
      }
      try {
        v =
            time == null
                ? figure.show(up.source())
                : figure.showTimePoint(up.source(), t, up.frames());
      } catch (IllegalArgumentException e) {
        throw HttpError.badRequest(e.getMessage());
      }
    }
    json(ctx, imageInfo(v, java.util.List.of(v.sourceGeometry().dims())));
  }

  private void screenCap(Context ctx) throws IOException {
    String format = ctx.queryParam("format");
    if (format != null && !format.equals("png") && !format.equals("rgb")) {
      throw HttpError.badRequest("format must be png or rgb, got \"" + format + "\"");
    }
    String w = ctx.queryParam("width");
    String h = ctx.queryParam("height");
    Capture cap;
    if (w == null && h == null) {
      cap = figure.screenCap();
    } else {
      int width = intParam("width", w == null ? Integer.toString(figure.viewWidth()) : w);
      int height = intParam("height", h == null ? Integer.toString(figure.viewHeight()) : h);
      ClientConnection client = ClientConnection.of(ctx);
      try {
        cap = figure.screenCap(width, height, client);
      } catch (IllegalArgumentException e) {
        throw HttpError.badRequest(e.getMessage());
      } catch (java.util.concurrent.CancellationException e) {
        throw new HttpError(408, "the client went away before its capture was drawn");
      }
      client.closeIfPipelined(ctx);
    }
    // Complete means what /drawComplete means: every brick the frame needs was drawn or cannot be
    // read (drawn from a coarser level; /info names them); false for a preview answered because
    // bricks did not all arrive in time (§2a). Sent either way, so that a client need not assume.
    ctx.header("X-Leversc-Complete", Boolean.toString(cap.complete()));
    Frame f = cap.frame();
    if ("rgb".equals(format)) {
      // Raw pixels for scripts: rows top-down, 3 bytes a pixel, no encoding cost.
      byte[] rgb = new byte[f.width() * f.height() * 3];
      int[] px = f.rgb();
      for (int i = 0; i < px.length; i++) {
        rgb[3 * i] = (byte) (px[i] >> 16);
        rgb[3 * i + 1] = (byte) (px[i] >> 8);
        rgb[3 * i + 2] = (byte) px[i];
      }
      ctx.header("X-Frame-Width", Integer.toString(f.width()));
      ctx.header("X-Frame-Height", Integer.toString(f.height()));
      binary(ctx, "application/octet-stream", rgb);
      return;
    }
    binary(ctx, "image/png", f.png());
  }

  /** A binary body with its length declared, so it goes out in one piece rather than chunked. */
  private static void binary(Context ctx, String type, byte[] body) {
    ctx.contentType(type);
    ctx.header("Content-Length", Integer.toString(body.length));
    ctx.result(body);
  }

  private static int intParam(String name, String value) {
    try {
      return Integer.parseInt(value.trim());
    } catch (NumberFormatException e) {
      throw HttpError.badRequest(name + " must be an integer, got \"" + value + "\"");
    }
  }

  private static double numberParam(String name, String value) {
    if (value == null) {
      throw HttpError.badRequest("query parameter " + name + " is required");
    }
    try {
      double d = Double.parseDouble(value.trim());
      if (!Double.isFinite(d)) {
        throw new NumberFormatException();
      }
      return d;
    } catch (NumberFormatException e) {
      throw HttpError.badRequest(name + " must be a number, got \"" + value + "\"");
    }
  }

  private void pick(Context ctx) throws JsonProcessingException {
    double x = numberParam("x", ctx.queryParam("x"));
    double y = numberParam("y", ctx.queryParam("y"));
    // A browser view picks in its own frame's size (?width=&height=), not the window's.
    String pw = ctx.queryParam("width");
    String ph = ctx.queryParam("height");
    boolean sized = pw != null || ph != null;
    int w = pw == null ? figure.viewWidth() : intParam("width", pw);
    int h = ph == null ? figure.viewHeight() : intParam("height", ph);
    if (w < 1 || h < 1 || w > Figure.MAX_CAPTURE_SIZE || h > Figure.MAX_CAPTURE_SIZE) {
      throw HttpError.badRequest(
          "width and height must be in 1…" + Figure.MAX_CAPTURE_SIZE + ", got " + w + "×" + h);
    }
    if (x < 0 || x >= w || y < 0 || y >= h) {
      throw HttpError.badRequest(
          "pixel (" + x + ", " + y + ") is outside the " + w + "×" + h + " render area");
    }
    PickResult p = sized ? figure.pick(w, h, x, y) : figure.pick(x, y);
    if (p == null) {
      throw new HttpError(409, "no image is shown yet: POST /loadfig first");
    }
    ObjectNode o = ParamsJson.object();
    if (p.voxel() == null) {
      o.putNull("voxel");
      o.putNull("position");
    } else {
      ArrayNode vox = o.putArray("voxel");
      for (int c : p.voxel()) {
        vox.add(c);
      }
      ArrayNode pos = o.putArray("position");
      for (double c : p.position()) {
        pos.add(c);
      }
    }
    o.put("inside", p.inside());
    if (p.values() == null) {
      o.putNull("values");
    } else {
      ArrayNode vals = o.putArray("values");
      for (double c : p.values()) {
        vals.add(c);
      }
    }
    if (p.raw() == null) {
      o.putNull("raw");
    } else {
      ArrayNode raw = o.putArray("raw");
      for (double c : p.raw()) {
        if (c == Math.rint(c) && Math.abs(c) < 1e15) {
          raw.add((long) c); // integer data reads back as integers
        } else {
          raw.add(c);
        }
      }
    }
    o.put("time", p.time());
    if (p.failed() != null) {
      o.put("failed", p.failed()); // values from the coarsest level, as the frame draws them
    }
    json(ctx, o);
  }

  private static void json(Context ctx, JsonNode node) throws JsonProcessingException {
    ctx.contentType("application/json").result(ParamsJson.bytes(node));
  }

  private static void error(Context ctx, int status, String message) {
    ObjectNode o = ParamsJson.object();
    o.put("error", message);
    ctx.status(status).contentType("application/json");
    if (status == 401) {
      ctx.header("WWW-Authenticate", "Bearer realm=\"leversc\"");
    }
    if (status == 503) {
      ctx.header("Retry-After", "1");
    }
    if (status == 413 || status == 408 || status == 503) {
      // The body was refused unread (or stopped arriving): answer at once and close, as the
      // server would otherwise wait for it.
      ctx.header("Connection", "close");
      try {
        ctx.res().getOutputStream().write(o.toString().getBytes(StandardCharsets.UTF_8));
        ctx.res().flushBuffer();
      } catch (IOException e) {
        // the client went away; nothing to answer
      }
      return;
    }
    ctx.result(o.toString());
  }

  /** 503 for what this machine cannot do now (drawing), unlike busy: no retry hint, kept open. */
  private static void unavailable(Context ctx, String message) {
    ObjectNode o = ParamsJson.object();
    o.put("error", message);
    ctx.status(503).contentType("application/json").result(o.toString());
  }

  private static void errorIfEmpty(Context ctx, String message) {
    String current = ctx.result();
    if (current == null || !current.startsWith("{\"error\"")) {
      error(ctx, ctx.statusCode(), message);
    }
  }

  @Override
  public void close() {
    browser.close();
    app.stop();
  }
}
