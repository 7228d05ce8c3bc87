package org.leversc.fiji.http;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.List;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.leversc.fiji.figure.Figure;
import org.leversc.fiji.figure.MultiResolutionShower;
import org.leversc.fiji.render.CpuRenderer;
import org.leversc.fiji.volume.multires.CacheBudgets;
import org.leversc.fiji.volume.zarr.OmeZarrSource;

/**
 * Stores inside {@code --open-roots} that try to lead the reader out of them, special files, and
 * opens that never end: each is refused with a 4xx that tells nothing about what lies outside, the
 * image shown before stays, and the figure keeps answering.
 */
class HostileStoresTest {

  @TempDir Path tmp;
  Path root;
  Path outside;
  Figure figure;
  FigureServer server;
  int port;

  private void start(OpenRequest.Opener opener) throws IOException {
    root = Files.createDirectories(tmp.resolve("root"));
    outside = Files.createDirectories(tmp.resolve("outside"));
    figure = new Figure(5, "hostile", new CpuRenderer(2), 32, 24, msg -> {});
    OpenPolicy policy = new OpenPolicy(List.of(root), false);
    ServerOptions o = ServerOptions.fromEnvironment().withToken(null).withOpenPolicy(policy);
    MultiResolutionShower shower = MultiResolutionShower.standard(CacheBudgets.defaults());
    OpenRequest.Opener real = location -> OmeZarrSource.open(location, policy.access());
    server = FigureServer.start(figure, 0, o, shower, opener == null ? real : opener);
    port = server.port();
  }

  @AfterEach
  void stop() {
    if (server != null) {
      server.close();
      figure.close();
    }
  }

  /** A plain uint8 Zarr v2 array of shape [z, y, x] = dims, one raw chunk, every voxel value. */
  static Path store(Path dir, int[] zyx, int value) throws IOException {
    Files.createDirectories(dir);
    Files.writeString(
        dir.resolve(".zarray"),
        "{\"zarr_format\": 2, \"shape\": "
            + Arrays.toString(zyx)
            + ", \"chunks\": "
            + Arrays.toString(zyx)
            + ", \"dtype\": \"|u1\", \"compressor\": null, \"fill_value\": 0,"
            + " \"order\": \"C\", \"filters\": null}");
    byte[] chunk = new byte[zyx[0] * zyx[1] * zyx[2]];
    Arrays.fill(chunk, (byte) value);
    Files.write(dir.resolve("0.0.0"), chunk);
    return dir;
  }

  private RawHttp.Response open(Path p) throws IOException {
    return open(p.toString());
  }

  private RawHttp.Response open(String p) throws IOException {
    return RawHttp.open(port, p);
  }

  private String dims() throws IOException {
    return ServerFixture.dimensions(port);
  }

  /** Opens a good image first: [x, y, z] = [6, 5, 4]. */
  private void showGood() throws IOException {
    RawHttp.Response r = open(store(root.resolve("good.zarr"), new int[] {4, 5, 6}, 9));
    assertEquals(200, r.status(), r.text());
    assertEquals("[6,5,4]", dims());
  }

  private void assertRefusedAndKept(RawHttp.Response r, String secret) throws IOException {
    assertTrue(r.status() >= 400 && r.status() < 500, r.status() + " " + r.text());
    if (secret != null) {
      assertFalse(r.text().contains(secret), "the refusal quotes what lies outside: " + r.text());
    }
    assertEquals("[6,5,4]", dims(), "the image shown before stays");
  }

  @Test
  void aChunkLinkedOutsideTheRootsIsNotRead() throws IOException {
    start(null);
    showGood();
    Path s = store(root.resolve("linked.zarr"), new int[] {2, 3, 4}, 1);
    Path secret = Files.write(outside.resolve("secret"), filled(24, 77));
    Files.delete(s.resolve("0.0.0"));
    Files.createSymbolicLink(s.resolve("0.0.0"), secret);
    RawHttp.Response r = open(s);
    if (r.status() == 200) {
      // Shown with the chunk failed: /pick must never read the linked file's bytes.
      RawHttp.Response p = RawHttp.get(port, "/pick?x=16&y=12");
      assertFalse(p.text().contains("77"), p.text());
    } else {
      assertRefusedAndKept(r, null);
      assertTrue(r.text().contains("not a file this viewer may read"), r.text());
    }
  }

  @Test
  void aLevelDirectoryLinkedIntoAnOutsideStoreIsRefused() throws IOException {
    start(null);
    showGood();
    Path outsideStore = store(outside.resolve("other.zarr"), new int[] {3, 3, 3}, 5);
    Path s = Files.createDirectories(root.resolve("pyramid.zarr"));
    Files.writeString(
        s.resolve(".zattrs"),
        "{\"multiscales\": [{\"version\": \"0.4\", \"axes\": [\"z\", \"y\", \"x\"],"
            + " \"datasets\": [{\"path\": \"0\"}]}]}");
    Files.createSymbolicLink(s.resolve("0"), outsideStore);
    RawHttp.Response r = open(s);
    assertRefusedAndKept(r, null);
    assertTrue(r.text().contains("not a file this viewer may read"), r.text());
    // The whole store linked from inside: refused by the route's own check.
    Files.createSymbolicLink(root.resolve("alias.zarr"), outsideStore);
    assertEquals(403, open(root.resolve("alias.zarr")).status());
    assertEquals("[6,5,4]", dims());
  }

