package org.leversc.fiji.volume.zarr;

import java.io.IOException;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.net.UnknownHostException;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.Executor;
import org.eclipse.jetty.util.Promise;
import org.eclipse.jetty.util.SocketAddressResolver;

/**
 * The only way {@link HttpStore}'s client finds where to connect: the host is looked up once, every
 * address of the answer is checked against the store's {@link ZarrAccess}, and the connection is
 * offered exactly those addresses, as addresses (nothing is looked up again when it connects). A
 * name that answers a public address to one lookup and a private or link-local one to the next
 * cannot lead a connection to an address nobody checked. Any refused address refuses the host.
 */
final class CheckedAddresses implements SocketAddressResolver {

  /** A host whose addresses the access refuses. */
  static final class Refused extends IOException {
    Refused(String message) {
      super(message);
    }
  }

  private final ZarrAccess access;
  private final HostResolver resolver;
  private final Executor executor;

  CheckedAddresses(ZarrAccess access, HostResolver resolver, Executor executor) {
    this.access = access;
    this.resolver = resolver;
    this.executor = executor;
  }

  @Override
  public void resolve(String host, int port, Promise<List<InetSocketAddress>> promise) {
    // Looking up may block: off the thread that asked (a selector may have).
    executor.execute(
        () -> {
          List<InetSocketAddress> out;
          try {
            out = addresses(host, port);
          } catch (IOException | RuntimeException e) {
            promise.failed(e);
            return;
          }
          promise.succeeded(out);
        });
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
