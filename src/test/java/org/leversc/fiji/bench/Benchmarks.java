package org.leversc.fiji.bench;

import io.javalin.Javalin;
import java.io.InputStream;
import java.net.URI;
import java.net.http.HttpClient;
import java.net.http.HttpRequest;
import java.net.http.HttpResponse;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.LocalDate;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.function.Supplier;
import org.leversc.fiji.figure.Figure;
import org.leversc.fiji.http.FigureServer;
import org.leversc.fiji.http.ServerOptions;
import org.leversc.fiji.math.Mat3;
import org.leversc.fiji.math.TransferFunction;
import org.leversc.fiji.params.ChannelParams;
import org.leversc.fiji.params.ParameterModel;
import org.leversc.fiji.render.CpuRenderer;
import org.leversc.fiji.render.Renderer;
import org.leversc.fiji.render.Scene;
import org.leversc.fiji.render.gl.GlRenderer;
import org.leversc.fiji.volume.LoadOptions;
import org.leversc.fiji.volume.SampleSpheroid;
import org.leversc.fiji.volume.Volume;
import org.leversc.fiji.volume.VolumeLoader;

/**
 * The project's benchmarks (not tests): frame times of both renderers against volume and frame
 * size, the scripted movie loop against the pure render rate, {@code /loadfig} throughput against a
 * plain loopback transfer of the same bytes, and heap per voxel. Every ratio is taken side by side
 * in one run. Writes {@code docs/BENCHMARKS.md}.
 *
 * <p>Run with {@code bash scripts/bench} (under Xvfb where no display is set).
 */
public final class Benchmarks {

  private final List<String> lines = new ArrayList<>();

  private Benchmarks() {}

  public static void main(String[] args) throws Exception {
    System.setProperty("org.slf4j.simpleLogger.defaultLogLevel", "warn");
    Path out = args.length > 0 ? Path.of(args[0]) : Path.of("docs", "BENCHMARKS.md");
    new Benchmarks().run(out);
    System.exit(0);
  }

  /** Whether a section runs: all of them unless {@code -Dleversc.bench.only=a,b} names some. */
  private static boolean wanted(String section) {
    String only = System.getProperty("leversc.bench.only");
    return only == null || List.of(only.split(",")).contains(section);
  }

  private void say(String line) {
    System.out.println(line);
    lines.add(line);
  }

  /** Median milliseconds of {@code reps} runs after one warm-up. */
  private static double millis(int reps, Runnable r) {
    r.run();
    double[] t = new double[reps];
    for (int i = 0; i < reps; i++) {
      long t0 = System.nanoTime();
      r.run();
      t[i] = (System.nanoTime() - t0) / 1e6;
    }
    java.util.Arrays.sort(t);
    return t[reps / 2];
  }

  private static Scene scene(Volume v, int w, int h) {
    ParameterModel m = new ParameterModel(v);
    List<ChannelParams> ch = new ArrayList<>();
    for (ChannelParams c : m.render()) {
      ch.add(c.withAlpha(0.3));
    }
    return new Scene(
        v, m.view().withWorldRot(Mat3.rotation(1, 1, 0, 0.6).toColumnMajor4x4()), ch, false, w, h);
  }

  private static Volume volume(int side, int depth, int channels, int bits) {
    // The sample spheroid resampled: a realistic mix of empty and occupied space.
    Supplier<SampleSpheroid> s = () -> new SampleSpheroid(side, side, depth);
    SampleSpheroid one = s.get();
    if (channels == 2) {
      return VolumeLoader.load(one, LoadOptions.DEFAULT.withBitDepth(bits));
    }
    return VolumeLoader.load(
        new ChannelSubset(one, channels), LoadOptions.DEFAULT.withBitDepth(bits));
  }