  @Test
  void aPathIsOpenedExactlyAsItWasChecked() throws IOException {
    start(null);
    showGood();
    // "a.zarr " is inside; "a.zarr" is a link to an outside store of another size.
    store(root.resolve("a.zarr "), new int[] {2, 2, 2}, 3);
    Files.createSymbolicLink(
        root.resolve("a.zarr"), store(outside.resolve("b.zarr"), new int[] {7, 7, 7}, 4));
    RawHttp.Response r = open(root.resolve("a.zarr ").toString());
    assertEquals(200, r.status(), r.text());
    assertEquals("[2,2,2]", dims(), "the directory checked is the one shown");
  }

  @Test
  void aMetadataFileLinkedToAnOutsideFileIsNeitherReadNorQuoted() throws IOException {
    start(null);
    showGood();
    Path secret = Files.writeString(outside.resolve("passwd"), "rootsecret:x:0:0\n");
    Path s = Files.createDirectories(root.resolve("attrs.zarr"));
    Files.createSymbolicLink(s.resolve(".zattrs"), secret);
    assertRefusedAndKept(open(s), "rootsecret");
    // Inside the roots, a file that is not JSON is named by where it fails, not by what it holds.
    Path t = Files.createDirectories(root.resolve("text.zarr"));
    Files.writeString(t.resolve(".zattrs"), "hiddenword and more");
    RawHttp.Response r = open(t);
    assertRefusedAndKept(r, "hiddenword");
    assertTrue(r.text().contains("not valid JSON"), r.text());
  }

  @Test
  void refusalsOutsideTheRootsReadAlikeWhateverIsThere() throws IOException {
    start(null);
    Path file = Files.writeString(outside.resolve("exists.txt"), "x");
    RawHttp.Response underFile = open(file.resolve("x.zarr"));
    RawHttp.Response missing = open(outside.resolve("missing/x.zarr"));
    RawHttp.Response noRead = open(file);
    assertEquals(403, underFile.status(), underFile.text());
    assertEquals(403, missing.status(), missing.text());
    assertEquals(403, noRead.status(), noRead.text());
    String a = underFile.text().replace(file.resolve("x.zarr").toString(), "P");
    String b = missing.text().replace(outside.resolve("missing/x.zarr").toString(), "P");
    assertEquals(a, b);
  }

  @Test
  void specialFilesAreRefusedBeforeTheyAreOpened() throws Exception {
    start(null);
    showGood();
    Path s = Files.createDirectories(root.resolve("fifo.zarr"));
    Path fifo = s.resolve(".zattrs");
    assumeTrue(mkfifo(fifo), "mkfifo is not available");
    Path bare = root.resolve("bare.fifo");
    assumeTrue(mkfifo(bare));
    // Each would block in open(2) were it opened; the test's own timeout bounds a regression.
    RawHttp.Response r = open(s);
    assertRefusedAndKept(r, null);
    assertTrue(r.text().contains("not a regular file"), r.text());
    assertRefusedAndKept(open(bare), null);
    // The figure still opens what it should.
    assertEquals(200, open(store(root.resolve("after.zarr"), new int[] {1, 2, 3}, 2)).status());
    assertEquals("[3,2,1]", dims());
  }

  private static boolean mkfifo(Path p) throws InterruptedException {
    try {
      Process proc = new ProcessBuilder("mkfifo", p.toString()).redirectErrorStream(true).start();
      return proc.waitFor(10, TimeUnit.SECONDS) && proc.exitValue() == 0;
    } catch (IOException e) {
      return false;
    }
  }

  @Test
  void aStuckOpenIsSupersededByTheNextOne() throws Exception {
    CountDownLatch stuckEntered = new CountDownLatch(1);
    CountDownLatch release = new CountDownLatch(1);
    start(
        location -> {
          if (location.endsWith("stuck.zarr")) {
            stuckEntered.countDown();
            try {
              release.await(60, TimeUnit.SECONDS);
            } catch (InterruptedException e) {
              Thread.currentThread().interrupt();
            }
          }
          return OmeZarrSource.open(location);
        });
    showGood();
    Path stuck = store(root.resolve("stuck.zarr"), new int[] {8, 8, 8}, 1);
    CompletableFuture<RawHttp.Response> first =
        CompletableFuture.supplyAsync(
            () -> {
              try {
                return open(stuck);
              } catch (IOException e) {
                throw new java.io.UncheckedIOException(e);
              }
            });
    assertTrue(stuckEntered.await(30, TimeUnit.SECONDS));
    RawHttp.Response second = open(store(root.resolve("next.zarr"), new int[] {2, 3, 4}, 2));
    assertEquals(200, second.status(), second.text());
    RawHttp.Response superseded = first.get(30, TimeUnit.SECONDS);
    assertEquals(409, superseded.status(), superseded.text());
    release.countDown();
    assertEquals("[4,3,2]", dims());
    // The stuck open ending later shows nothing.
    RawHttp.Response again = open(store(root.resolve("third.zarr"), new int[] {1, 1, 2}, 2));
    assertEquals(200, again.status(), again.text());
    assertEquals("[2,1,1]", dims());
  }

  private static byte[] filled(int n, int v) {
    byte[] b = new byte[n];
    Arrays.fill(b, (byte) v);
    return b;
  }
}
