package org.leversc.fiji.http;

import com.fasterxml.jackson.databind.node.ObjectNode;
import io.javalin.Javalin;
import io.javalin.http.Context;
import io.javalin.http.sse.SseClient;
import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.security.MessageDigest;
import java.security.NoSuchAlgorithmException;
import java.util.Base64;
import java.util.Set;
import java.util.concurrent.CopyOnWriteArraySet;
import java.util.concurrent.Executors;
import java.util.concurrent.ScheduledExecutorService;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicBoolean;
import org.leversc.fiji.figure.Capture;
import org.leversc.fiji.figure.Figure;
import org.leversc.fiji.params.FigureModel;
import org.leversc.fiji.params.FigureState;
import org.leversc.fiji.params.ParamsJson;

/**
 * The figure's browser view (SPEC §8): {@code GET /} serves one static page from the jar, {@code
 * GET /events} pushes the parameter state to it as server-sent events whenever it changes, and
 * {@code GET /frame} draws its frames at the page's size, as coarse previews while the user drags.
 *
 * <p>The page's own HTML is the only thing served without the token and fetch-site checks: it is
 * the same static file for everybody, holds no data and renders nothing, and its CSP lets only
 * loopback pages frame it (a notebook's inline view). Everything it then asks for goes through the
 * server's checks unchanged, with the token as {@code Authorization: Bearer} where one is set.
 */
final class BrowserView implements AutoCloseable {

  /** The most time between comments on an idle event stream. */
  static final long MAX_HEARTBEAT_MS = 4_000;

  /** Events are coalesced: at most one per stream per this many milliseconds. */
  static final long PUSH_INTERVAL_MS = 15;

  private final Figure figure;
  private final byte[] page;
  private final String policy;

  /** The most event streams a figure keeps open at once (pages, tabs, notebooks). */
  static final int MAX_STREAMS = 16;

  private final Set<SseClient> clients = new CopyOnWriteArraySet<>();
  private final AtomicBoolean pushScheduled = new AtomicBoolean();
  private final ScheduledExecutorService pusher =
      Executors.newSingleThreadScheduledExecutor(
          r -> {
            Thread t = new Thread(r, "leversc-push");
            t.setDaemon(true);
            return t;
          });
  private final FigureModel.Listener listener = (before, now, changes) -> schedulePush();

  /**
   * @param figure the figure shown
   * @param idleTimeoutMillis how long the server keeps a connection without traffic: idle event
   *     streams get a comment well within it
   */
  BrowserView(Figure figure, long idleTimeoutMillis) {
    this.figure = figure;
    String script = resource("view.js");
    String style = resource("view.css");
    String html =
        resource("view.html")
            .replace("/*VIEW_CSS*/", style)
            .replace("/*VIEW_JS*/", script)
            .replace("{{TITLE}}", escapeHtml(figure.title()));
    this.page = html.getBytes(StandardCharsets.UTF_8);
    // Only the page's own inline script and style run; it talks to its own origin only; only
    // loopback pages (a notebook's inline view) may frame it.
    this.policy =
        "default-src 'none'; script-src '"
            + hash(script)
            + "'; style-src '"
            + hash(style)
            + "'; img-src 'self' blob: data:; connect-src 'self'; base-uri 'none';"
            + " form-action 'none'; frame-ancestors 'self' http://localhost:* http://127.0.0.1:*"
            + " http://[::1]:*";
    figure.model().addListener(listener);
    long beat = Math.max(50, Math.min(MAX_HEARTBEAT_MS, idleTimeoutMillis / 3));
    pusher.scheduleAtFixedRate(this::heartbeat, beat, beat, TimeUnit.MILLISECONDS);
  }

  /** Registers {@code GET /}, {@code GET /events} and {@code GET /frame}. */
  void register(Javalin app, RouteGuard guard) {
    app.get("/", this::page);
    app.sse("/events", this::subscribe);
    app.get("/frame", guard.guarded(this::frame));
  }

  /** What wraps a route so that running out of memory is answered as JSON. */
  @FunctionalInterface
  interface RouteGuard {
    io.javalin.http.Handler guarded(io.javalin.http.Handler h);
  }

  /**
   * Whether a request is for the page itself ({@code GET /}), which passes without the token and
   * fetch-site checks (the class comment says why).
   */
  static boolean isPage(Context ctx) {
    return "/".equals(ctx.path()) && "GET".equals(ctx.method().name());
  }

  private void page(Context ctx) {
    ctx.header("Content-Security-Policy", policy);
    ctx.header("Cache-Control", "no-store");
    // The first URL may carry the token (?token=…): it never goes out as a referrer.
    ctx.header("Referrer-Policy", "no-referrer");
    ctx.header("X-Content-Type-Options", "nosniff");
    ctx.contentType("text/html; charset=utf-8");
    ctx.header("Content-Length", Integer.toString(page.length));
    ctx.result(page);
  }

  private void subscribe(SseClient client) {
    client.keepAlive();
    // Each open stream holds a connection and a share of every push: a bounded number, the
    // oldest giving way, so a page reloaded many times still gets its own stream.
    while (clients.size() >= MAX_STREAMS) {
      SseClient oldest = clients.iterator().next();
      clients.remove(oldest);
      oldest.close();
    }
    clients.add(client);
    client.onClose(() -> clients.remove(client));
    // Every event goes out on the one pusher thread, so a stream's events never interleave.
    pusher.execute(() -> send(client, stateEvent()));
  }

