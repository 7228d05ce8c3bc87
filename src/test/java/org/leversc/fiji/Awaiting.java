package org.leversc.fiji;

import static org.junit.jupiter.api.Assertions.fail;

import java.util.concurrent.locks.LockSupport;
import java.util.function.BooleanSupplier;
import java.util.function.Supplier;

/**
 * Waits for a condition rather than for a time: tests synchronise on what they wait for, so they
 * neither flake on a slow machine nor wait longer than needed on a fast one.
 */
public final class Awaiting {

  /** How long a condition may take before the test fails: generous, as machines may be loaded. */
  public static final long TIMEOUT_MS = 30_000;

  private Awaiting() {}

  /**
   * Returns as soon as {@code condition} holds; fails naming {@code what} after {@link
   * #TIMEOUT_MS}.
   */
  public static void until(String what, BooleanSupplier condition) {
    until(what, condition, () -> "");
  }

  /**
   * As {@link #until(String, BooleanSupplier)}; a failure also says what {@code state} describes at
   * that moment (e.g. a cache's counters).
   */
  public static void until(String what, BooleanSupplier condition, Supplier<String> state) {
    long deadline = System.nanoTime() + TIMEOUT_MS * 1_000_000;
    while (!condition.getAsBoolean()) {
      if (System.nanoTime() > deadline) {
        String now = state.get();
        fail(
            "gave up after "
                + TIMEOUT_MS / 1000
                + " s waiting until "
                + what
                + (now.isEmpty() ? "" : " (" + now + ")"));
      }
      LockSupport.parkNanos(1_000_000);
    }
  }
}
