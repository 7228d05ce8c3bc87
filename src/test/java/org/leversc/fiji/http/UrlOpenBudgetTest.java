package org.leversc.fiji.http;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.sun.net.httpserver.HttpServer;
import java.io.IOException;
import java.io.OutputStream;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.List;
import java.util.concurrent.atomic.AtomicLong;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.leversc.fiji.figure.Figure;
import org.leversc.fiji.figure.MultiResolutionShower;
import org.leversc.fiji.render.CpuRenderer;
import org.leversc.fiji.volume.multires.CacheBudgets;

/**
 * {@code POST /open} of a URL fetches under one byte budget, all its requests together: a store
 * whose chunks each fit every per-request bound but together exceed the budget is refused with a
 * 4xx naming it, the image shown before stays, and the figure keeps answering.
 */
class UrlOpenBudgetTest {

  static final long BUDGET = 100 << 10;

  @TempDir Path dir;
  HttpServer http;
  final AtomicLong served = new AtomicLong();
  Figure figure;
  FigureServer server;
  int port;

  @BeforeEach
  void serve() throws IOException {
    http = HttpServer.create(new InetSocketAddress(InetAddress.getLoopbackAddress(), 0), 0);
    http.createContext(
        "/",
        exchange -> {
          try (exchange) {
            Path file = dir.resolve(exchange.getRequestURI().getPath().substring(1));
            if (!file.normalize().startsWith(dir) || !Files.isRegularFile(file)) {
              exchange.sendResponseHeaders(404, -1);
              return;
            }
            byte[] body = Files.readAllBytes(file);
            served.addAndGet(body.length);
            exchange.sendResponseHeaders(200, body.length);
            try (OutputStream out = exchange.getResponseBody()) {
              out.write(body);
            }
          }
        });
    http.start();
  }

  private void start(long budget) {
    String host = "127.0.0.1:" + http.getAddress().getPort();
    OpenPolicy policy = new OpenPolicy(List.of(), true, List.of(host), budget);
    figure = new Figure(6, "budget", new CpuRenderer(2), 32, 24, msg -> {});
    ServerOptions o = ServerOptions.fromEnvironment().withToken(null).withOpenPolicy(policy);
    server =
        FigureServer.start(figure, 0, o, MultiResolutionShower.standard(CacheBudgets.defaults()));
    port = server.port();
  }

  @AfterEach
  void stop() {
    if (server != null) {
      server.close();
      figure.close();
    }
    http.stop(0);
  }

  private String url(String name) {
    return "http://127.0.0.1:" + http.getAddress().getPort() + "/" + name;
  }

  /** A plain uint8 Zarr v2 array of [z, y, x] = {@code n}³ in chunks of {@code c}³, raw. */
  private Path array(Path at, int n, int c, int value) throws IOException {
    Files.createDirectories(at);
    Files.writeString(
        at.resolve(".zarray"),
        "{\"zarr_format\": 2, \"shape\": [N, N, N], \"chunks\": [C, C, C], \"dtype\": \"|u1\","
                .replace("N", String.valueOf(n))
                .replace("C", String.valueOf(c))
            + " \"compressor\": null, \"fill_value\": 0, \"order\": \"C\", \"filters\": null}");
    byte[] chunk = new byte[c * c * c];
    Arrays.fill(chunk, (byte) value);
    int k = n / c;
    for (int z = 0; z < k; z++) {
      for (int y = 0; y < k; y++) {
        for (int x = 0; x < k; x++) {
          Files.write(at.resolve(z + "." + y + "." + x), chunk);
        }
      }
    }
    return at;
  }

  /** Two levels: 64³ in 32³ chunks (256 KiB) over an 8³ level of one chunk. */
  private void pyramid(Path at) throws IOException {
    array(at.resolve("0"), 64, 32, 7);
    array(at.resolve("1"), 8, 8, 7);
    String axes =
        "[{\"name\": \"z\", \"type\": \"space\"}, {\"name\": \"y\", \"type\": \"space\"},"
            + " {\"name\": \"x\", \"type\": \"space\"}]";
    Files.writeString(
        at.resolve(".zattrs"),
        "{\"multiscales\": [{\"version\": \"0.4\", \"axes\": "
            + axes
            + ", \"datasets\": ["
            + "{\"path\": \"0\", \"coordinateTransformations\": [{\"type\": \"scale\","
            + " \"scale\": [1, 1, 1]}]},"
            + "{\"path\": \"1\", \"coordinateTransformations\": [{\"type\": \"scale\","
            + " \"scale\": [8, 8, 8]}]}]}]}");
    Files.writeString(at.resolve(".zgroup"), "{\"zarr_format\": 2}");
  }

  private RawHttp.Response open(String location) throws IOException {
    return RawHttp.open(port, location);
  }

  private String dims() throws IOException {
    return ServerFixture.dimensions(port);
  }

  private void showGood() throws IOException {
    array(dir.resolve("good.zarr"), 4, 4, 9);
    RawHttp.Response r = open(url("good.zarr"));
    assertEquals(200, r.status(), r.text());
    assertEquals("[4,4,4]", dims());
  }

