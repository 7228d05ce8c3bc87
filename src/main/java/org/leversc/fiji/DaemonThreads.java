package org.leversc.fiji;

import java.util.concurrent.ThreadFactory;

/**
 * The viewer's background threads: daemons, named for what they do, so that none keeps the JVM
 * (Fiji, a script, a test) alive and a thread dump says whose each is. In the root package, which
 * depends on no other, so that every package may use it without a cycle.
 */
public final class DaemonThreads {

  private DaemonThreads() {}

  /** An unstarted daemon thread named {@code name} that runs {@code work}. */
  public static Thread of(Runnable work, String name) {
    Thread t = new Thread(work, name);
    t.setDaemon(true);
    return t;
  }

  /** A factory of daemon threads, each named {@code name} (for executors). */
  public static ThreadFactory named(String name) {
    return work -> of(work, name);
  }
}
