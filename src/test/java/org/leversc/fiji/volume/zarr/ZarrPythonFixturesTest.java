package org.leversc.fiji.volume.zarr;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.DynamicTest;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestFactory;
import org.junit.jupiter.api.io.TempDir;
import org.leversc.fiji.volume.multires.MultiResolutionSource;
import org.leversc.fiji.volume.multires.SourceChannel;

/**
 * Reads OME-Zarr pyramids that zarr-python 2.x and numcodecs wrote (tests/zarr/write_fixtures.py,
 * one per codec, shuffle mode, byte order and axis layout) and checks every voxel against the
 * formula the script wrote. Runs the script with the project's .venv; where that has no zarr the
 * test is skipped, unless {@code leversc.requireZarrPython=true} (scripts/test sets it), which
 * makes it fail instead.
 */
class ZarrPythonFixturesTest {

  @TempDir static Path dir;
  static JsonNode manifest;

  @BeforeAll
  static void writeFixtures() throws Exception {
    Path python = Paths.get(".venv", "bin", "python");
    String why = null;
    if (!Files.isExecutable(python)) {
      why = python + " does not exist (scripts/setup-python makes it)";
    } else if (run(List.of(python.toString(), "-c", "import zarr, numcodecs"), 60) != 0) {
      why = python + " has no zarr/numcodecs (tests/requirements.txt lists them)";
    }
    if (why != null) {
      if (Boolean.getBoolean("leversc.requireZarrPython")) {
        fail("leversc.requireZarrPython is set but " + why);
      }
      Assumptions.abort(why);
    }
    int rc = run(List.of(python.toString(), "tests/zarr/write_fixtures.py", dir.toString()), 300);
    assertEquals(0, rc, "write_fixtures.py failed");
    manifest = new ObjectMapper().readTree(Files.readString(dir.resolve("manifest.json")));
  }

  private static int run(List<String> command, int seconds) throws Exception {
    Process p =
        new ProcessBuilder(command)
            .redirectErrorStream(true)
            .redirectOutput(ProcessBuilder.Redirect.INHERIT)
            .start();
    if (!p.waitFor(seconds, TimeUnit.SECONDS)) {
      p.destroyForcibly();
      fail(command + " took longer than " + seconds + " s");
    }
    return p.exitValue();
  }

  /** The value write_fixtures.py stores at a voxel (its {@code value}). */
  static float expected(String kind, int level, long t, long c, long z, long y, long x) {
    long v = x * 7 + y * 131 + z * 1031 + c * 5003 + t * 17 + level * 9973L;
    switch (kind) {
      case "u1":
        return v % 251;
      case "i1":
        return (v % 251) - 125;
      case "u2":
        return v % 65521;
      case "i2":
        return (v % 65521) - 32760;
      case "f4":
        return (float) ((v % 65521) * 0.25 - 1000.5);
      default:
        throw new IllegalArgumentException(kind);
    }
  }

  @TestFactory
  List<DynamicTest> everyVoxelOfEveryFixtureEqualsWhatZarrPythonWrote() {
    List<DynamicTest> tests = new ArrayList<>();
    for (JsonNode f : manifest.get("fixtures")) {
      tests.add(DynamicTest.dynamicTest(f.get("name").asText(), () -> checkFixture(dir, f)));
    }
    assertTrue(tests.size() >= 15, "one fixture per codec");
    return tests;
  }

  /** Checks one fixture of a write_fixtures.py manifest against the formula. */
  static void checkFixture(Path dir, JsonNode f) throws IOException {
    String name = f.get("name").asText();
    String kind = f.get("kind").asText();
    String axes = f.get("axes").asText();
    float fill = (float) f.get("fill").asDouble();
    boolean plain = f.path("plain").asBoolean(false);
    try (MultiResolutionSource src = Sources.open(dir.resolve(name).toString())) {
      JsonNode levels = f.get("levels");
      assertEquals(levels.size(), src.levels(), name + " levels");
      assertEquals(!kind.equals("f4"), src.integer(), name + " integer");
      int channels =
          axes.contains("c") ? levels.get(0).get("shape").get(axes.indexOf('c')).asInt() : 1;
      int frames =
          axes.contains("t") ? levels.get(0).get("shape").get(axes.indexOf('t')).asInt() : 1;
      assertEquals(channels, src.channels(), name + " channels");
      assertEquals(frames, src.frames(), name + " frames");
      if (!plain) {
        assertEquals(name, src.title());
        List<SourceChannel> info = src.channelInfo();
        for (int c = 0; c < channels; c++) {
          assertEquals("ch" + c, info.get(c).name());
          assertEquals(1000 + c, info.get(c).max());
          assertEquals(10 + c, info.get(c).start());
          assertEquals(500 + c, info.get(c).end());
          assertEquals(0, info.get(c).min());
          double[] rgb = new double[3];
          rgb[c % 3] = 1;
          assertArrayEquals(rgb, info.get(c).color());
        }
      } else {
        assertEquals(SourceChannel.unknown().name(), src.channelInfo().get(0).name());
      }
      for (int l = 0; l < levels.size(); l++) {
        JsonNode level = levels.get(l);
        int[] dims = new int[3];
        double[] voxel = new double[3];
        for (int k = 0; k < 3; k++) {
          char axis = "xyz".charAt(k);
          int i = axes.indexOf(axis);
          dims[k] = i < 0 ? 1 : level.get("shape").get(i).asInt();
          voxel[k] =
              i < 0
                  ? level.get("scale").get(axes.indexOf('x')).asDouble()
                  : level.get("scale").get(i).asDouble();
        }
        assertArrayEquals(dims, src.dims(l), name + " level " + l + " dims");
        assertArrayEquals(voxel, src.voxelSize(l), name + " level " + l + " voxel size");
        long unwrittenZ =
            level.get("unwrittenFromZ").isNull()
                ? Long.MAX_VALUE
                : level.get("unwrittenFromZ").asLong();
        for (int t = 0; t < frames; t++) {
          for (int c = 0; c < channels; c++) {
            checkBox(src, name, kind, l, t, c, new int[3], dims, unwrittenZ, fill);
          }
        }
        // Boxes that straddle chunk borders, read on their own.
        Random random = new Random(name.hashCode() + l);
        for (int n = 0; n < 8; n++) {
          int[] min = new int[3];
          int[] size = new int[3];
          for (int k = 0; k < 3; k++) {
            min[k] = random.nextInt(dims[k]);
            size[k] = 1 + random.nextInt(dims[k] - min[k]);
          }
          checkBox(
              src,
              name,
              kind,
              l,
              random.nextInt(frames),
              random.nextInt(channels),
              min,
              size,
              unwrittenZ,
              fill);
        }
      }
    }
  }

