package org.leversc.fiji.http;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.IOException;
import java.time.Duration;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.Semaphore;
import java.util.concurrent.SynchronousQueue;
import java.util.concurrent.ThreadPoolExecutor;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.TimeoutException;
import org.leversc.fiji.DaemonThreads;
import org.leversc.fiji.figure.Figure;
import org.leversc.fiji.figure.MultiResolutionShower;
import org.leversc.fiji.params.FigureState;
import org.leversc.fiji.volume.Volume;
import org.leversc.fiji.volume.multires.MultiResolutionSource;
import org.leversc.fiji.volume.zarr.FetchBudget;
import org.leversc.fiji.volume.zarr.OmeZarrSource;
import org.leversc.fiji.volume.zarr.ZarrAccess;

/**
 * {@code POST /open} (SPEC §2a): {@code {"path": "<directory or URL>"}} checked against the
 * figure's {@link OpenPolicy}, opened as a multiresolution source and shown; the answer is the new
 * {@code /info} image, as {@code /loadfig} answers. Where anything fails the image shown stays.
 *
 * <p>Opening reads metadata, possibly over the network, so it runs on a worker of its own and the
 * request waits for it a bounded time ({@link #DEADLINE}; past it the answer is 422 and the open,
 * whenever it ends, is not shown: that is decided again as the figure would take the image, after
 * all of its reading, atomically with the request giving up). A later request supersedes an earlier
 * one still under way: the earlier answers 409 at once and its image is never shown; the latest one
 * wins. At most {@link #MAX_OPENS} opens run at once (a stuck one holds its worker), beyond that
 * the answer is 503.
 *
 * <p>Each open fetches under a {@link FetchBudget} of its own: at most the policy's {@link
 * OpenPolicy#urlOpenBytes()} over all its requests, and nothing past its deadline. Past the bytes
 * the answer is 422 naming the budget; an open that is superseded or abandoned has its budget
 * cancelled, so its fetches stop (those in flight aborted) rather than run on unseen. Once the
 * image is read, just before it is shown ({@link MultiResolutionSource#finishOpen()}), the budget
 * is released: the reads while it is viewed are bounded per request. A preview filled in the
 * background after that reads a whole level; the open checks that level's bytes against the budget
 * first ({@link MultiResolutionSource#checkWholeLevelRead}).
 */
final class OpenRequest {

  /** How long a request waits for its open to be shown. */
  static final Duration DEADLINE = Duration.ofSeconds(120);

  /** How many opens may run at once, superseded ones included. */
  static final int MAX_OPENS = 4;

  /** Opens a checked location as a source ({@code Sources::open}; tests give a fake). */
  @FunctionalInterface
  interface Opener {
    MultiResolutionSource open(String location) throws IOException;

    /** Opens a location, fetching under {@code budget}; by default the budget is not used. */
    default MultiResolutionSource open(String location, FetchBudget budget) throws IOException {
      return open(location);
    }

    /** The OME-Zarr reader, reading what {@code access} allows, each open under its budget. */
    static Opener zarr(ZarrAccess access) {
      return new Opener() {
        @Override
        public MultiResolutionSource open(String location) throws IOException {
          return OmeZarrSource.open(location, access);
        }

        @Override
        public MultiResolutionSource open(String location, FetchBudget budget) throws IOException {
          return OmeZarrSource.open(location, access.withBudget(budget));
        }
      };
    }
  }

  /** How a user changes the byte budget, as the refusal says. */
  static final String BUDGET_HINT = "the viewer's --open-url-bytes=SIZE";

  private final Figure figure;
  private final OpenPolicy policy;
  private final Opener opener;
  private final MultiResolutionShower shower;
  private final Duration deadline;
  private final Semaphore running = new Semaphore(MAX_OPENS);
  private final ThreadPoolExecutor workers;
  private final Object showing = new Object();

  /** The latest request's number, and its answer (guarded by this). */
  private long generation;

  /** The generation of the open the figure took last (held: this). */
  private long shownGeneration = -1;

  private CompletableFuture<ObjectNode> pending;

  private FetchBudget pendingBudget;

  OpenRequest(Figure figure, OpenPolicy policy, Opener opener, MultiResolutionShower shower) {
    this(figure, policy, opener, shower, DEADLINE);
  }

