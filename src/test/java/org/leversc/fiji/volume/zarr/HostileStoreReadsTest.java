package org.leversc.fiji.volume.zarr;

import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.sun.net.httpserver.HttpServer;
import java.io.IOException;
import java.io.OutputStream;
import java.io.RandomAccessFile;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.net.URI;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.zip.GZIPOutputStream;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Stores whose metadata or chunks would make the reader allocate or wait without bound: each is
 * refused with an IOException naming the bound, before the memory is allocated or the time spent.
 */
class HostileStoreReadsTest {

  @TempDir Path dir;
  HttpServer server;
  final CountDownLatch stop = new CountDownLatch(1);

  @AfterEach
  void close() {
    stop.countDown();
    if (server != null) {
      server.stop(0);
    }
  }

  private static IOException refused(ThrowingOpen open) {
    return assertThrows(IOException.class, open::run);
  }

  interface ThrowingOpen {
    void run() throws IOException;
  }

  @Test
  void aHugeSparseMetadataFileIsRefusedUnread() throws IOException {
    Path s = Files.createDirectories(dir.resolve("sparse.zarr"));
    try (RandomAccessFile f = new RandomAccessFile(s.resolve(".zattrs").toFile(), "rw")) {
      f.setLength(3L << 30);
    }
    IOException e = refused(() -> OmeZarrSource.open(s.toString()).close());
    assertTrue(e.getMessage().contains("more than the 16777216 bytes"), e.getMessage());
  }

  @Test
  void devicesAndPipesAreNotMetadataFiles() throws IOException {
    Path s = Files.createDirectories(dir.resolve("dev.zarr"));
    Files.createSymbolicLink(s.resolve(".zattrs"), Path.of("/dev/zero"));
    IOException e = refused(() -> OmeZarrSource.open(s.toString()).close());
    assertTrue(e.getMessage().contains("not a regular file"), e.getMessage());
  }

  @Test
  void chunksLargerThanTheLimitAreRefusedWhenTheArrayIsOpened() throws IOException {
    Path s = Files.createDirectories(dir.resolve("big.zarr"));
    Files.writeString(
        s.resolve(".zarray"),
        "{\"zarr_format\": 2, \"shape\": [1024, 1024, 1024], \"chunks\": [1024, 1024, 1024],"
            + " \"dtype\": \"|u1\", \"compressor\": {\"id\": \"gzip\"}, \"fill_value\": 0,"
            + " \"order\": \"C\", \"filters\": null}");
    IOException e = refused(() -> OmeZarrSource.open(s.toString()).close());
    assertTrue(e.getMessage().contains("more than the"), e.getMessage());
  }

  @Test
  void aChunkThatInflatesPastItsDeclaredSizeFailsAsThatChunk() throws IOException {
    Path s = Files.createDirectories(dir.resolve("bomb.zarr"));
    Files.writeString(
        s.resolve(".zarray"),
        "{\"zarr_format\": 2, \"shape\": [16, 16, 16], \"chunks\": [16, 16, 16],"
            + " \"dtype\": \"|u1\", \"compressor\": {\"id\": \"gzip\"}, \"fill_value\": 0,"
            + " \"order\": \"C\", \"filters\": null}");
    // 64 MiB of zeros in about 64 KB: the decoder must stop at the chunk's 4096 bytes.
    try (OutputStream out = new GZIPOutputStream(Files.newOutputStream(s.resolve("0.0.0")))) {
      byte[] zeros = new byte[1 << 20];
      for (int i = 0; i < 64; i++) {
        out.write(zeros);
      }
    }
    try (OmeZarrSource src = OmeZarrSource.open(s.toString())) {
      float[] out = new float[16 * 16 * 16];
      IOException e = refused(() -> src.read(0, 0, 0, new int[3], new int[] {16, 16, 16}, out));
      assertTrue(e.getMessage().contains("chunk 0.0.0"), e.getMessage());
    }
    // A stored chunk far larger than any encoding of its 4096 bytes is not even read.
    Files.write(s.resolve("0.0.0"), new byte[200_000]);
    try (OmeZarrSource src = OmeZarrSource.open(s.toString())) {
      float[] out = new float[16 * 16 * 16];
      IOException e = refused(() -> src.read(0, 0, 0, new int[3], new int[] {16, 16, 16}, out));
      assertTrue(e.getMessage().contains("more than the"), e.getMessage());
    }
  }

