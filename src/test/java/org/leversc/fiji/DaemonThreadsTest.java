package org.leversc.fiji;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;

/** The viewer's background threads are named daemons, so that none keeps the JVM alive. */
class DaemonThreadsTest {

  @Test
  void aThreadIsANamedUnstartedDaemon() {
    Thread t = DaemonThreads.of(() -> {}, "leversc-test");
    assertTrue(t.isDaemon());
    assertEquals("leversc-test", t.getName());
    assertEquals(Thread.State.NEW, t.getState());
  }

  @Test
  void anExecutorsThreadsAreNamedDaemons() throws Exception {
    ExecutorService pool = Executors.newFixedThreadPool(2, DaemonThreads.named("leversc-pool"));
    try {
      Thread t = pool.submit(Thread::currentThread).get(10, TimeUnit.SECONDS);
      assertTrue(t.isDaemon());
      assertEquals("leversc-pool", t.getName());
    } finally {
      pool.shutdownNow();
    }
  }
}
