package org.leversc.fiji;

import java.lang.ref.WeakReference;

/** The heap in use once garbage is collected, for tests that bound what an operation holds. */
public final class Heap {

  private Heap() {}

  /**
   * Bytes of heap in use after three collections, each awaited until it cleared an object made
   * garbage just before it (a collection that has run, rather than a pause that may be too short).
   */
  public static long usedAfterCollection() {
    Runtime rt = Runtime.getRuntime();
    for (int i = 0; i < 3; i++) {
      WeakReference<Object> garbage = new WeakReference<>(new Object());
      Awaiting.until(
          "a collection clears unreachable objects",
          () -> {
            System.gc();
            return garbage.get() == null;
          });
    }
    return rt.totalMemory() - rt.freeMemory();
  }
}
