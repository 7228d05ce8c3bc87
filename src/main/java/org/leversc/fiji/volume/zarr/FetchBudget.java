package org.leversc.fiji.volume.zarr;

import java.io.IOException;
import java.time.Duration;
import java.util.Set;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.atomic.AtomicLong;
import java.util.function.Consumer;

/**
 * What one open of a URL may fetch, all its requests together (metadata, the coarsest level, the
 * first look's sample): a number of body bytes and a time by which the open must be done. Each
 * request of an {@link HttpStore} is bounded on its own as well; this bounds their sum, so a store
 * whose many small answers add up to more than an open should cost is refused as a whole.
 *
 * <p>Once exceeded, the budget stays exceeded: every later fetch under it fails at once with the
 * same reason, so a reader that tolerates one failed read (a box of the level-0 sample) cannot go
 * on past it. {@link #release()} ends the open's budget when the image is shown: the reads made
 * while it is viewed are bounded per request only. {@link #cancel(String)} ends an abandoned open:
 * its later fetches fail and those in flight are aborted. Thread-safe.
 */
public final class FetchBudget {

  /** No bound: nothing is counted and nothing refused (opens outside {@code POST /open}). */
  public static final FetchBudget NONE = new FetchBudget();

  /** The refusal of a fetch past the budget. */
  public static final class Exceeded extends IOException {
    Exceeded(String message) {
      super(message);
    }
  }

  private final long maxBytes;
  private final long deadlineNanos;
  private final Duration time;
  private final String hint;
  private final boolean unbounded;
  private final AtomicLong used = new AtomicLong();
  private final Set<Consumer<IOException>> inFlight = ConcurrentHashMap.newKeySet();
  private volatile boolean released;
  private volatile String failure;

  private FetchBudget() {
    this.maxBytes = Long.MAX_VALUE;
    this.deadlineNanos = Long.MAX_VALUE;
    this.time = null;
    this.hint = "";
    this.unbounded = true;
  }

  /**
   * A budget starting now.
   *
   * @param maxBytes the most body bytes all the open's requests may take together (≥ 1)
   * @param time how long the open may fetch, from now
   * @param hint how a user changes the byte budget, for the message (e.g. {@code
   *     "--open-url-bytes=SIZE"}); may be empty
   */
  public FetchBudget(long maxBytes, Duration time, String hint) {
    if (maxBytes < 1) {
      throw new IllegalArgumentException("a fetch budget must be ≥ 1 byte, got " + maxBytes);
    }
    if (time.isNegative() || time.isZero()) {
      throw new IllegalArgumentException("a fetch budget's time must be > 0, got " + time);
    }
    this.maxBytes = maxBytes;
    this.time = time;
    long now = System.nanoTime();
    long span = time.toNanos();
    this.deadlineNanos = span > Long.MAX_VALUE - now ? Long.MAX_VALUE : now + span;
    this.hint = hint == null ? "" : hint;
    this.unbounded = false;
  }

  /** The most bytes the open may fetch. */
  public long maxBytes() {
    return maxBytes;
  }

  /** The body bytes fetched so far under this budget (until released). */
  public long used() {
    return used.get();
  }

  /** Whether this budget still bounds fetches (neither {@link #NONE} nor released). */
  private boolean bounding() {
    return !unbounded && !released;
  }

  /**
   * Throws where the open may fetch no more: past its bytes or its time, or cancelled. Nothing once
   * released.
   *
   * @param where the URL about to be fetched, for the message
   */
  public void check(String where) throws IOException {
    if (!bounding()) {
      return;
    }
    String f = failure;
    if (f == null && System.nanoTime() - deadlineNanos > 0) {
      throw outOfTime(where);
    }
    if (f != null) {
      throw new Exceeded(f + (where == null ? "" : " (not fetching " + where + ")"));
    }
  }

  /**
   * Marks the open's time as spent and says so. A request whose timeout was what was left of the
   * open's time calls this when it times out: the clock may still read a moment short of the
   * deadline, yet the open's time, not the request's, is what ran out.
   *
   * @param where the URL being fetched, for the message
   */
  public Exceeded outOfTime(String where) {
    String span = time.toMillis() % 1000 == 0 ? time.toSeconds() + " s" : time.toMillis() + " ms";
    String f = fail("opening took longer than its " + span);
    return new Exceeded(f + (where == null ? "" : " (not fetching " + where + ")"));
  }

  /**
   * Counts body bytes fetched.
   *
   * @throws Exceeded where the open has now fetched more than it may
   */
  public void charge(long bytes, String where) throws IOException {
    if (!bounding()) {
      return;
    }
    long now = used.addAndGet(bytes);
    if (now > maxBytes) {
      String f =
          fail(
              "opening this image fetches more than its budget of "
                  + maxBytes
                  + " bytes"
                  + (hint.isEmpty() ? "" : " (" + hint + " changes it)"));
      throw new Exceeded(f + " reading " + where);
    }
    check(where);
  }

  /**
   * Checks that bytes the open commits to read after its {@link #release()} (a preview derived in
   * the background from a whole level) fit what is left of the budget, so that releasing it never
   * lets one open read more than it may. Nothing is counted; nothing is checked once released.
   *
   * @param what what reads them, for the message
   * @throws Exceeded naming the bytes and the budget where they do not fit
   */
  public void reserve(long bytes, String what) throws IOException {
    if (!bounding()) {
      return;
    }
    check(null);
    long left = Math.max(0, maxBytes - used.get());
    if (bytes > left) {
      throw new Exceeded(
          fail(
              "opening this image reads "
                  + what
                  + ": "
                  + bytes
                  + " bytes, more than the "
                  + left
                  + " left of its budget of "
                  + maxBytes
                  + " bytes"
                  + (hint.isEmpty() ? "" : " (" + hint + " changes it)")));
    }
  }

  /** How many milliseconds a request may take at most before the open's time is up. */
  public long millisLeft() {
    if (!bounding()) {
      return Long.MAX_VALUE;
    }
    // Rounded up, so a request bounded by the open's time does not end before the open's time.
    return Math.max(1, (deadlineNanos - System.nanoTime() + 999_999) / 1_000_000);
  }

  /** The first refusal, kept: later ones repeat it. */
  private synchronized String fail(String why) {
    if (failure == null) {
      failure = why;
    }
    return failure;
  }

  /** Why the open may fetch no more (the first reason), or null while it may. */
  public String failure() {
    return bounding() ? failure : null;
  }

  /**
   * The open is done and its image shown: from now on nothing is counted or refused (the reads of
   * the image being viewed are bounded per request).
   */
  public void release() {
    released = true;
    inFlight.clear();
  }

  /**
   * The open was abandoned: every later fetch under this budget fails with {@code why}, and those
   * in flight are aborted.
   */
  public void cancel(String why) {
    if (!bounding()) {
      return;
    }
    String f = fail(why);
    for (Consumer<IOException> abort : inFlight) {
      abort.accept(new Exceeded(f));
    }
  }

  /**
   * Registers a fetch in flight, aborted (with the reason) where the budget is cancelled.
   *
   * @return what deregisters it, to run when the fetch is done
   */
  Runnable inFlight(Consumer<IOException> abort) {
    if (!bounding()) {
      return () -> {};
    }
    inFlight.add(abort);
    if (failure != null) {
      abort.accept(new Exceeded(failure));
    }
    return () -> inFlight.remove(abort);
  }

  @Override
  public String toString() {
    return unbounded
        ? "FetchBudget[none]"
        : "FetchBudget[" + used.get() + " of " + maxBytes + " bytes" + "]";
  }
}
