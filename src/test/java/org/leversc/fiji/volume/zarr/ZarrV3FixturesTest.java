package org.leversc.fiji.volume.zarr;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;
import java.net.URISyntaxException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.DynamicTest;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestFactory;
import org.junit.jupiter.api.io.TempDir;
import org.leversc.fiji.volume.multires.MultiResolutionSource;

/**
 * Reads the Zarr v3 / OME-NGFF 0.5 pyramids zarr-python 3 wrote (tests/zarr/write_v3_fixtures.py;
 * committed under src/test/resources/zarr-v3): unsharded and sharded (index at the end and at the
 * start), Blosc, zstd, gzip, crc32c, big-endian, v2 chunk keys, missing chunks and shards.
 */
class ZarrV3FixturesTest {

  @TempDir Path tmp;

  static Path fixtures() throws URISyntaxException {
    return Path.of(ZarrV3FixturesTest.class.getResource("/zarr-v3/manifest.json").toURI())
        .getParent();
  }

  @TestFactory
  List<DynamicTest> everyVoxelOfEveryV3FixtureEqualsWhatZarrPythonWrote() throws Exception {
    Path dir = fixtures();
    JsonNode manifest = new ObjectMapper().readTree(Files.readString(dir.resolve("manifest.json")));
    List<DynamicTest> tests = new ArrayList<>();
    for (JsonNode f : manifest.get("fixtures")) {
      tests.add(
          DynamicTest.dynamicTest(
              f.get("name").asText(), () -> ZarrPythonFixturesTest.checkFixture(dir, f)));
    }
    assertTrue(tests.size() >= 8);
    return tests;
  }

  private Path copy(String name) throws Exception {
    Path from = fixtures().resolve(name);
    Path to = tmp.resolve(name);
    try (var files = Files.walk(from)) {
      for (Path p : (Iterable<Path>) files::iterator) {
        Path target = to.resolve(from.relativize(p).toString());
        if (Files.isDirectory(p)) {
          Files.createDirectories(target);
        } else {
          Files.copy(p, target);
        }
      }
    }
    return to;
  }

  @Test
  void aDamagedShardIndexOrInnerChunkIsAnErrorNamingTheShard() throws Exception {
    Path root = copy("v3-sharded-blosc");
    Path shard = root.resolve("0/c/0/0/0");
    byte[] bytes = Files.readAllBytes(shard);
    bytes[bytes.length - 10] ^= 1; // inside the index: its crc32c no longer matches
    Files.write(shard, bytes);
    try (MultiResolutionSource src = Sources.open(root.toString())) {
      IOException e =
          assertThrows(
              IOException.class,
              () -> src.read(0, 0, 0, new int[3], new int[] {4, 4, 4}, new float[64]));
      assertTrue(e.getMessage().contains("0/c/0/0/0"), e.getMessage());
      assertTrue(e.getMessage().contains("crc32c"), e.getMessage());
      // Another shard still reads.
      float[] one = new float[1];
      src.read(0, 0, 0, new int[] {18, 0, 0}, new int[] {1, 1, 1}, one);
      assertEquals(ZarrPythonFixturesTest.expected("u2", 0, 0, 0, 0, 0, 18), one[0]);
    }
  }

  @Test
  void aStoreWithoutRangeReadsReadsShardsTheSame() throws Exception {
    // Through ZarrStore's default range reads (whole values, cut), as through the file store's.
    Path root = fixtures().resolve("v3-sharded-blosc");
    DirectoryStore files = new DirectoryStore(root);
    ZarrStore wholeValues =
        new ZarrStore() {
          @Override
          public byte[] get(String key) throws IOException {
            return files.get(key);
          }

          @Override
          public String describe(String key) {
            return files.describe(key);
          }
        };
    try (OmeZarrSource a = OmeZarrSource.open(files, "a");
        OmeZarrSource b = OmeZarrSource.open(wholeValues, "b")) {
      int[] d = a.dims(0);
      float[] va = new float[d[0] * d[1] * d[2]];
      float[] vb = new float[va.length];
      a.read(0, 0, 0, new int[3], d, va);
      b.read(0, 0, 0, new int[3], d, vb);
      org.junit.jupiter.api.Assertions.assertArrayEquals(va, vb);
    }
  }
}