  private void run(Path out) throws Exception {
    say("# Benchmarks");
    say("");
    say("Command: `bash scripts/bench` (writes this file). Date: " + LocalDate.now() + ".");
    say(
        "Machine: "
            + Runtime.getRuntime().availableProcessors()
            + " cores, "
            + System.getProperty("os.name")
            + " "
            + System.getProperty("os.arch")
            + ", Java "
            + System.getProperty("java.version")
            + ".");
    GlRenderer gl = new GlRenderer();
    CpuRenderer cpu = new CpuRenderer();
    say("GL: `" + gl.description() + "`; CPU: the reference renderer on all cores.");
    say("");
    say(
        "Frames are median milliseconds of several renders of a rotated view with translucent "
            + "channels (opacity 0.3), one sample per finest voxel spacing.");
    say("");
    if (wanted("table")) {
      renderTable(gl, cpu);
    }
    if (wanted("skipping")) {
      emptySpace(gl);
    }
    if (wanted("napari")) {
      napari(gl);
    }
    if (wanted("movie")) {
      movieLoop(gl);
    }
    if (wanted("loadfig")) {
      loadfig(gl);
    }
    gl.close();
    cpu.close();
    say("## Reading these numbers");
    say("");
    say(
        "- Where the GL is Mesa llvmpipe, \"GL\" is itself a CPU rasterizer sharing the same cores; its lead over the CPU reference here comes from empty-space skipping (the reference samples every step). On a real GPU the GL column drops by orders of magnitude.");
    say(
        "- The frame-time table renders with empty-space skipping on (the default), as users get it.");
    say(
        "- The movie loop polls `/drawComplete` every 20 ms as the Python client does; the server waits up to 100 ms for an outstanding frame before answering false.");
    say(
        "- Heap is measured in the benchmark's own process after full collections, so it also counts the client side of the transfer: an upper bound for the server.");
    say("- Not measured yet: a side-by-side napari run, volumes of 512³, GPU machines.");
    Files.writeString(out, String.join("\n", lines) + "\n", StandardCharsets.UTF_8);
    System.out.println("wrote " + out);
  }

  private void renderTable(Renderer gl, Renderer cpu) {
    say("## Frame time against volume and frame size");
    say("");
    say("| volume | channels | bits | frame | GL ms | CPU ms | CPU / GL |");
    say("| --- | --- | --- | --- | --- | --- | --- |");
    int[][] cases = {
      {64, 64, 2, 8, 256},
      {64, 64, 2, 8, 512},
      {128, 128, 1, 8, 512},
      {128, 128, 2, 8, 512},
      {128, 128, 4, 8, 512},
      {256, 128, 2, 8, 512},
      {256, 128, 2, 16, 512},
      {256, 256, 2, 8, 512},
      {256, 128, 2, 8, 1024},
    };
    for (int[] c : cases) {
      Volume v = volume(c[0], c[1], c[2], c[3]);
      Scene s = scene(v, c[4], c[4]);
      double g = millis(5, () -> gl.render(s));
      boolean cpuToo = (long) c[4] * c[4] * c[0] <= 512L * 512 * 256;
      double p = cpuToo ? millis(2, () -> cpu.render(s)) : Double.NaN;
      say(
          String.format(
              Locale.ROOT,
              "| %d×%d×%d | %d | %d | %d² | %.0f | %s | %s |",
              c[0],
              c[0],
              c[1],
              c[2],
              c[3],
              c[4],
              g,
              cpuToo ? String.format(Locale.ROOT, "%.0f", p) : "–",
              cpuToo ? String.format(Locale.ROOT, "%.1f", p / g) : "–"));
    }
    say("");
  }