  private void assertRefusedForTheBudgetAndKept(RawHttp.Response r) throws IOException {
    assertEquals(422, r.status(), r.text());
    assertTrue(r.text().contains("budget of " + BUDGET + " bytes"), r.text());
    assertTrue(r.text().contains("--open-url-bytes"), r.text());
    assertEquals("[4,4,4]", dims(), "the image shown before stays");
  }

  @Test
  void chunksThatTogetherExceedTheBudgetRefuseTheOpen() throws IOException {
    start(BUDGET);
    showGood();
    // 64 chunks of 4 KiB each: every one far below the per-request bounds, 256 KiB together.
    array(dir.resolve("many.zarr"), 64, 16, 3);
    served.set(0);
    assertRefusedForTheBudgetAndKept(open(url("many.zarr")));
    assertTrue(
        served.get() < BUDGET + (64 << 10), "fetching stopped near the budget: " + served.get());
    // The figure keeps answering and opens what fits.
    RawHttp.Response again = open(url("good.zarr"));
    assertEquals(200, again.status(), again.text());
  }

  @Test
  void theFirstLooksSampleCountsAgainstTheBudget() throws IOException {
    start(BUDGET);
    showGood();
    // The in-core level is one 512-byte chunk; only level 0's sample (8 chunks of 32 KiB) goes
    // past the budget, and the sample tolerates boxes it cannot read: the open is refused anyway.
    pyramid(dir.resolve("pyramid.zarr"));
    assertRefusedForTheBudgetAndKept(open(url("pyramid.zarr")));
  }

  @Test
  void metadataThatTogetherExceedsTheBudgetRefusesTheOpen() throws IOException {
    start(BUDGET);
    showGood();
    // Two metadata files of 60 KiB each (JSON padded with spaces): each far below the 16 MiB a
    // metadata file may hold, together past the budget before any chunk is read.
    Path p = dir.resolve("padded.zarr");
    pyramid(p);
    for (Path f : List.of(p.resolve(".zattrs"), p.resolve("0").resolve(".zarray"))) {
      Files.writeString(f, Files.readString(f) + " ".repeat(60 << 10));
    }
    assertRefusedForTheBudgetAndKept(open(url("padded.zarr")));
  }

  @Test
  void aPreviewFilledInTheBackgroundMustFitTheBudget() throws IOException {
    long budget = 512 << 10;
    start(budget);
    showGood();
    // One level of 1024×32×32 uint8 (1 MiB; a side over the preview's 256, so its preview is
    // derived in the background): its metadata and the first look's sample (4 chunks of 32 KiB)
    // fit the budget, the whole level the fill would read after the open does not.
    Path at = dir.resolve("long.zarr");
    Path level = Files.createDirectories(at.resolve("0"));
    Files.writeString(
        level.resolve(".zarray"),
        "{\"zarr_format\": 2, \"shape\": [32, 32, 1024], \"chunks\": [32, 32, 32],"
            + " \"dtype\": \"|u1\", \"compressor\": null, \"fill_value\": 0, \"order\": \"C\","
            + " \"filters\": null}");
    byte[] chunk = new byte[32 * 32 * 32];
    Arrays.fill(chunk, (byte) 5);
    for (int x = 0; x < 32; x++) {
      Files.write(level.resolve("0.0." + x), chunk);
    }
    Files.writeString(
        at.resolve(".zattrs"),
        "{\"multiscales\": [{\"version\": \"0.4\", \"axes\": [{\"name\": \"z\", \"type\":"
            + " \"space\"}, {\"name\": \"y\", \"type\": \"space\"}, {\"name\": \"x\","
            + " \"type\": \"space\"}], \"datasets\": [{\"path\": \"0\","
            + " \"coordinateTransformations\": [{\"type\": \"scale\", \"scale\": [1, 1, 1]}]}]}]}");
    Files.writeString(at.resolve(".zgroup"), "{\"zarr_format\": 2}");
    served.set(0);
    RawHttp.Response r = open(url("long.zarr"));
    assertEquals(422, r.status(), r.text());
    assertTrue(r.text().contains("budget of " + budget + " bytes"), r.text());
    assertTrue(r.text().contains((1 << 20) + " bytes"), "names what the fill reads: " + r.text());
    assertTrue(r.text().contains("--open-url-bytes"), r.text());
    assertEquals("[4,4,4]", dims(), "the image shown before stays");
    assertTrue(served.get() < 64 << 10, "refused before any chunk was read: " + served.get());
    // Under a budget that covers it, the same image opens.
    server.close();
    figure.close();
    start(2 << 20);
    r = open(url("long.zarr"));
    assertEquals(200, r.status(), r.text());
    assertEquals("[1024,32,32]", dims());
  }

  @Test
  void anOpenWithinTheBudgetIsShown() throws IOException {
    start(1 << 20);
    pyramid(dir.resolve("pyramid.zarr"));
    RawHttp.Response r = open(url("pyramid.zarr"));
    assertEquals(200, r.status(), r.text());
    assertEquals("[64,64,64]", dims());
  }
}