  OpenRequest(
      Figure figure,
      OpenPolicy policy,
      Opener opener,
      MultiResolutionShower shower,
      Duration deadline) {
    this.figure = figure;
    this.policy = policy;
    this.opener = opener;
    this.shower = shower;
    this.deadline = deadline;
    this.workers =
        new ThreadPoolExecutor(
            0,
            MAX_OPENS,
            30,
            TimeUnit.SECONDS,
            new SynchronousQueue<>(),
            DaemonThreads.named("figure " + figure.number() + " /open"));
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
      throw new HttpError(
          503,
          "figure "
              + figure.number()
              + " is opening "
              + MAX_OPENS
              + " images already; send this one again when one is done");
    }
    CompletableFuture<ObjectNode> answer = new CompletableFuture<>();
    FetchBudget budget = new FetchBudget(policy.urlOpenBytes(), deadline, BUDGET_HINT);
    long mine;
    synchronized (this) {
      mine = ++generation;
      if (pending != null) {
        if (shownGeneration != mine - 1) { // one shown already is answered as shown
          pending.completeExceptionally(
              new HttpError(409, "superseded by a later /open; this image is not shown"));
        }
        pendingBudget.cancel("superseded by a later /open");
      }
      pending = answer;
      pendingBudget = budget;
    }
    try {
      workers.execute(() -> run(location, mine, answer, budget));
    } catch (RuntimeException e) {
      running.release();
      throw new HttpError(503, "figure " + figure.number() + " cannot start an open now: " + e);
    }
    try {
      return answer.get(deadline.toMillis(), TimeUnit.MILLISECONDS);
    } catch (TimeoutException e) {
      if (!abandon(mine)) {
        return shownAnswer(answer); // shown as the deadline passed: the rest is quick
      }
      throw new HttpError(
          422,
          "opening "
              + location
              + " did not finish within "
              + deadline.toSeconds()
              + " s; it is not shown");
    } catch (InterruptedException e) {
      abandon(mine);
      Thread.currentThread().interrupt();
      throw new HttpError(503, "interrupted while opening " + location);
    } catch (ExecutionException e) {
      Throwable cause = e.getCause();
      if (cause instanceof RuntimeException r) {
        throw r;
      }
      if (cause instanceof Error err) {
        throw err;
      }
      throw new IllegalStateException(cause);
    }
  }

  /**
   * Makes an open no longer current, so it is not shown whenever it ends; false where it was shown
   * already (the figure took it), so the request answers it after all.
   */
  private synchronized boolean abandon(long mine) {
    if (shownGeneration == mine) {
      return false;
    }
    if (generation == mine) {
      generation++;
      pending = null;
      pendingBudget.cancel("the request gave up waiting for the open");
      pendingBudget = null;
    }
    return true;
  }

  /** The answer of an open the figure took already. */
  private static ObjectNode shownAnswer(CompletableFuture<ObjectNode> answer) {
    try {
      return answer.get();
    } catch (InterruptedException e) {
      Thread.currentThread().interrupt();
      throw new HttpError(503, "interrupted while answering an open that is shown");
    } catch (ExecutionException e) {
      throw e.getCause() instanceof RuntimeException r ? r : new IllegalStateException(e);
    }
  }

  /**
   * Shows the open {@code mine} where it is still current, atomically with {@link #abandon} and
   * with a later request superseding it: an open a request gave up on is never shown.
   */
  private MultiResolutionShower.Gate gate(long mine) {
    return show -> {
      synchronized (this) {
        if (generation != mine) {
          return false;
        }
        show.run();
        shownGeneration = mine;
        return true;
      }
    };
  }

  private synchronized boolean current(long mine) {
    return generation == mine;
  }

  private void run(
      String location, long mine, CompletableFuture<ObjectNode> answer, FetchBudget budget) {
    boolean shown = false;
    try {
      MultiResolutionSource source;
      try {
        source = opener.open(location, budget);
      } catch (IOException | RuntimeException e) {
        answer.completeExceptionally(
            new HttpError(422, "cannot open " + location + ": " + reason(e, budget)));
        return;
      }
      synchronized (showing) {
        if (!current(mine)) {
          source.close();
          answer.completeExceptionally(
              new HttpError(409, "superseded by a later /open; this image is not shown"));
          return;
        }
        ObjectNode info;
        try {
          info = show(location, source, mine);
        } catch (java.util.concurrent.CancellationException e) {
          answer.completeExceptionally(
              new HttpError(409, "superseded by a later /open; this image is not shown"));
          return; // the request gave up on it, or a later one came, while it was read
        } catch (HttpError e) {
          // However the reader reported it, a spent budget is the reason the open failed.
          String spent = budget.failure();
          throw spent == null ? e : new HttpError(422, "cannot open " + location + ": " + spent);
        }
        // Shown (sources other than http stores are released here): from now on the image's
        // reads are bounded per request, not by the open's budget.
        budget.release();
        shown = true;
        answer.complete(info);
      }
    } catch (RuntimeException | Error e) {
      answer.completeExceptionally(e);
    } finally {
      if (!shown) {
        budget.cancel("the open failed"); // reads still under way (the sample's) stop
      }
      running.release();
    }
  }

  /** Why an open failed: the budget's reason where it was spent, else the error's. */
  private static String reason(Exception e, FetchBudget budget) {
    String spent = budget.failure();
    return spent != null ? spent : e.getMessage();
  }

  private ObjectNode show(String location, MultiResolutionSource source, long mine) {
    Volume v;
    try {
      v =
          shower.show(
              figure, source, new FigureState.ImageLink(source.title(), source), gate(mine));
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
  }
}