  private void emptySpace(GlRenderer gl) {
    say("## Empty-space skipping on a sparse volume");
    say("");
    int n = 256;
    int nz = 128;
    byte[][] ch = new byte[2][n * n * nz];
    java.util.Random rnd = new java.util.Random(7);
    for (int k = 0; k < 12; k++) {
      int cx = 20 + rnd.nextInt(n - 40);
      int cy = 20 + rnd.nextInt(n - 40);
      int cz = 10 + rnd.nextInt(nz - 20);
      byte[] dst = ch[k % 2];
      for (int z = cz - 8; z <= cz + 8; z++) {
        for (int y = cy - 8; y <= cy + 8; y++) {
          for (int x = cx - 8; x <= cx + 8; x++) {
            double r2 = (x - cx) * (x - cx) + (y - cy) * (y - cy) + (z - cz) * (z - cz);
            int v = (int) Math.max(0, 255 * Math.exp(-r2 / 20) - 5);
            int i = x + n * (y + n * z);
            dst[i] = (byte) Math.max(dst[i] & 0xff, v);
          }
        }
      }
    }
    Volume v =
        VolumeLoader.load(
            new org.leversc.fiji.volume.RawUint8Source(
                new int[] {n, n, nz},
                new double[] {1, 1, 1},
                List.of("a", "b"),
                List.of(ch[0], ch[1])));
    Scene s = scene(v, 512, 512);
    double dark0 = s.channels().get(0).dark();
    byte[] occ =
        new org.leversc.fiji.volume.BrickMaxima(v, 0)
            .occupancy(new double[] {dark0, s.channels().get(1).dark()}, new double[] {1, 1});
    gl.setEmptySpaceSkipping(false);
    org.leversc.fiji.render.Frame full = gl.render(s);
    double without = millis(5, () -> gl.render(s));
    gl.setEmptySpaceSkipping(true);
    double with = millis(5, () -> gl.render(s));
    boolean same = gl.render(s).difference(full)[2] == 0;
    say(
        String.format(
            Locale.ROOT,
            "12 blobs in 256×256×128 (2 channels), %.1f %% of 8³ bricks occupied, 512² frame: %.0f ms"
                + " without, %.0f ms with skipping: **%.1f×** faster, frames %s.",
            100 * org.leversc.fiji.volume.BrickMaxima.occupiedFraction(occ),
            without,
            with,
            without / with,
            same ? "identical" : "DIFFERENT"));
    say("");
  }

  /**
   * The peer run: napari (vispy) in a subprocess on the same display renders the same volume with
   * the same colours and opacity curves at the same frame size; ours is then zoomed until it covers
   * as many pixels as napari's frame did, and timed.
   */
  private void napari(GlRenderer gl) throws Exception {
    say("## Side by side with napari");
    say("");
    String python = System.getProperty("leversc.bench.python");
    if (python == null) {
      say("Not run: no Python with napari was given (`-Dleversc.bench.python`).");
      say("");
      return;
    }
    int side = 256;
    int depth = 128;
    int frame = 512;
    // The spheroid on unit voxels, so that one sample per voxel step means the same in both.
    Volume spheroid = volume(side, depth, 2, 8);
    Volume v =
        VolumeLoader.load(
            new org.leversc.fiji.volume.RawUint8Source(
                new int[] {side, side, depth},
                new double[] {1, 1, 1},
                List.of("a", "b"),
                List.of(spheroid.bytes(0, 0), spheroid.bytes(0, 1))));
    Scene s0 = scene(v, frame, frame);
    Path raw = Files.createTempFile("leversc-bench", ".raw");
    Path tf = Files.createTempFile("leversc-bench", ".json");
    try (var out = Files.newOutputStream(raw)) {
      out.write(v.bytes(0, 0));
      out.write(v.bytes(0, 1));
    }
    // Each channel's colour and its opacity at every 8-bit value, as our transfer function has it.
    StringBuilder json = new StringBuilder("[");
    for (ChannelParams c : s0.channels()) {
      double[] rgb = c.color();
      json.append(json.length() > 1 ? "," : "")
          .append(
              String.format(
                  Locale.ROOT, "{\"color\":[%f,%f,%f],\"alpha\":[", rgb[0], rgb[1], rgb[2]));
      for (int i = 0; i < 256; i++) {
        double a =
            c.alpha() * TransferFunction.intensity(i / 255.0, c.dark(), c.medium(), c.bright());
        json.append(i > 0 ? "," : "").append(String.format(Locale.ROOT, "%.5f", a));
      }
      json.append("]}");
    }
    Files.writeString(tf, json.append("]").toString());
    Path log = Path.of("target", "napari-bench.log");
    Process p =
        new ProcessBuilder(
                python,
                "scripts/napari_frames.py",
                raw.toString(),
                "" + side,
                "" + side,
                "" + depth,
                "2",
                "" + frame,
                tf.toString(),
                "7",
                "target/bench-napari.png")
            .redirectError(log.toFile())
            .start();
    String result = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
    if (!p.waitFor(10, java.util.concurrent.TimeUnit.MINUTES) || p.exitValue() != 0) {
      throw new IllegalStateException("the napari run failed; see " + log);
    }
    Files.delete(raw);
    Files.delete(tf);
    com.fasterxml.jackson.databind.JsonNode n =
        new com.fasterxml.jackson.databind.ObjectMapper()
            .readTree(result.substring(result.lastIndexOf("\n{") + 1));
    double theirs = n.get("ms").asDouble();
    double target = n.get("covered").asDouble();
    // Covered area goes as 1 / distance², and the distance as 1 − zoom.
    Scene s = s0;
    double zoom = 0;
    for (int i = 0; i < 3; i++) {
      double got = covered(gl.render(s));
      zoom = 1 - (1 - zoom) * Math.sqrt(got / target);
      s = new Scene(v, s0.view().withZoom(zoom), s0.channels(), false, frame, frame);
    }
    Scene fitted = s;
    double ours = millis(5, () -> gl.render(fitted));
    gl.setEmptySpaceSkipping(false);
    double plain = millis(5, () -> gl.render(fitted));
    gl.setEmptySpaceSkipping(true);
    org.leversc.fiji.render.Frame last = gl.render(fitted);
    last.writePng(Path.of("target", "bench-leversc.png"));
    double mine = covered(last);
    say(
        String.format(
            Locale.ROOT,
            "The sample spheroid on a 256×256×128 grid of unit voxels, 2 channels, %d² frame, the"
                + " same colours and opacity curves (our transfer function with opacity 0.3,"
                + " tabulated into napari colormaps), translucent, one sample per voxel step, both"
                + " on `%s` in the same display. Our zoom is set so that both frames cover the same"
                + " pixels.",
            frame,
            n.get("gl").asText()));
    say("");
    say("| viewer | ms a frame | pixels covered |");
    say("| --- | --- | --- |");
    say(
        String.format(
            Locale.ROOT,
            "| napari %s (vispy %s), one translucent layer a channel | %.0f | %.0f %% |",
            n.get("napari").asText(),
            n.get("vispy").asText(),
            theirs,
            100 * target));
    say(String.format(Locale.ROOT, "| Leversc GL | %.0f | %.0f %% |", ours, 100 * mine));
    say(
        String.format(
            Locale.ROOT,
            "| Leversc GL without empty-space skipping | %.0f | %.0f %% |",
            plain,
            100 * mine));
    say("");
    say(
        String.format(
            Locale.ROOT,
            "Leversc takes **%.2f×** napari's frame time (%.2f× without empty-space skipping).",
            ours / theirs,
            plain / theirs));
    say("");
  }

