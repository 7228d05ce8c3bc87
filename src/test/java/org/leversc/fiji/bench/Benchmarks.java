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
import org.leversc.fiji.params.FigureState;
import org.leversc.fiji.render.CpuRenderer;
import org.leversc.fiji.render.Frame;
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
    FigureState m = FigureState.of(v);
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
    if (wanted("firstframe")) {
      firstFrame();
    }
    if (wanted("movie")) {
      movieLoop(gl);
    }
    if (wanted("drag")) {
      dragPreview();
    }
    if (wanted("loadfig")) {
      loadfig(gl);
    }
    gl.close();
    cpu.close();
    say("## Reading these numbers");
    say("");
    say(
        "- Where the GL is Mesa llvmpipe, \"GL\" is itself a CPU rasterizer sharing the same cores; on a real GPU the GL column drops by orders of magnitude. llvmpipe runs both sides of every branch, so the raycaster is compiled per channel count, with or without skipping and opacity correction, instead of testing uniforms per sample (2.6× on this machine).");
    say(
        "- The frame-time table renders with empty-space skipping on (the default), as users get it; the CPU reference samples every step.");
    say(
        "- The napari run uses napari's own drawing path minus the widget: vispy renders the canvas into an offscreen buffer and reads it back, as our offscreen renderer does (`viewer.screenshot(size=…)` resizes the widget and draws several times, which would be unfair to it). Its stock colormaps are opaque at every value, so each channel gets a colormap holding our opacity curve; napari blends layers one after another, we composite channels per sample.");
    say(
        "- The movie loop polls `/drawComplete` every 20 ms as the Python client does, over HTTP/1.1 with keep-alive as `requests` uses it; the server starts each frame when the parameters arrive and waits up to 250 ms for it before answering false. What remains, the difference of the two times above, is three HTTP round trips and the capture, on the two cores llvmpipe also renders on; PNG captures are encoded in parallel bands at the fastest deflate level. On a GPU frames take milliseconds, so the same overhead weighs far more there.");
    say(
        "- /loadfig: an lbin part of four channels is read from the request straight into the array the volume keeps (and the GL uploads from), the length its header declares, the multipart delimiter looked for only where the part should end, so what remains is the cost of fresh memory: the JVM zeroes a new array and the kernel maps and zeroes its pages (page faults: transparent huge pages, which the launchers ask for where the kernel offers them, cut their number 512-fold). Hence the second baseline, a server that only reads the bytes into one fresh array, and /loadfig's ratio to it (70 % to 100 % over the runs made while building this; 56–60 % of the discarding loopback once parts were read by their declared length). With the whole heap touched in advance (`-Xms8g -XX:+AlwaysPreTouch`, not a setting for a desktop application) one run here reached 59 % of the discarding loopback.");
    say("- Not measured here: GPU machines (none was lent to this run).");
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
      {512, 512, 2, 8, 512},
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
            org.leversc.fiji.volume.RawUint8Source.ofChannels(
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
            org.leversc.fiji.volume.RawUint8Source.ofChannels(
                new int[] {side, side, depth},
                new double[] {1, 1, 1},
                List.of("a", "b"),
                List.of(spheroid.channelBytes(0, 0), spheroid.channelBytes(0, 1))));
    Scene s0 = scene(v, frame, frame);
    Path raw = Files.createTempFile("leversc-bench", ".raw");
    Path tf = Files.createTempFile("leversc-bench", ".json");
    try (var out = Files.newOutputStream(raw)) {
      out.write(v.channelBytes(0, 0));
      out.write(v.channelBytes(0, 1));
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

  /**
   * The Fiji path: an ImagePlus handed to the service, until the window has painted a frame that
   * shows it (window, GL context, shader compilation, texture upload and brick maxima included).
   */
  /**
   * The preview rate while the user drags: the sample at 800×600 with previews at half resolution,
   * one small rotation after another, each waited for until its preview is delivered, with the
   * scale bar and axes drawn and without them.
   */
  private void dragPreview() throws Exception {
    say("## Drag preview rate");
    say("");
    double[] fps = new double[2];
    for (int k = 0; k < 2; k++) {
      boolean overlays = k == 0;
      try (org.leversc.fiji.figure.Figure f =
          new org.leversc.fiji.figure.Figure(9, "drag", new GlRenderer(), 800, 600, m -> {})) {
        f.show(new SampleSpheroid());
        if (!overlays) {
          f.model().update(s -> s.withUi(s.ui().with("scaleBar", "none").with("axes", "none")));
        }
        f.setPreviewScale(0.5);
        java.util.concurrent.atomic.AtomicLong shown =
            new java.util.concurrent.atomic.AtomicLong(-1);
        Object lock = new Object();
        f.addFrameListener(
            (frame, version, preview) -> {
              if (preview) {
                synchronized (lock) {
                  shown.set(version);
                  lock.notifyAll();
                }
              }
            });
        int warm = 3;
        int steps = 30;
        long t0 = 0;
        for (int i = 0; i < warm + steps; i++) {
          if (i == warm) {
            t0 = System.nanoTime();
          }
          f.model()
              .update(
                  s ->
                      s.withView(
                          s.view()
                              .withWorldRot(
                                  Mat3.rotation(0, 1, 0, 0.03)
                                      .times(s.view().rotation())
                                      .toColumnMajor4x4())));
          long v = f.version();
          f.requestDraw();
          synchronized (lock) {
            long deadline = System.currentTimeMillis() + 30_000;
            while (shown.get() < v && System.currentTimeMillis() < deadline) {
              lock.wait(100);
            }
          }
        }
        fps[k] = steps / ((System.nanoTime() - t0) / 1e9);
      }
    }
    say(
        String.format(
            java.util.Locale.ROOT,
            "The sample spheroid (160×160×80, 2 channels) in an 800×600 view, previews at half"
                + " resolution (400×300) as while dragging, 30 rotations each waited for until its"
                + " preview is delivered: **%.1f fps** with the scale bar and axes drawn over each"
                + " frame, %.1f fps without them.",
            fps[0],
            fps[1]));
    say("");
  }

  private void firstFrame() throws Exception {
    say("## From an ImagePlus to the first frame on screen");
    say("");
    ij.ImagePlus imp =
        org.leversc.fiji.volume.ImagePlusExport.toImagePlus(
            new SampleSpheroid(256, 256, 128), "spheroid");
    org.scijava.Context context =
        new org.scijava.Context(org.leversc.fiji.plugin.LeverscService.class);
    try {
      var lsc = context.service(org.leversc.fiji.plugin.LeverscService.class);
      long t0 = System.nanoTime();
      var figure = lsc.show(imp);
      var view = figure.window().renderArea().surface();
      org.leversc.fiji.render.Frame shown;
      do {
        shown = view.nextPaintedFrame().get(2, java.util.concurrent.TimeUnit.MINUTES);
      } while (covered(shown) == 0);
      double ms = (System.nanoTime() - t0) / 1e6;
      say(
          String.format(
              Locale.ROOT,
              "The sample spheroid as a 256×256×128, 2-channel 8-bit ImagePlus: %.0f ms from"
                  + " `LeverscService.show` to the first painted frame that shows it (%d×%d"
                  + " pixels), opening the window included.",
              ms,
              shown.width(),
              shown.height()));
      say("");
    } finally {
      context.dispose();
    }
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
    HttpClient http = HttpClient.newBuilder().version(HttpClient.Version.HTTP_1_1).build();
    String base = "http://localhost:" + server.port();
    int frames = 20;
    Scene s = Scene.of(figure.state(), 512, 512);
    // PNG is what the LEVERSC clients capture; raw pixels are this viewer's option for scripts.
    // Each is timed once warm (one untimed frame first), and the three are taken in turn, three
    // rounds, so that the machine's drift reaches all alike; medians of the rounds.
    String[] formats = {"png", "rgb"};
    gl.render(s);
    for (String format : formats) {
      movieFrame(http, base, rotation(frames), format);
    }
    int rounds = 3;
    double[][] t = new double[3][rounds];
    for (int r = 0; r < rounds; r++) {
      // The pure rate: the same views rendered directly, one after another.
      long p0 = System.nanoTime();
      for (int i = 0; i < frames; i++) {
        gl.render(s.withView(s.view().withWorldRot(rotation(i))));
      }
      t[0][r] = (System.nanoTime() - p0) / 1e6 / frames;
      for (int k = 0; k < 2; k++) {
        long t0 = System.nanoTime();
        for (int i = 0; i < frames; i++) {
          movieFrame(http, base, rotation(i), formats[k]);
        }
        t[k + 1][r] = (System.nanoTime() - t0) / 1e6 / frames;
      }
    }
    for (double[] x : t) {
      java.util.Arrays.sort(x);
    }
    double pure = t[0][rounds / 2];
    double[] loop = {t[1][rounds / 2], t[2][rounds / 2]};
    Frame shot = figure.capture();
    double ours = millis(10, shot::png);
    double imageio =
        millis(
            3,
            () -> {
              try {
                javax.imageio.ImageIO.write(
                    shot.toImage(), "png", java.io.OutputStream.nullOutputStream());
              } catch (java.io.IOException e) {
                throw new java.io.UncheckedIOException(e);
              }
            });
    say(
        String.format(
            Locale.ROOT,
            "Sample spheroid (160×160×80, 2 channels), 512² frames, %d views: rendering them"
                + " directly %.0f ms a frame; set params → drawComplete → screenCap %.0f ms a frame"
                + " with PNG captures, as the LEVERSC clients make them: **%.0f %%** of the render"
                + " rate; %.0f ms a frame (%.0f %%) with raw captures (`format=rgb`).",
            frames,
            pure,
            loop[0],
            100 * pure / loop[0],
            loop[1],
            100 * pure / loop[1]));
    say("");
    say(
        String.format(
            Locale.ROOT,
            "PNG encoding of one such frame: %.1f ms (ImageIO's writer: %.1f ms, %.1f× as long).",
            ours,
            imageio,
            imageio / ours));
    say("");
    server.close();
  }

  /** One frame as a script makes it: set the view, wait for the frame, capture it. */
  private static void movieFrame(HttpClient http, String base, double[] rot, String format)
      throws Exception {
    StringBuilder json = new StringBuilder("{\"worldRot\": [");
    for (int k = 0; k < 16; k++) {
      json.append(k > 0 ? "," : "").append(rot[k]);
    }
    post(http, base + "/viewParams", json.append("]}").toString());
    while (!get(http, base + "/drawComplete").equals("true")) {
      Thread.sleep(20); // as the Python client polls
    }
    http.send(
        HttpRequest.newBuilder(URI.create(base + "/screenCap?format=" + format)).build(),
        HttpResponse.BodyHandlers.ofByteArray());
  }

  /** The movie's i-th view: 5° steps about y. */
  private static double[] rotation(int i) {
    return Mat3.rotation(0, 1, 0, Math.toRadians(5 * i)).toColumnMajor4x4();
  }

  private void loadfig(Renderer gl) throws Exception {
    say("## /loadfig throughput against a plain loopback transfer");
    say("");
    int side = 512;
    int depth = 256;
    int channels = 4;
    long voxelBytes = (long) side * side * depth * channels;
    Path body = Files.createTempFile("leversc-bench", ".loadfig");
    LoadfigBody.write(body, side, depth, channels);
    long bodyBytes = Files.size(body);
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
            .post(
                "/keep",
                ctx -> {
                  // The least a server that keeps the bytes must do: one fresh array, filled.
                  byte[] all = new byte[(int) ctx.req().getContentLengthLong()];
                  try (InputStream in = ctx.req().getInputStream()) {
                    if (in.readNBytes(all, 0, all.length) != all.length) {
                      throw new IllegalStateException("short body");
                    }
                  }
                  ctx.result(Integer.toString(all[all.length - 1]));
                })
            .start("127.0.0.1", 0);
    String upload = "http://127.0.0.1:" + server.port() + "/loadfig";
    String plain = "http://127.0.0.1:" + sink.port() + "/sink";
    String keep = "http://127.0.0.1:" + sink.port() + "/keep";
    // The client is curl in its own process, so the heap measured here is the server's alone.
    curl(body, plain); // warm both paths up once
    List<java.lang.management.MemoryPoolMXBean> pools = new ArrayList<>();
    for (var pool : java.lang.management.ManagementFactory.getMemoryPoolMXBeans()) {
      if (pool.getType() == java.lang.management.MemoryType.HEAP) {
        pools.add(pool);
      }
    }
    long before = usedHeap();
    pools.forEach(java.lang.management.MemoryPoolMXBean::resetPeakUsage);
    double first = curl(body, upload);
    long peak = 0;
    for (var pool : pools) {
      peak += pool.getPeakUsage().getUsed();
    }
    long after = usedHeap();
    int runs = 5;
    double[] up = new double[runs];
    double[] loop = new double[runs];
    double[] kept = new double[runs];
    for (int i = 0; i < runs; i++) {
      up[i] = curl(body, upload);
      loop[i] = curl(body, plain);
      kept[i] = curl(body, keep);
    }
    java.util.Arrays.sort(up);
    java.util.Arrays.sort(loop);
    java.util.Arrays.sort(kept);
    double mb = bodyBytes / 1e6;
    double u = up[runs / 2];
    double l = loop[runs / 2];
    double k = kept[runs / 2];
    say(
        String.format(
            Locale.ROOT,
            "%d×%d×%d, %d channels (%.0f MB), sent by curl, medians of %d taken in turn: /loadfig"
                + " %.0f ms (%.0f MB/s; the first, into an empty figure, %.0f ms); plain loopback"
                + " POST of the same bytes to a discarding endpoint of the same server stack %.0f ms"
                + " (%.0f MB/s): **%.0f %%** of loopback; to an endpoint that only reads them into"
                + " one fresh array %.0f ms (%.0f MB/s): /loadfig at %.0f %% of that.",
            side,
            side,
            depth,
            channels,
            mb,
            runs,
            u,
            mb / u * 1000,
            first,
            l,
            mb / l * 1000,
            100 * l / u,
            k,
            mb / k * 1000,
            100 * k / u));
    say("");
    say(
        "JVM options: "
            + String.join(
                " ",
                java.lang.management.ManagementFactory.getRuntimeMXBean()
                    .getInputArguments()
                    .stream()
                    .filter(a -> a.startsWith("-XX") || a.startsWith("-Xm"))
                    .toList())
            + ".");
    say("");
    say(
        String.format(
            Locale.ROOT,
            "Server heap for the first upload: retained %.2f× the bytes sent (%.0f MB), peak at"
                + " most %.2f× (%.0f MB; the sum of each heap pool's peak).",
            (after - before) / (double) bodyBytes,
            (after - before) / 1e6,
            (peak - before) / (double) bodyBytes,
            (peak - before) / 1e6));
    say("");
    sink.stop();
    server.close();
    Files.delete(body);
    if (voxelBytes > bodyBytes) {
      throw new IllegalStateException("the body is smaller than its voxels");
    }
  }

  /** POSTs a file with curl; returns its total time in milliseconds. */
  private static double curl(Path file, String url) throws Exception {
    Process p =
        new ProcessBuilder(
                "curl",
                "-sS",
                "-f",
                "-o",
                "/dev/null",
                "-w",
                "%{time_total}",
                "-X",
                "POST",
                "-H",
                "Content-Type: " + LoadfigBody.CONTENT_TYPE,
                "-H",
                "Expect:",
                "-T",
                file.toString(),
                url)
            .redirectError(ProcessBuilder.Redirect.INHERIT)
            .start();
    String out = new String(p.getInputStream().readAllBytes(), StandardCharsets.US_ASCII).trim();
    if (p.waitFor() != 0) {
      throw new IllegalStateException("curl " + url + " failed");
    }
    return Double.parseDouble(out) * 1000;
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
