package org.leversc.fiji.volume.zarr;

import java.io.IOException;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.net.UnknownHostException;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.ArrayBlockingQueue;
import java.util.concurrent.RejectedExecutionException;
import java.util.concurrent.ThreadPoolExecutor;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.concurrent.atomic.AtomicInteger;
import org.eclipse.jetty.util.Promise;
import org.eclipse.jetty.util.SocketAddressResolver;
import org.eclipse.jetty.util.thread.Scheduler;

/**
 * The only way {@link HttpStore}'s client finds where to connect: the host is looked up once, every
 * address of the answer is checked against the store's {@link ZarrAccess}, and the connection is
 * offered exactly those addresses, as addresses (nothing is looked up again when it connects). A
 * name that answers a public address to one lookup and a private or link-local one to the next
 * cannot lead a connection to an address nobody checked. Any refused address refuses the host. A
 * lookup that takes longer than the connect timeout fails the connection.
 */
final class CheckedAddresses implements SocketAddressResolver {

  /** A host whose addresses the access refuses. */
  static final class Refused extends IOException {
    Refused(String message) {
      super(message);
    }
  }

  /** A lookup that did not answer in time (or could not start: too many are waiting). */
  static final class TimedOut extends IOException {
    TimedOut(String message) {
      super(message);
    }
  }

  /** How many lookups run at once, and how many more may wait for them. */
  static final int LOOKUP_THREADS = 4;

  static final int LOOKUPS_WAITING = 64;

  private final ZarrAccess access;
  private final HostResolver resolver;
  private final Scheduler scheduler;
  private final long timeoutMillis;
  private final ThreadPoolExecutor lookups;

  /**
   * @param scheduler times the lookups (started before any lookup is asked for)
   * @param timeoutMillis how long a lookup may take, waiting for a thread included
   */
  CheckedAddresses(
      ZarrAccess access, HostResolver resolver, Scheduler scheduler, long timeoutMillis) {
    this.access = access;
    this.resolver = resolver;
    this.scheduler = scheduler;
    this.timeoutMillis = timeoutMillis;
    // Lookups block and cannot be interrupted: their own few threads, so that a resolver that
    // hangs holds those and never the client's I/O threads.
    AtomicInteger n = new AtomicInteger();
    this.lookups =
        new ThreadPoolExecutor(
            LOOKUP_THREADS,
            LOOKUP_THREADS,
            30,
            TimeUnit.SECONDS,
            new ArrayBlockingQueue<>(LOOKUPS_WAITING),
            r -> {
              Thread t = new Thread(r, "leversc-http-lookup-" + n.incrementAndGet());
              t.setDaemon(true);
              return t;
            });
    this.lookups.allowCoreThreadTimeOut(true);
  }

  @Override
  public void resolve(String host, int port, Promise<List<InetSocketAddress>> promise) {
    // The first of the lookup's answer and its timeout settles the promise; a lookup that answers
    // late is dropped (its thread is free again then).
    AtomicBoolean settled = new AtomicBoolean();
    Scheduler.Task timer =
        scheduler.schedule(
            () -> {
              if (settled.compareAndSet(false, true)) {
                promise.failed(
                    new TimedOut(
                        "looking up " + host + " took longer than " + timeoutMillis + " ms"));
              }
            },
            timeoutMillis,
            TimeUnit.MILLISECONDS);
    Runnable lookup =
        () -> {
          List<InetSocketAddress> out;
          try {
            out = addresses(host, port);
          } catch (IOException | RuntimeException e) {
            if (settled.compareAndSet(false, true)) {
              timer.cancel();
              promise.failed(e);
            }
            return;
          }
          if (settled.compareAndSet(false, true)) {
            timer.cancel();
            promise.succeeded(out);
          }
        };
    try {
      lookups.execute(lookup);
    } catch (RejectedExecutionException e) {
      if (settled.compareAndSet(false, true)) {
        timer.cancel();
        promise.failed(
            new TimedOut(
                "cannot look up "
                    + host
                    + ": "
                    + (lookups.isShutdown() ? "the store is closed" : "too many lookups waiting")));
      }
    }
  }

  /** Ends the lookup threads (those still waiting on a resolver end when it answers). */
  void close() {
    lookups.shutdownNow();
  }

  /** The checked addresses of a host, to connect to as they are. */
  List<InetSocketAddress> addresses(String host, int port) throws IOException {
    String name =
        host.startsWith("[") && host.endsWith("]") ? host.substring(1, host.length() - 1) : host;
    InetAddress[] all = resolver.resolve(name);
    if (all == null || all.length == 0) {
      throw new UnknownHostException(name + " has no address");
    }
    List<InetSocketAddress> out = new ArrayList<>();
    for (InetAddress a : all) {
      String why = access.addressRefusal(a);
      if (why != null) {
        throw new Refused(name + " resolves to " + a.getHostAddress() + ", " + why);
      }
      // The checked bytes, carrying the name: TLS takes the name it verifies the certificate
      // against and sends in SNI from here, and nothing resolves it again.
      out.add(new InetSocketAddress(InetAddress.getByAddress(name, a.getAddress()), port));
    }
    return out;
  }
}