  /** Fraction of pixels brighter than 8 in some component. */
  private static double covered(org.leversc.fiji.render.Frame f) {
    long n = 0;
    for (int rgb : f.rgb()) {
      if (Math.max(rgb >> 16 & 0xff, Math.max(rgb >> 8 & 0xff, rgb & 0xff)) > 8) {
        n++;
      }
    }
    return n / (double) f.rgb().length;
  }

  private void movieLoop(Renderer gl) throws Exception {
    say("## Scripted movie loop against the pure render rate");
    say("");
    Figure figure = new Figure(90, "bench", new Shared(gl), 512, 512, m -> {});
    figure.show(new SampleSpheroid());
    FigureServer server = FigureServer.start(figure, 0, ServerOptions.fromEnvironment());
    HttpClient http = HttpClient.newHttpClient();
    String base = "http://localhost:" + server.port();
    int frames = 20;
    Scene s = figure.scene(512, 512);
    double pure = millis(frames, () -> gl.render(s));
    long t0 = System.nanoTime();
    for (int i = 0; i < frames; i++) {
      double[] rot = Mat3.rotation(0, 1, 0, Math.toRadians(5 * i)).toColumnMajor4x4();
      StringBuilder json = new StringBuilder("{\"worldRot\": [");
      for (int k = 0; k < 16; k++) {
        json.append(k > 0 ? "," : "").append(rot[k]);
      }
      post(http, base + "/viewParams", json.append("]}").toString());
      while (!get(http, base + "/drawComplete").equals("true")) {
        Thread.sleep(20); // as the Python client polls
      }
      http.send(
          HttpRequest.newBuilder(URI.create(base + "/screenCap?format=rgb")).build(),
          HttpResponse.BodyHandlers.ofByteArray());
    }
    double loop = (System.nanoTime() - t0) / 1e6 / frames;
    say(
        String.format(
            Locale.ROOT,
            "Sample spheroid (160×160×80, 2 channels), 512² frames, %d frames: pure render %.0f ms"
                + " a frame, set params → drawComplete → screenCap (raw) %.0f ms a frame: the loop"
                + " runs at **%.0f %%** of the render rate.",
            frames,
            pure,
            loop,
            100 * pure / loop));
    say("");
    server.close();
  }