  private static void checkBox(
      MultiResolutionSource src,
      String name,
      String kind,
      int level,
      int t,
      int c,
      int[] min,
      int[] size,
      long unwrittenZ,
      float fill)
      throws IOException {
    float[] out = new float[size[0] * size[1] * size[2]];
    java.util.Arrays.fill(out, Float.MIN_VALUE);
    src.read(level, t, c, min, size, out);
    int i = 0;
    for (int z = 0; z < size[2]; z++) {
      for (int y = 0; y < size[1]; y++) {
        for (int x = 0; x < size[0]; x++, i++) {
          long gz = min[2] + z;
          float want =
              gz >= unwrittenZ ? fill : expected(kind, level, t, c, gz, min[1] + y, min[0] + x);
          if (Float.floatToIntBits(want) != Float.floatToIntBits(out[i])) {
            fail(
                name
                    + " level "
                    + level
                    + " t "
                    + t
                    + " c "
                    + c
                    + " voxel ("
                    + (min[0] + x)
                    + ", "
                    + (min[1] + y)
                    + ", "
                    + gz
                    + "): read "
                    + out[i]
                    + ", zarr-python wrote "
                    + want);
          }
        }
      }
    }
  }

  @Test
  void theFixturesServedByPythonsHttpServerReadAsFromTheirDirectories() throws Exception {
    Process server =
        new ProcessBuilder(
                Paths.get(".venv", "bin", "python").toString(),
                "-u",
                "-m",
                "http.server",
                "0",
                "--bind",
                "127.0.0.1",
                "--directory",
                dir.toString())
            .redirectErrorStream(true)
            .start();
    try {
      // "Serving HTTP on 127.0.0.1 port 12345 (http://127.0.0.1:12345/) ..."
      java.io.BufferedReader out =
          new java.io.BufferedReader(
              new java.io.InputStreamReader(server.getInputStream(), StandardCharsets.UTF_8));
      String line = out.readLine();
      assertTrue(line != null && line.contains(" port "), "http.server said " + line);
      int port = Integer.parseInt(line.replaceAll(".* port (\\d+).*", "$1"));
      Thread drain =
          new Thread(
              () -> {
                try {
                  while (out.readLine() != null) {
                    // the request log
                  }
                } catch (IOException e) {
                  // the server stopped
                }
              });
      drain.setDaemon(true);
      drain.start();
      for (String name : List.of("blosc-lz4-shuffle", "none-missing-chunks", "zlib-bigendian")) {
        try (MultiResolutionSource local = Sources.open(dir.resolve(name).toString());
            MultiResolutionSource remote = Sources.open("http://127.0.0.1:" + port + "/" + name)) {
          assertEquals(local.levels(), remote.levels());
          for (int l = 0; l < local.levels(); l++) {
            int[] d = local.dims(l);
            assertArrayEquals(d, remote.dims(l));
            float[] a = new float[d[0] * d[1] * d[2]];
            float[] b = new float[a.length];
            local.read(l, local.frames() - 1, local.channels() - 1, new int[3], d, a);
            remote.read(l, local.frames() - 1, local.channels() - 1, new int[3], d, b);
            assertArrayEquals(a, b, name + " level " + l);
          }
        }
      }
    } finally {
      server.destroy();
      if (!server.waitFor(10, TimeUnit.SECONDS)) {
        server.destroyForcibly();
      }
    }
  }

  @Test
  void theFixturesCoverEveryBloscCompressorAndShuffleMode() throws IOException {
    List<String> headers = new ArrayList<>();
    for (JsonNode f : manifest.get("fixtures")) {
      Path chunk =
          dir.resolve(f.get("name").asText())
              .resolve(f.path("plain").asBoolean() ? ".zarray" : "0/.zarray");
      String zarray = Files.readString(chunk, StandardCharsets.UTF_8);
      if (zarray.contains("\"blosc\"")) {
        JsonNode c = new ObjectMapper().readTree(zarray).get("compressor");
        headers.add(
            c.get("cname").asText()
                + "/"
                + c.get("shuffle").asInt()
                + "/"
                + c.get("clevel").asInt());
      }
    }
    for (String cname : List.of("lz4", "lz4hc", "zstd", "zlib", "blosclz")) {
      assertTrue(
          headers.stream().anyMatch(h -> h.startsWith(cname + "/")), cname + " in " + headers);
    }
    for (int shuffle = 0; shuffle <= 2; shuffle++) {
      String s = "/" + shuffle + "/";
      assertTrue(headers.stream().anyMatch(h -> h.contains(s)), "shuffle " + shuffle);
    }
    assertTrue(headers.stream().anyMatch(h -> h.endsWith("/0")), "a memcpyed (clevel 0) fixture");
    assertFalse(manifest.get("zarr").asText().isEmpty());
  }
}
