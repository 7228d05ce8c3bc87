package org.leversc.fiji.http;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.sun.net.httpserver.HttpServer;
import java.io.IOException;
import java.io.OutputStream;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.net.UnknownHostException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.atomic.AtomicInteger;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.leversc.fiji.figure.Figure;
import org.leversc.fiji.figure.MultiResolutionShower;
import org.leversc.fiji.render.CpuRenderer;
import org.leversc.fiji.volume.multires.CacheBudgets;

/**
 * {@code POST /open} of a URL whose name answers the address checked first and a link-local one
 * (where cloud metadata services live) to a later lookup: no connection goes there, the open is
 * refused naming the address, and the image shown before stays.
 */
class UrlOpenRebindingTest {

  @TempDir Path dir;
  HttpServer http;
  Figure figure;
  FigureServer server;
  int port;
  final AtomicInteger rebindingLookups = new AtomicInteger();

  /** good.test is always loopback; data.test is loopback once, then link-local. */
  InetAddress[] resolve(String host) throws UnknownHostException {
    InetAddress loopback = InetAddress.getByName("127.0.0.1");
    if (host.equals("good.test")) {
      return new InetAddress[] {loopback};
    }
    if (host.equals("data.test")) {
      return new InetAddress[] {
        rebindingLookups.getAndIncrement() == 0
            ? loopback
            : InetAddress.getByName("169.254.169.254")
      };
    }
    throw new UnknownHostException(host);
  }

  @BeforeEach
  void serve() throws IOException {
    http = HttpServer.create(new InetSocketAddress(InetAddress.getByName("127.0.0.1"), 0), 0);
    http.createContext(
        "/",
        exchange -> {
          try (exchange) {
            // Every answer closes its connection, so every request looks the name up again.
            exchange.getResponseHeaders().add("Connection", "close");
            Path file = dir.resolve(exchange.getRequestURI().getPath().substring(1));
            if (!file.normalize().startsWith(dir) || !Files.isRegularFile(file)) {
              exchange.sendResponseHeaders(404, -1);
              return;
            }
            byte[] body = Files.readAllBytes(file);
            exchange.sendResponseHeaders(200, body.length);
            try (OutputStream out = exchange.getResponseBody()) {
              out.write(body);
            }
          }
        });
    http.start();
    port = http.getAddress().getPort();
    OpenPolicy policy =
        new OpenPolicy(List.of(), true, List.of("good.test:" + port, "data.test:" + port));
    figure = new Figure(8, "rebinding", new CpuRenderer(2), 32, 24, msg -> {});
    ServerOptions o = ServerOptions.fromEnvironment().withToken(null).withOpenPolicy(policy);
    server =
        FigureServer.start(
            figure,
            0,
            o,
            MultiResolutionShower.standard(CacheBudgets.defaults()),
            OpenRequest.Opener.zarr(policy.access().withResolver(this::resolve)));
  }

  @AfterEach
  void stop() {
    server.close();
    figure.close();
    http.stop(0);
  }

  private RawHttp.Response open(String url) throws IOException {
    return RawHttp.open(server.port(), url);
  }

  private String dims() throws IOException {
    return ServerFixture.dimensions(server.port());
  }

  @Test
  void aNameThatRebindsToALinkLocalAddressIsRefusedAndTheImageStays() throws IOException {
    HostileStoresTest.store(dir.resolve("good.zarr"), new int[] {4, 5, 6}, 9);
    RawHttp.Response good = open("http://good.test:" + port + "/good.zarr");
    assertEquals(200, good.status(), good.text());
    assertEquals("[6,5,4]", dims());
    HostileStoresTest.store(dir.resolve("img.zarr"), new int[] {8, 8, 8}, 3);
    RawHttp.Response r = open("http://data.test:" + port + "/img.zarr");
    assertEquals(422, r.status(), r.text());
    assertTrue(r.text().contains("resolves to 169.254.169.254"), r.text());
    assertTrue(r.text().contains("never fetched"), r.text());
    assertTrue(rebindingLookups.get() >= 2, "the name was looked up once per connection");
    assertEquals("[6,5,4]", dims(), "the image shown before stays");
  }
}