  private void loadfig(Renderer gl) throws Exception {
    say("## /loadfig throughput against a plain loopback transfer");
    say("");
    int side = 256;
    int depth = 128;
    int channels = 4;
    long bytes = (long) side * side * depth * channels;
    byte[] body = LoadfigBody.build(side, depth, channels);
    Figure figure = new Figure(91, "bench", new Shared(gl), 256, 256, m -> {});
    FigureServer server = FigureServer.start(figure, 0, ServerOptions.fromEnvironment());
    Javalin sink =
        Javalin.create(c -> c.showJavalinBanner = false)
            .post(
                "/sink",
                ctx -> {
                  try (InputStream in = ctx.req().getInputStream()) {
                    in.transferTo(java.io.OutputStream.nullOutputStream());
                  }
                  ctx.result("ok");
                })
            .start("127.0.0.1", 0);
    HttpClient http = HttpClient.newHttpClient();
    Runtime rt = Runtime.getRuntime();
    System.gc();
    long heapBefore = rt.totalMemory() - rt.freeMemory();
    double upload =
        millis(
            3,
            () ->
                send(
                    http,
                    "http://localhost:" + server.port() + "/loadfig",
                    body,
                    LoadfigBody.CONTENT_TYPE));
    System.gc();
    long heapAfter = rt.totalMemory() - rt.freeMemory();
    double plain =
        millis(
            3,
            () ->
                send(
                    http,
                    "http://localhost:" + sink.port() + "/sink",
                    body,
                    "application/octet-stream"));
    double mb = body.length / 1e6;
    say(
        String.format(
            Locale.ROOT,
            "%d×%d×%d, %d channels (%.0f MB): /loadfig %.0f ms (%.0f MB/s), plain loopback POST of"
                + " the same bytes to a discarding endpoint %.0f ms (%.0f MB/s): **%.0f %%** of"
                + " loopback.",
            side,
            side,
            depth,
            channels,
            mb,
            upload,
            mb / upload * 1000,
            plain,
            mb / plain * 1000,
            100 * plain / upload));
    say("");
    say(
        String.format(
            Locale.ROOT,
            "Heap held by the shown image after the upload: %.2f bytes a voxel of all channels"
                + " (%.0f MB for %.0f MB of voxels).",
            (heapAfter - heapBefore) / (double) bytes,
            (heapAfter - heapBefore) / 1e6,
            bytes / 1e6));
    say("");
    sink.stop();
    server.close();
  }

  private static long usedHeap() {
    Runtime rt = Runtime.getRuntime();
    for (int i = 0; i < 3; i++) {
      System.gc();
    }
    return rt.totalMemory() - rt.freeMemory();
  }

  private static void send(HttpClient http, String url, byte[] body, String type) {
    try {
      HttpResponse<String> r =
          http.send(
              HttpRequest.newBuilder(URI.create(url))
                  .header("Content-Type", type)
                  .POST(HttpRequest.BodyPublishers.ofByteArray(body))
                  .build(),
              HttpResponse.BodyHandlers.ofString());
      if (r.statusCode() != 200) {
        throw new IllegalStateException(url + " → " + r.statusCode() + " " + r.body());
      }
    } catch (Exception e) {
      throw new IllegalStateException(e);
    }
  }

  private static void post(HttpClient http, String url, String json) {
    send(http, url, json.getBytes(StandardCharsets.UTF_8), "application/json");
  }

  private static String get(HttpClient http, String url) throws Exception {
    return http.send(
            HttpRequest.newBuilder(URI.create(url)).build(), HttpResponse.BodyHandlers.ofString())
        .body();
  }

  /** A renderer shared by several figures in one benchmark (closing it is the owner's job). */
  private record Shared(Renderer r) implements Renderer {
    public String description() {
      return r.description();
    }

    public org.leversc.fiji.render.RenderLimits limits() {
      return r.limits();
    }

    public org.leversc.fiji.render.Frame render(Scene s) {
      return r.render(s);
    }

    public void close() {}
  }
}
