package org.leversc.fiji.volume.zarr;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.sun.net.httpserver.HttpServer;
import java.io.IOException;
import java.io.OutputStream;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Set;
import java.util.concurrent.ConcurrentHashMap;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.leversc.fiji.volume.multires.MultiResolutionSource;
import org.leversc.fiji.volume.zarr.BloscTestEncoder.Compressor;

/** An OME-Zarr pyramid served over HTTP on loopback reads as it does from its directory. */
class HttpStoreTest {

  @TempDir Path dir;
  HttpServer server;
  String base;
  final Set<String> failing = ConcurrentHashMap.newKeySet();
  volatile boolean ranges;
  final java.util.concurrent.atomic.AtomicInteger partial =
      new java.util.concurrent.atomic.AtomicInteger();

  @BeforeEach
  void serve() throws IOException {
    server = HttpServer.create(new InetSocketAddress(InetAddress.getLoopbackAddress(), 0), 0);
    server.createContext(
        "/",
        exchange -> {
          String path = exchange.getRequestURI().getPath();
          try (exchange) {
            if (failing.stream().anyMatch(path::endsWith)) {
              exchange.sendResponseHeaders(500, -1);
              return;
            }
            Path file = dir.resolve(path.substring("/data/".length()));
            if (!path.startsWith("/data/") || !Files.isRegularFile(file)) {
              exchange.sendResponseHeaders(404, -1);
              return;
            }
            byte[] body = Files.readAllBytes(file);
            String range = exchange.getRequestHeaders().getFirst("Range");
            if (ranges && range != null && range.startsWith("bytes=")) {
              String[] ab = range.substring(6).split("-", -1);
              int from =
                  ab[0].isEmpty() ? body.length - Integer.parseInt(ab[1]) : Integer.parseInt(ab[0]);
              int to = ab[0].isEmpty() ? body.length - 1 : Integer.parseInt(ab[1]);
              body = java.util.Arrays.copyOfRange(body, from, to + 1);
              partial.incrementAndGet();
              exchange.sendResponseHeaders(206, body.length);
              try (OutputStream out = exchange.getResponseBody()) {
                out.write(body);
              }
              return;
            }
            exchange.sendResponseHeaders(200, body.length);
            try (OutputStream out = exchange.getResponseBody()) {
              out.write(body);
            }
          }
        });
    server.start();
    base = "http://127.0.0.1:" + server.getAddress().getPort() + "/data";
  }

  @AfterEach
  void stop() {
    server.stop(0);
  }

  private void writePyramid(Path root) throws IOException {
    ZarrTestWriter.writeMultiscales(
        root,
        "czyx",
        new double[][] {{1, 2, 0.5, 0.5}, {1, 4, 1, 1}},
        "{\"channels\": [{\"label\": \"DAPI\", \"color\": \"0000FF\"}, {\"label\": \"GFP\"}]}",
        "served");
    for (int l = 0; l < 2; l++) {
      int level = l;
      ZarrTestWriter.Spec s =
          new ZarrTestWriter.Spec(
              new long[] {2, 13 >> l, 21 >> l, 19 >> l}, new int[] {1, 8, 16, 12});
      s.codec = ZarrTestWriter.blosc(Compressor.ZSTD, 1, 1 << 16, false, false);
      s.values = p -> ZarrArrayReadTest.value("<u2", p[0] + 7 * level, p[1], p[2], p[3]);
      s.skip = c -> level == 0 && c[0] == 1 && c[1] == 1;
      s.fill = "9";
      ZarrTestWriter.write(root.resolve(String.valueOf(l)), s);
    }
  }

  @Test
  void aPyramidOverHttpReadsAsFromItsDirectoryMissingChunksAsFill() throws IOException {
    writePyramid(dir.resolve("img.zarr"));
    try (MultiResolutionSource local = Sources.open(dir.resolve("img.zarr").toString());
        MultiResolutionSource remote = Sources.open(base + "/img.zarr/")) {
      assertEquals("served", remote.title());
      assertEquals(2, remote.levels());
      assertEquals("DAPI", remote.channelInfo().get(0).name());
      assertArrayEquals(new double[] {0, 0, 1}, remote.channelInfo().get(0).color());
      for (int l = 0; l < 2; l++) {
        assertArrayEquals(local.dims(l), remote.dims(l));
        assertArrayEquals(local.voxelSize(l), remote.voxelSize(l));
        int[] d = remote.dims(l);
        for (int c = 0; c < 2; c++) {
          float[] a = new float[d[0] * d[1] * d[2]];
          float[] b = new float[a.length];
          local.read(l, 0, c, new int[3], d, a);
          remote.read(l, 0, c, new int[3], d, b);
          assertArrayEquals(a, b, "level " + l + " channel " + c);
        }
      }
      float[] one = new float[1];
      remote.read(0, 0, 1, new int[] {0, 0, 10}, new int[] {1, 1, 1}, one);
      assertEquals(9f, one[0], "a chunk the server answers 404 for reads as the fill value");
    }
  }

  @Test
  void aServerErrorNamesTheUrlAndTheStatus() throws IOException {
    writePyramid(dir.resolve("img.zarr"));
    failing.add("/0/0.0.0.0");
    try (MultiResolutionSource remote = Sources.open(base + "/img.zarr")) {
      IOException e =
          assertThrows(
              IOException.class,
              () -> remote.read(0, 0, 0, new int[] {0, 0, 0}, new int[] {2, 2, 2}, new float[8]));
      assertTrue(e.getMessage().contains("HTTP 500"), e.getMessage());
      assertTrue(e.getMessage().contains(base + "/img.zarr/0/0.0.0.0"), e.getMessage());
    }
  }

  @Test
  void nothingAtTheUrlIsAClearError() {
    IOException e = assertThrows(IOException.class, () -> Sources.open(base + "/nothing.zarr"));
    assertTrue(
        e.getMessage().contains("no OME-Zarr multiscales and no Zarr array"), e.getMessage());
    assertTrue(e.getMessage().contains(base + "/nothing.zarr"), e.getMessage());
  }

  @Test
  void aShardedV3PyramidOverHttpReadsByRangesOrWholeShards() throws Exception {
    Path from = ZarrV3FixturesTest.fixtures().resolve("v3-sharded-blosc");
    try (var files = Files.walk(from)) {
      for (Path p : (Iterable<Path>) files::iterator) {
        Path target = dir.resolve("v3").resolve(from.relativize(p).toString());
        if (Files.isDirectory(p)) {
          Files.createDirectories(target);
        } else {
          Files.copy(p, target);
        }
      }
    }
    for (boolean withRanges : new boolean[] {true, false}) {
      ranges = withRanges;
      partial.set(0);
      try (MultiResolutionSource local = Sources.open(dir.resolve("v3").toString());
          MultiResolutionSource remote = Sources.open(base + "/v3")) {
        int[] d = remote.dims(0);
        float[] a = new float[d[0] * d[1] * d[2]];
        float[] b = new float[a.length];
        local.read(0, 0, 0, new int[3], d, a);
        remote.read(0, 0, 0, new int[3], d, b);
        assertArrayEquals(a, b, "ranges " + withRanges);
      }
      assertEquals(withRanges, partial.get() > 0, "206 answers");
    }
  }

  @Test
  void aKeyTheServerDoesNotHoldIsNull() throws IOException {
    try (HttpStore store = new HttpStore(base)) {
      assertNull(store.get("absent/.zarray"));
    }
  }
}