  @Test
  void aShardIndexLargerThanTheLimitIsRefused() throws IOException {
    Path s = Files.createDirectories(dir.resolve("shards.zarr"));
    Files.writeString(
        s.resolve("zarr.json"),
        "{\"zarr_format\": 3, \"node_type\": \"array\", \"shape\": [4096, 4096],"
            + " \"data_type\": \"uint8\", \"chunk_grid\": {\"name\": \"regular\","
            + " \"configuration\": {\"chunk_shape\": [4096, 4096]}}, \"fill_value\": 0,"
            + " \"codecs\": [{\"name\": \"sharding_indexed\", \"configuration\":"
            + " {\"chunk_shape\": [1, 1], \"codecs\": [{\"name\": \"bytes\"}],"
            + " \"index_codecs\": [{\"name\": \"bytes\"}]}}]}");
    // 2^24 inner chunks: a 256 MiB index.
    ZarrAccess small = ZarrAccess.unrestricted(ZarrLimits.DEFAULT.withMaxChunkBytes(1 << 20));
    IOException e = refused(() -> OmeZarrSource.open(s.toString(), small).close());
    assertTrue(e.getMessage().contains("shard index"), e.getMessage());
  }

  // --- http(s)

  private String serve(com.sun.net.httpserver.HttpHandler handler) throws IOException {
    server = HttpServer.create(new InetSocketAddress(InetAddress.getLoopbackAddress(), 0), 0);
    server.setExecutor(java.util.concurrent.Executors.newCachedThreadPool());
    server.createContext("/", handler);
    server.start();
    return "http://127.0.0.1:" + server.getAddress().getPort() + "/img.zarr";
  }

  /**
   * Limits that cut a trickling answer off within seconds, yet leave a test server a busy machine
   * holds back for a second time to answer what the test is about.
   */
  private static ZarrAccess quick(java.util.function.Predicate<URI> urls) {
    ZarrLimits limits =
        ZarrLimits.DEFAULT
            .withTimeouts(Duration.ofSeconds(2), Duration.ofSeconds(3))
            .withMaxMetadataBytes(64 << 10);
    return ZarrAccess.of(limits, path -> false, urls);
  }

  @Test
  void aServerThatTricklesIsCutOffAtTheReadTimeout() throws IOException {
    String url =
        serve(
            exchange -> {
              exchange.sendResponseHeaders(200, 10_000);
              try (OutputStream out = exchange.getResponseBody()) {
                for (int i = 0; i < 10_000 && stop.getCount() > 0; i++) {
                  out.write('{');
                  out.flush();
                  stop.await(50, TimeUnit.MILLISECONDS);
                }
              } catch (IOException | InterruptedException e) {
                // the reader gave up
              }
            });
    long t0 = System.nanoTime();
    IOException e = refused(() -> OmeZarrSource.open(url, quick(u -> true)).close());
    long ms = (System.nanoTime() - t0) / 1_000_000;
    assertTrue(e.getMessage().contains("timed out"), e.getMessage());
    assertTrue(ms < 20_000, ms + " ms (the trickle would last 500 s)");
  }

  @Test
  void aServerThatSendsEndlessDataIsCutOffAtTheByteLimit() throws IOException {
    String url =
        serve(
            exchange -> {
              exchange.sendResponseHeaders(200, 0); // chunked, no length
              byte[] block = new byte[8192];
              java.util.Arrays.fill(block, (byte) ' ');
              try (OutputStream out = exchange.getResponseBody()) {
                for (int i = 0; i < 100_000 && stop.getCount() > 0; i++) {
                  out.write(block);
                }
              } catch (IOException e) {
                // the reader hung up
              }
            });
    IOException e = refused(() -> OmeZarrSource.open(url, quick(u -> true)).close());
    assertTrue(e.getMessage().contains("more than the 65536 bytes"), e.getMessage());
  }