  private void schedulePush() {
    if (clients.isEmpty() || !pushScheduled.compareAndSet(false, true)) {
      return;
    }
    pusher.schedule(
        () -> {
          pushScheduled.set(false); // a change from here on schedules the next event
          String event;
          try {
            event = stateEvent();
          } catch (RuntimeException e) {
            System.err.println("figure " + figure.number() + ": /events failed: " + e);
            return;
          }
          for (SseClient c : clients) {
            send(c, event);
          }
        },
        PUSH_INTERVAL_MS,
        TimeUnit.MILLISECONDS);
  }

  /** Keeps idle streams open; a failure here must not cancel the schedule (it would stop). */
  private void heartbeat() {
    for (SseClient c : clients) {
      try {
        if (c.terminated()) {
          clients.remove(c);
        } else {
          c.sendComment("alive");
        }
      } catch (RuntimeException e) {
        clients.remove(c); // the page went away
      }
    }
  }

  private void send(SseClient c, String event) {
    try {
      c.sendEvent("state", event);
    } catch (RuntimeException e) {
      clients.remove(c); // the page went away
    }
  }

  /**
   * The state as one event: its version, the three parameter sets and the image (as {@code /info}
   * has it), so the page needs no further request to follow a change.
   */
  private String stateEvent() {
    FigureState s = figure.state();
    ObjectNode o = ParamsJson.object();
    o.put("version", s.version());
    o.put("figure", figure.number());
    o.put("title", figure.title());
    o.set("image", s.volume() == null ? null : FigureServer.imageInfo(figure, s));
    for (String kind : ParamsJson.KINDS) {
      o.set(kind, ParamsJson.read(s, kind));
    }
    return o.toString();
  }

  /**
   * A frame at the page's size: {@code ?width=&height=} (the page's device pixels), {@code
   * &preview=1} while the user drags (drawn as the figure's preview budget sizes it to keep the
   * drag's rate, {@link Figure#previewCapture}, to be scaled up by the page), else the full frame,
   * equal to {@code /screenCap} at that size; PNG either way. {@code X-Leversc-Version} says which
   * state version the frame shows at least.
   */
  private void frame(Context ctx) throws IOException {
    int width = size(ctx, "width");
    int height = size(ctx, "height");
    boolean preview = "1".equals(ctx.queryParam("preview"));
    long version = figure.state().version();
    if (figure.volume() == null) {
      throw new HttpError(409, "no image is shown yet");
    }
    Capture cap;
    ClientConnection client = ClientConnection.of(ctx);
    try {
      if (preview) { // sized by the figure's preview budget, to keep the drag's rate
        cap = figure.previewCapture(width, height, client);
      } else {
        cap = figure.offscreenCap(width, height);
      }
    } catch (IllegalArgumentException e) {
      throw HttpError.badRequest(e.getMessage());
    } catch (java.util.concurrent.CancellationException e) {
      throw new HttpError(408, "the page went away before its frame was drawn");
    }
    client.closeIfPipelined(ctx); // as /screenCap: the next request's bytes may have been read
    if (!cap.complete()) {
      ctx.header("X-Leversc-Complete", "false");
    }
    ctx.header("X-Leversc-Version", Long.toString(version));
    ctx.header("Cache-Control", "no-store");
    // PNG for previews too: the project's encoder takes less than half of ImageIO's JPEG time.
    byte[] body = cap.frame().png();
    ctx.contentType("image/png");
    ctx.header("Content-Length", Integer.toString(body.length));
    ctx.result(body);
  }

  private static int size(Context ctx, String name) {
    String v = ctx.queryParam(name);
    if (v == null) {
      throw HttpError.badRequest("query parameter " + name + " is required");
    }
    int n;
    try {
      n = Integer.parseInt(v.trim());
    } catch (NumberFormatException e) {
      throw HttpError.badRequest(name + " must be an integer, got \"" + v + "\"");
    }
    if (n < 1 || n > Figure.MAX_CAPTURE_SIZE) {
      throw HttpError.badRequest(name + " must be in 1…" + Figure.MAX_CAPTURE_SIZE + ", got " + n);
    }
    return n;
  }

  private static String resource(String name) {
    try (InputStream in = BrowserView.class.getResourceAsStream("/web/" + name)) {
      if (in == null) {
        throw new IllegalStateException("the browser view's " + name + " is missing from the jar");
      }
      return new String(in.readAllBytes(), StandardCharsets.UTF_8);
    } catch (IOException e) {
      throw new UncheckedIOException(e);
    }
  }

  private static String hash(String text) {
    try {
      byte[] d = MessageDigest.getInstance("SHA-256").digest(text.getBytes(StandardCharsets.UTF_8));
      return "sha256-" + Base64.getEncoder().encodeToString(d);
    } catch (NoSuchAlgorithmException e) {
      throw new IllegalStateException(e);
    }
  }

  private static String escapeHtml(String s) {
    return s.replace("&", "&amp;")
        .replace("<", "&lt;")
        .replace(">", "&gt;")
        .replace("\"", "&quot;");
  }

  @Override
  public void close() {
    figure.model().removeListener(listener);
    pusher.shutdownNow();
    for (SseClient c : clients) {
      c.close();
    }
    clients.clear();
  }
}