  @Test
  void aRedirectIsCheckedBeforeItIsFollowed() throws IOException {
    java.util.concurrent.atomic.AtomicInteger elsewhere =
        new java.util.concurrent.atomic.AtomicInteger();
    String url =
        serve(
            exchange -> {
              String path = exchange.getRequestURI().getPath();
              if (path.startsWith("/elsewhere/")) {
                elsewhere.incrementAndGet();
                exchange.sendResponseHeaders(404, -1);
              } else {
                exchange.getResponseHeaders().add("Location", "/elsewhere" + path);
                exchange.sendResponseHeaders(302, -1);
              }
              exchange.close();
            });
    IOException e =
        refused(
            () -> OmeZarrSource.open(url, quick(u -> u.getPath().startsWith("/img.zarr"))).close());
    assertTrue(e.getMessage().contains("redirects to"), e.getMessage());
    assertTrue(elsewhere.get() == 0, "the refused redirect was fetched");
    // Allowed, it is followed (and finds nothing there).
    IOException followed = refused(() -> OmeZarrSource.open(url, quick(u -> true)).close());
    assertTrue(elsewhere.get() > 0, followed.getMessage());
  }

  @Test
  void aRedirectWithNoLocationIsAnErrorNotTheValueOfItsDirectory() throws IOException {
    java.util.concurrent.atomic.AtomicInteger directory =
        new java.util.concurrent.atomic.AtomicInteger();
    String url =
        serve(
            exchange -> {
              String path = exchange.getRequestURI().getPath();
              if (path.endsWith("/")) {
                directory.incrementAndGet();
                byte[] listing = "a listing, not a chunk".getBytes();
                exchange.sendResponseHeaders(200, listing.length);
                exchange.getResponseBody().write(listing);
              } else if (path.endsWith("/blank")) {
                exchange.getResponseHeaders().add("Location", " ");
                exchange.sendResponseHeaders(301, -1);
              } else {
                exchange.sendResponseHeaders(302, -1);
              }
              exchange.close();
            });
    try (HttpStore store = new HttpStore(url, quick(u -> true))) {
      for (String key : new String[] {"0/.zarray", "blank"}) {
        IOException e = refused(() -> store.get(key));
        assertTrue(e.getMessage().contains(url + "/" + key), e.getMessage());
        assertTrue(e.getMessage().contains("no Location"), e.getMessage());
      }
      IOException range = refused(() -> store.getRange("0/.zarray", 0, 4));
      assertTrue(range.getMessage().contains("HTTP 302"), range.getMessage());
    }
    assertTrue(directory.get() == 0, "the directory was fetched as the key");
  }

  @Test
  void aServerThatSendsEndlessHeadersIsCutOffAtTheHeaderLimit() throws Exception {
    try (java.net.ServerSocket listener =
        new java.net.ServerSocket(0, 1, InetAddress.getLoopbackAddress())) {
      Thread answering =
          new Thread(
              () -> {
                try (java.net.Socket s = listener.accept()) {
                  OutputStream out = s.getOutputStream();
                  out.write("HTTP/1.1 200 OK\r\n".getBytes());
                  byte[] line = ("X-Padding: " + "a".repeat(1000) + "\r\n").getBytes();
                  while (stop.getCount() > 0) {
                    out.write(line); // headers that never end
                  }
                } catch (IOException e) {
                  // the reader hung up
                }
              });
      answering.setDaemon(true);
      answering.start();
      String url = "http://127.0.0.1:" + listener.getLocalPort() + "/img.zarr";
      ZarrLimits slow =
          ZarrLimits.DEFAULT.withTimeouts(Duration.ofSeconds(5), Duration.ofSeconds(60));
      long t0 = System.nanoTime();
      IOException e = refused(() -> OmeZarrSource.open(url, ZarrAccess.unrestricted(slow)).close());
      long ms = (System.nanoTime() - t0) / 1_000_000;
      assertTrue(ms < 20_000, "cut off only after " + ms + " ms: " + e.getMessage());
      assertTrue(e.getMessage().contains(url), e.getMessage());
    }
  }
}
