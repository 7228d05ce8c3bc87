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
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.function.Supplier;
import org.leversc.fiji.figure.Figure;
import org.leversc.fiji.http.FigureServer;
import org.leversc.fiji.http.ServerOptions;
import org.leversc.fiji.math.Mat3;
import org.leversc.fiji.math.TransferFunction;
import org.leversc.fiji.params.ChannelParams;
import org.leversc.fiji.params.FigureState;
import org.leversc.fiji.params.UiElement;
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
  private final Map<String, String> sections = new LinkedHashMap<>();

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

  /** A section's body, which says its lines. */
  private interface Body {
    void run() throws Exception;
  }

  /** Runs a section where it is wanted and keeps what it said, to replace its part of the file. */
  private void section(String name, Body body) throws Exception {
    if (!wanted(name)) {
      return;
    }
    int from = lines.size();
    body.run();
    sections.put(name, String.join("\n", lines.subList(from, lines.size())));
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
    say(
        "Command: `bash scripts/bench` (updates the sections it runs, each between its markers)."
            + " Date: "
            + LocalDate.now()
            + ".");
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
    int head = lines.size();
    say("");
    section("table", () -> renderTable(gl, cpu));
    section("skipping", () -> emptySpace(gl));
    section("napari", () -> napari(gl));
    section("persample", () -> perSample(gl));
    section("firstframe", this::firstFrame);
    section("movie", () -> movieLoop(gl));
    section("drag", this::dragPreview);
    section("capture", () -> capturePaths(gl));
    section("loadfig", () -> loadfig(gl));
    section("time", () -> timeSteps(gl));
    section("play", this::play);
    section("bricked", () -> bricked(gl));
    gl.close();
    cpu.close();
    int notes = lines.size();
    say("## Reading these numbers");
    say("");
    say(
        "- Where the GL is Mesa llvmpipe, \"GL\" is itself a CPU rasterizer sharing the same cores; on a real GPU the GL column drops by orders of magnitude. llvmpipe runs both sides of every branch, so the raycaster is compiled per channel count, with or without skipping and opacity correction, compositing or MIP, instead of testing uniforms per sample (2.6× on this machine). For the same reason its loop holds only what every step needs: the transfer function is evaluated without branches from per-frame coefficients, the clip range and the grid's place along the ray are found once per ray, and the ray's state is a few vectors (every value live across the loop holds a register of 8 pixels, and more than there are registers spill on every step). Each frame also picks the cheapest exact form of the compositing for its channels' parameters (render.ShadingForm: one visible colour telescopes, colours that cannot saturate keep one weight a channel, a linear or monotone transfer function drops clamps, and a polynomial checked to float rounding replaces the opacity correction's power where no sample can be nearly opaque). A loop that may end after every sample leaves the shader compiler one sample to schedule at a time, so compositing tests for early termination once every four samples (each later sample of a group taken only while the ray goes on: the same samples).");
    say(
        "- Empty-space skipping costs a brick lookup whose result decides where the next step starts, a chain of dependent operations the loop waits on: on the dense volume, one lookup a sample made frames 1.7× as long. The raycaster therefore looks up once every two samples, and uses skipping only where at most half of the bricks are occupied (a per-frame choice; frames are identical either way). On the dense scene every brick is occupied, so skipping is off there and the two napari columns differ only by noise.");
    say(
        "- The per-sample table divides by the samples the rays hold, so it is the cost of a sample that is taken; its floor fetches one texel (all its channels) a sample and sums them, with the same rays, steps and loop. MIP applies the transfer function once per pixel (it is non-decreasing, so the largest output is the output of the largest value), so its loop is the fetch and a max.");
    say(
        "- This machine is shared with other jobs: each ratio comes from one run with both sides timed in it, and the run-to-run spread is 10–20 %.");
    say(
        "- The frame-time table renders with empty-space skipping on (the default), as users get it; the CPU reference samples every step.");
    say(
        "- The napari run uses napari's own drawing path minus the widget: vispy renders the canvas into an offscreen buffer and reads it back, as our offscreen renderer does (`viewer.screenshot(size=…)` resizes the widget and draws several times, which would be unfair to it). Its stock colormaps are opaque at every value, so each channel gets a colormap holding our opacity curve; napari blends layers one after another, we composite channels per sample.");
    say(
        "- The movie loop polls `/drawComplete` every 20 ms as the Python client does, over HTTP/1.1 with keep-alive as `requests` uses it; the server starts each frame when the parameters arrive and waits up to 250 ms for it before answering false. What remains, the difference of the two times above, is three HTTP round trips and the capture, on the two cores llvmpipe also renders on; PNG captures are encoded in parallel bands at the fastest deflate level. On a GPU frames take milliseconds, so the same overhead weighs far more there.");
    say(
        "- /loadfig: an lbin part of four channels is read from the request straight into the array the volume keeps (and the GL uploads from), the length its header declares, the multipart delimiter looked for only where the part should end, so what remains is the cost of fresh memory: the JVM zeroes a new array and the kernel maps and zeroes its pages (page faults: transparent huge pages, which the launchers ask for where the kernel offers them, cut their number 512-fold). Hence the second baseline, a server that only reads the bytes into one fresh array, and /loadfig's ratio to it (70 % to 100 % over the runs made while building this; 56–60 % of the discarding loopback once parts were read by their declared length). With the whole heap touched in advance (`-Xms8g -XX:+AlwaysPreTouch`, not a setting for a desktop application) one run here reached 59 % of the discarding loopback.");
    say("- Not measured here: GPU machines (none was lent to this run).");
    // Only the sections run are replaced: the browser view's, the out-of-core run's and every
    // section not run now keep their results.
    String text =
        Files.exists(out)
            ? Files.readString(out, StandardCharsets.UTF_8)
            : String.join("\n", lines.subList(0, head))
                + "\n\n"
                + String.join("\n", lines.subList(notes, lines.size()))
                + "\n";
    Files.writeString(
        out,
        BenchmarkSections.merge(text, sections, LocalDate.now().toString()),
        StandardCharsets.UTF_8);
    System.out.println("updated " + sections.keySet() + " in " + out);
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

  /**
   * Stepping {@code time} through a series that fits the GPU against a still frame: each time point
   * keeps its textures and brick maxima, so a step should cost what a still frame costs.
   */
  private void timeSteps(GlRenderer gl) {
    say("## Stepping time against a still frame");
    say("");
    int frames = 8;
    org.leversc.fiji.volume.VoxelSource series = movingSpheroid(256, 128, frames);
    Volume v = VolumeLoader.load(series, LoadOptions.DEFAULT.withBitDepth(16));
    Scene s = scene(v, 512, 512);
    for (int t = 0; t < frames; t++) {
      gl.render(s.withView(s.view().withTime(t))); // each point uploaded once
    }
    int[] k = {0};
    double still = millis(9, () -> gl.render(s));
    double step = millis(9, () -> gl.render(s.withView(s.view().withTime(k[0]++ % frames))));
    double again = millis(9, () -> gl.render(s));
    double stillMean = (still + again) / 2;
    int[] resident = gl.residentTimePoints();
    say(
        String.format(
            Locale.ROOT,
            "256×256×128, 2 channels, 16-bit, %d time points (%d MiB on the GPU, %d resident), 512²"
                + " frame: a still frame %.0f ms (median, measured before and after), a frame"
                + " that steps time %.0f ms: **%.2f×** a still frame.",
            frames,
            (v.bytesPerFrame() * frames) >> 20,
            resident[0],
            stillMean,
            step,
            step / stillMean));
    say("");
  }

  /** The sample spheroid as a time series: each time point it moved by 3 voxels in x. */
  private static org.leversc.fiji.volume.VoxelSource movingSpheroid(int n, int nz, int frames) {
    SampleSpheroid one = new SampleSpheroid(n, n, nz);
    return new org.leversc.fiji.volume.VoxelSource() {
      public int sizeX() {
        return n;
      }

      public int sizeY() {
        return n;
      }

      public int sizeZ() {
        return nz;
      }

      public int channels() {
        return 2;
      }

      public int frames() {
        return frames;
      }

      public double[] voxelSize() {
        return one.voxelSize();
      }

      public String channelName(int c) {
        return one.channelName(c);
      }

      public void readPlane(int t, int c, int z, float[] dest) {
        float[] plane = new float[n * n];
        one.readPlane(0, c, z, plane);
        for (int y = 0; y < n; y++) {
          for (int x = 0; x < n; x++) {
            dest[x + n * y] = plane[Math.floorMod(x - 3 * t, n) + n * y];
          }
        }
      }
    };
  }

  /**
   * Play against a still frame through a figure's render path, frames delivered as the window gets
   * them: stepping {@code time} as Play does against redrawing one time point (a tiny rotation back
   * and forth), first as fast as frames come, then paced by the window's Play timer with a series
   * that does not fit the GPU budget, with and without prefetching the next point.
   */
  private void play() throws Exception {
    say("## Play against a still frame");
    say("");
    int frames = 8;
    int n = 160;
    int nz = 80;
    Volume v;
    java.util.function.UnaryOperator<FigureState> play =
        s -> s.withView(s.view().withTime((s.view().time() + 1) % s.frames()));
    int[] turn = {0};
    java.util.function.UnaryOperator<FigureState> still =
        s ->
            s.withView(
                s.view()
                    .withWorldRot(
                        Mat3.rotation(0, 1, 0, (turn[0]++ % 2 == 0 ? 1 : -1) * 0.002)
                            .times(s.view().rotation())
                            .toColumnMajor4x4()));
    GlRenderer gl = new GlRenderer();
    double[] fast;
    double[] paced;
    int[] fitResident;
    try (Figure f = new Figure(9, "play", gl, 512, 512, m -> {})) {
      v = f.show(movingSpheroid(n, nz, frames));
      fast = new double[2];
      double[] a = drive(f, still, 24, 0);
      double[] b = drive(f, play, 24, 0);
      double[] c = drive(f, still, 24, 0);
      fast[0] = (a[0] + c[0]) / 2;
      fast[1] = b[0];
      fitResident = gl.residentTimePoints();
      // A budget of two time points: the window's Play timer (250 ms), with the prefetch.
      gl.setTimePointBudget(2 * f.volume().bytesPerFrame());
      drive(f, play, frames, 0); // reach a steady state of the cache
      paced = new double[3];
      paced[0] = drive(f, still, 16, 250)[1];
      int[] before = gl.residentTimePoints();
      paced[1] = drive(f, play, 16, 250)[1];
      int[] after = gl.residentTimePoints();
      paced[2] = after[2] - before[2]; // frames that had to upload their point
    }
    // The same without the hint: a renderer that forwards everything but the prefetch.
    GlRenderer bare = new GlRenderer();
    double noPrefetch;
    double noPrefetchStill;
    int noPrefetchUploads;
    Renderer forwarding =
        new Renderer() {
          public String description() {
            return bare.description();
          }

          public org.leversc.fiji.render.RenderLimits limits() {
            return bare.limits();
          }

          public Frame render(Scene scene) {
            return bare.render(scene);
          }

          public void close() {
            bare.close();
          }
        };
    try (Figure f = new Figure(9, "play", forwarding, 512, 512, m -> {})) {
      f.show(movingSpheroid(n, nz, frames));
      bare.setTimePointBudget(2 * f.volume().bytesPerFrame());
      drive(f, play, frames, 0);
      noPrefetchStill = drive(f, still, 16, 250)[1];
      int before = bare.residentTimePoints()[2];
      noPrefetch = drive(f, play, 16, 250)[1];
      noPrefetchUploads = bare.residentTimePoints()[2] - before;
    }
    say(
        String.format(
            Locale.ROOT,
            "%d×%d×%d, 2 channels, %d-bit, %d time points (%d MiB), a 512×512 view; each step"
                + " waits until its full frame is delivered to the figure's frame listeners, as the"
                + " window's view gets it.",
            n,
            n,
            nz,
            v.bitDepth(),
            frames,
            (v.bytesPerFrame() * frames) >> 20));
    say("");
    say(
        String.format(
            Locale.ROOT,
            "- As fast as frames come, the series on the GPU (%d resident): still %.1f fps (before"
                + " and after), Play %.1f fps: **%.0f %%** of the still frame rate.",
            fitResident[0],
            fast[0],
            fast[1],
            100 * fast[1] / fast[0]));
    say(
        String.format(
            Locale.ROOT,
            "- Paced by the window's Play timer (a step every 250 ms), a GPU budget of 2 of the %d"
                + " time points: from a step to its frame %.0f ms still, %.0f ms playing with the"
                + " next point prefetched (%.0f of the 18 steps, 2 warm-ups included, uploaded"
                + " their own point); without the prefetch (another renderer, same run) %.0f ms"
                + " still, %.0f ms playing (%d of the 18 steps).",
            frames,
            paced[0],
            paced[1],
            paced[2],
            noPrefetchStill,
            noPrefetch,
            noPrefetchUploads));
    say("");
  }

  /**
   * Applies {@code step} {@code count} times after two warm-ups, each waited for until its full
   * frame is delivered, one every {@code periodMs} (0: at once).
   *
   * @return frames a second over the timed steps, and the median milliseconds from a step to its
   *     frame
   */
  private static double[] drive(
      Figure f, java.util.function.UnaryOperator<FigureState> step, int count, long periodMs)
      throws InterruptedException {
    java.util.concurrent.atomic.AtomicLong shown = new java.util.concurrent.atomic.AtomicLong(-1);
    Object lock = new Object();
    org.leversc.fiji.figure.FrameListener l =
        (frame, version, preview) -> {
          if (!preview) {
            synchronized (lock) {
              shown.set(version);
              lock.notifyAll();
            }
          }
        };
    f.addFrameListener(l);
    try {
      int warm = 2;
      double[] latency = new double[count];
      long t0 = 0;
      long next = System.nanoTime();
      for (int i = 0; i < warm + count; i++) {
        if (periodMs > 0) {
          long wait = (next - System.nanoTime()) / 1_000_000;
          if (wait > 0) {
            Thread.sleep(wait);
          }
          next = Math.max(next, System.nanoTime()) + periodMs * 1_000_000;
        }
        if (i == warm) {
          t0 = System.nanoTime();
        }
        long s0 = System.nanoTime();
        f.model().update(step);
        long v = f.version();
        f.requestDraw(); // as the window's view asks for each change
        synchronized (lock) {
          long deadline = System.currentTimeMillis() + 20_000;
          while (shown.get() < v && System.currentTimeMillis() < deadline) {
            lock.wait(100);
          }
        }
        if (i >= warm) {
          latency[i - warm] = (System.nanoTime() - s0) / 1e6;
        }
      }
      java.util.Arrays.sort(latency);
      return new double[] {count / ((System.nanoTime() - t0) / 1e9), latency[count / 2]};
    } finally {
      f.removeFrameListener(l);
    }
  }

  /**
   * A multiresolution frame against the in-core frame of the same level: level 0 of a generated
   * pyramid drawn from all its bricks over the coarse volume, and its own in-core volume, both with
   * empty-space skipping off (the bricked path has none yet); and the first bricked frame, which
   * uploads the bricks.
   */
  private void bricked(GlRenderer gl) {
    say("## A multiresolution frame against the in-core frame of the same level");
    say("");
    org.leversc.fiji.render.TestPyramid p =
        org.leversc.fiji.render.TestPyramid.smooth(2, 256, 256, 128, 3);
    org.leversc.fiji.volume.multires.BrickView all = p.levelView(0);
    Scene b = p.scene(512, 512, new double[] {128, 128, 64}, all);
    List<ChannelParams> ch = b.channels().stream().map(c -> c.withAlpha(0.3)).toList();
    b =
        b.withChannels(ch)
            .withView(b.view().withWorldRot(Mat3.rotation(1, 1, 0, 0.6).toColumnMajor4x4()));
    Scene bricked = b;
    Scene inCore = p.levelScene(0, bricked);
    gl.setEmptySpaceSkipping(false);
    long t0 = System.nanoTime();
    gl.render(bricked);
    double first = (System.nanoTime() - t0) / 1e6;
    double[] t = new double[2];
    for (int round = 0; round < 2; round++) {
      // Alternated, so that both see the same load on the shared machine.
      t[0] += millis(3, () -> gl.render(inCore));
      t[1] += millis(3, () -> gl.render(bricked));
    }
    double diff = gl.render(bricked).difference(gl.render(inCore))[2];
    gl.setEmptySpaceSkipping(true);
    say(
        String.format(
            Locale.ROOT,
            "Level 0 of a 3-level pyramid (256×256×128, 2 channels, 16 bits; %d bricks of 32³ over"
                + " the 64×64×32 coarse volume), 512² frame: in-core %.0f ms, bricked %.0f ms"
                + " (**%.2f×**), the first bricked frame (uploading every brick) %.0f ms; the two"
                + " frames differ by at most %.0f of 255.",
            all.bricks().size(),
            t[0] / 2,
            t[1] / 2,
            t[1] / t[0],
            first,
            diff));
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
   * The sample spheroid's channels on a side × side × depth grid of unit voxels (so that a step in
   * voxels means the same to every viewer), 8-bit; with {@code floor}, every voxel at least 1 and
   * up to 4 above zero (seeded noise), the dense case: a noise floor above dark (0) in every brick,
   * as fluorescence stacks have, so that nothing can be skipped.
   */
  private static Volume spheroidVoxels(int side, int depth, int channels, boolean floor) {
    return VolumeLoader.load(spheroidSource(side, depth, channels, floor));
  }

  /** The source of {@link #spheroidVoxels}, for a figure to show. */
  private static org.leversc.fiji.volume.VoxelSource spheroidSource(
      int side, int depth, int channels, boolean floor) {
    Volume spheroid = volume(side, depth, Math.min(channels, 2), 8);
    List<byte[]> data = new ArrayList<>();
    List<String> names = new ArrayList<>();
    java.util.Random rnd = new java.util.Random(11);
    for (int c = 0; c < channels; c++) {
      byte[] b = spheroid.channelBytes(0, c % spheroid.channels()).clone();
      if (floor) {
        for (int i = 0; i < b.length; i++) {
          b[i] = (byte) Math.max(b[i] & 0xff, 1 + rnd.nextInt(4));
        }
      }
      data.add(b);
      names.add("c" + c);
    }
    return org.leversc.fiji.volume.RawUint8Source.ofChannels(
        new int[] {side, side, depth}, new double[] {1, 1, 1}, names, data);
  }

  /**
   * The peer runs: napari (vispy) in a subprocess on the same display renders the same volume with
   * the same colours and opacity curves at the same frame size and step; ours is then zoomed until
   * it covers as many pixels as napari's frame did, and timed. The sparse case is the sample
   * spheroid (where skipping removes most samples), the dense one the same with a noise floor that
   * leaves nothing to skip.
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
    int frame = 512;
    List<String[]> rows = new ArrayList<>();
    String glName = "";
    String[] versions = new String[2];
    double[][] ratios = new double[2][];
    for (int dense = 0; dense < 2; dense++) {
      Volume v = spheroidVoxels(256, 128, 2, dense == 1);
      double rate = dense == 1 ? 1.25 : 1;
      Scene s0 = scene(v, frame, frame);
      s0 = s0.withView(s0.view().withSampleRate(rate));
      String label = dense == 1 ? "dense" : "sparse";
      com.fasterxml.jackson.databind.JsonNode n = napariFrames(python, v, s0, label);
      double theirs = n.get("ms").asDouble();
      double target = n.get("covered").asDouble();
      glName = n.get("gl").asText();
      versions[0] = n.get("napari").asText();
      versions[1] = n.get("vispy").asText();
      // Covered area goes as 1 / distance², and the distance as 1 − zoom.
      Scene s = s0;
      double zoom = 0;
      for (int i = 0; i < 3; i++) {
        double got = covered(gl.render(s));
        zoom = 1 - (1 - zoom) * Math.sqrt(got / target);
        s = s0.withView(s0.view().withZoom(zoom));
      }
      Scene fitted = s;
      double ours = millis(5, () -> gl.render(fitted));
      gl.setEmptySpaceSkipping(false);
      org.leversc.fiji.render.Frame full = gl.render(fitted);
      double plain = millis(5, () -> gl.render(fitted));
      gl.setEmptySpaceSkipping(true);
      org.leversc.fiji.render.Frame last = gl.render(fitted);
      last.writePng(Path.of("target", "bench-leversc-" + label + ".png"));
      double mine = covered(last);
      String what =
          dense == 1
              ? "dense: spheroid + noise floor, sampleRate 1.25 (step 0.8 voxel)"
              : "sparse: sample spheroid, sampleRate 1 (step 1 voxel)";
      rows.add(
          new String[] {
            what,
            String.format(Locale.ROOT, "%.0f", theirs),
            String.format(Locale.ROOT, "%.0f", ours),
            String.format(Locale.ROOT, "%.0f", plain),
            String.format(Locale.ROOT, "%.0f %% / %.0f %%", 100 * target, 100 * mine),
            String.format(Locale.ROOT, "**%.2f×**", ours / theirs),
            String.format(Locale.ROOT, "%.2f×", plain / theirs),
            last.difference(full)[2] == 0 ? "identical" : "DIFFERENT"
          });
      ratios[dense] = new double[] {ours / theirs, plain / theirs};
    }
    say(
        String.format(
            Locale.ROOT,
            "The sample spheroid on a 256×256×128 grid of unit voxels, 2 channels, %d² frame, the"
                + " same colours and opacity curves (our transfer function with opacity 0.3,"
                + " tabulated into napari colormaps, corrected for the step as our sampleRate"
                + " correction does, since vispy does not), translucent, the same step, both on"
                + " `%s` in the same display, napari %s (vispy %s) with one translucent layer a"
                + " channel. Our zoom is set so that both frames cover the same pixels. The dense"
                + " case adds a noise floor of 1–4 (of 255) to every voxel, above dark (0), so"
                + " every brick is occupied.",
            frame,
            glName,
            versions[0],
            versions[1]));
    say("");
    say(
        "| scene | napari ms | Leversc GL ms | without skipping ms | pixels covered (napari /"
            + " ours) | Leversc / napari | without skipping | frames with / without skipping |");
    say("| --- | --- | --- | --- | --- | --- | --- | --- |");
    for (String[] r : rows) {
      say("| " + String.join(" | ", r) + " |");
    }
    say("");
    say(
        String.format(
            Locale.ROOT,
            "Leversc takes **%.2f×** napari's frame time on the dense scene and **%.2f×** on the"
                + " sparse one (%.2f× there without empty-space skipping).",
            ratios[1][0],
            ratios[0][0],
            ratios[0][1]));
    say("");
  }

  /** napari's median frame on a scene's volume, colours, opacity curves and step. */
  private static com.fasterxml.jackson.databind.JsonNode napariFrames(
      String python, Volume v, Scene s0, String label) throws Exception {
    Path raw = Files.createTempFile("leversc-bench", ".raw");
    Path tf = Files.createTempFile("leversc-bench", ".json");
    try (var out = Files.newOutputStream(raw)) {
      for (int c = 0; c < v.channels(); c++) {
        out.write(v.channelBytes(0, c));
      }
    }
    double rate = s0.view().sampleRate();
    // Each channel's colour and its opacity at every 8-bit value, as our transfer function has it,
    // corrected for the step (1 − (1 − a)^(1/sampleRate)) since vispy composites uncorrected.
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
        a = 1 - Math.pow(1 - a, 1 / rate);
        json.append(i > 0 ? "," : "").append(String.format(Locale.ROOT, "%.6f", a));
      }
      json.append("]}");
    }
    Files.writeString(tf, json.append("]").toString());
    Path log = Path.of("target", "napari-bench-" + label + ".log");
    Process p =
        new ProcessBuilder(
                python,
                "scripts/napari_frames.py",
                raw.toString(),
                "" + v.sizeX(),
                "" + v.sizeY(),
                "" + v.sizeZ(),
                "" + v.channels(),
                "" + s0.width(),
                tf.toString(),
                "7",
                "target/bench-napari-" + label + ".png",
                String.format(Locale.ROOT, "%.6f", 1 / rate))
            .redirectError(log.toFile())
            .start();
    String result = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
    if (!p.waitFor(10, java.util.concurrent.TimeUnit.MINUTES) || p.exitValue() != 0) {
      throw new IllegalStateException("the napari run failed; see " + log);
    }
    Files.delete(raw);
    Files.delete(tf);
    return new com.fasterxml.jackson.databind.ObjectMapper()
        .readTree(result.substring(result.lastIndexOf("\n{") + 1));
  }

  /**
   * What one sample costs the raycaster on the dense volume, where every sample is taken: frame
   * time over the samples the rays take (counted on the CPU from the same ray setup), for 1, 2 and
   * 4 channels, compositing and MIP, against the floor: the same rays and steps with one texture
   * fetch a sample and nothing else.
   */
  private void perSample(GlRenderer gl) {
    say("## Cost per sample on a dense volume");
    say("");
    int frame = 384;
    say(
        String.format(
            Locale.ROOT,
            "The dense scene of the napari comparison (256×256×128 unit voxels with a noise floor in"
                + " every brick, opacity 0.02 so that no ray stops early, sampleRate 1.25, no clip), %d² frame, 1, 2 and 4"
                + " channels in one texture; ns a sample = frame time (the fastest of twenty renders, each variant in turn) / samples taken (every"
                + " ray's samples, counted from the same ray setup). The floor is the same rays and"
                + " steps with one texture fetch a sample and nothing else (no transfer function,"
                + " no compositing, no clip test).",
            frame));
    say("");
    say(
        "| channels | samples | floor ns/sample | composite ns/sample | MIP ns/sample | composite"
            + " ns/sample/channel | MIP ns/sample/channel | composite / floor | MIP / floor |"
            + " composite / floor at sampleRate 1 |");
    say("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |");
    for (int channels : new int[] {1, 2, 4}) {
      Volume v = spheroidVoxels(256, 128, channels, true);
      Scene base = scene(v, frame, frame);
      // Faint, so that no ray stops early and every sample counted is taken.
      Scene s =
          base.withChannels(base.channels().stream().map(ch -> ch.withAlpha(0.02)).toList())
              .withView(base.view().withSampleRate(1.25));
      Scene mip = s.withView(s.view().withRenderMode(org.leversc.fiji.params.RenderMode.MIP));
      // Without the opacity correction (sampleRate 1, the default): its own samples and floor.
      Scene plain = s.withView(s.view().withSampleRate(1));
      long samples = samplesTaken(s);
      // The variants in turn, the fastest of each: the least disturbed by other load.
      double floor = Double.MAX_VALUE;
      double c = Double.MAX_VALUE;
      double m = Double.MAX_VALUE;
      double floorPlain = Double.MAX_VALUE;
      double cPlain = Double.MAX_VALUE;
      for (int round = 0; round <= 20; round++) {
        gl.setFetchOnly(true);
        double f = time(() -> gl.render(s));
        double fp = time(() -> gl.render(plain));
        gl.setFetchOnly(false);
        double ci = time(() -> gl.render(s));
        double mi = time(() -> gl.render(mip));
        double cp = time(() -> gl.render(plain));
        if (round > 0) { // the first compiles the programs
          floor = Math.min(floor, f);
          c = Math.min(c, ci);
          m = Math.min(m, mi);
          floorPlain = Math.min(floorPlain, fp);
          cPlain = Math.min(cPlain, cp);
        }
      }
      double ns = 1e6 / samples;
      say(
          String.format(
              Locale.ROOT,
              "| %d | %.1f M | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f |",
              channels,
              samples / 1e6,
              floor * ns,
              c * ns,
              m * ns,
              c * ns / channels,
              m * ns / channels,
              c / floor,
              m / floor,
              cPlain / floorPlain));
    }
    say("");
  }

  private static double time(Runnable r) {
    long t0 = System.nanoTime();
    r.run();
    return (System.nanoTime() - t0) / 1e6;
  }

  /** The samples every ray of a scene takes without clipping, as the raycaster counts them. */
  private static long samplesTaken(Scene s) {
    org.leversc.fiji.render.RaySetup setup = new org.leversc.fiji.render.RaySetup(s);
    long total = 0;
    for (int j = 0; j < s.height(); j++) {
      for (int i = 0; i < s.width(); i++) {
        double[] span = setup.camera.pixelRay(i, j).clipToBox(setup.halfExtents);
        if (span != null) {
          total += Math.max(0, setup.sampleCount(span[1] - span[0]));
        }
      }
    }
    return total;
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
    say("## Drag previews against their time budget");
    say("");
    say(
        "An 800×600 view on the GL renderer; each step of the drag is a rotation and a"
            + " `Figure.preview()`, as the window makes them, and waits until its preview is"
            + " delivered, so the rate is what a drag sees. The preview budget (15 a second)"
            + " picks each preview's resolution and sample step from the times of the ones before;"
            + " 10 steps to settle, then 40 timed. Then the pointer rests (`endPreview`): the time"
            + " to the refined (full) frame.");
    say("");
    say("| volume | previews a second | last preview | refined frame ms |");
    say("| --- | --- | --- | --- |");
    String[] names = {
      "the sample spheroid (160×160×80, 2 channels)", "dense 256×256×256, 2 channels"
    };
    for (int k = 0; k < 2; k++) {
      try (org.leversc.fiji.figure.Figure f =
          new org.leversc.fiji.figure.Figure(
              9, "drag", new GlRenderer(), 800, 600, System.err::println)) {
        f.show(k == 0 ? new SampleSpheroid() : spheroidSource(256, 256, 2, true));
        java.util.concurrent.BlockingQueue<Object[]> frames =
            new java.util.concurrent.LinkedBlockingQueue<>();
        f.addFrameListener(
            (frame, version, preview) -> frames.add(new Object[] {frame, version, preview}));
        int warm = 10;
        int steps = 40;
        long t0 = 0;
        org.leversc.fiji.render.Frame lastPreview = null;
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
          f.preview();
          f.requestDraw();
          while (true) {
            Object[] got = frames.poll(60, java.util.concurrent.TimeUnit.SECONDS);
            if (got == null) {
              throw new IllegalStateException("no preview in 60 s");
            }
            if ((Long) got[1] >= v) { // a preview, or the full frame where one was drawn
              if ((Boolean) got[2]) {
                lastPreview = (org.leversc.fiji.render.Frame) got[0];
              }
              break;
            }
          }
        }
        double rate = steps / ((System.nanoTime() - t0) / 1e9);
        frames.clear();
        long r0 = System.nanoTime();
        f.endPreview();
        while (true) {
          Object[] got = frames.poll(60, java.util.concurrent.TimeUnit.SECONDS);
          if (got == null) {
            throw new IllegalStateException("no refined frame in 60 s");
          }
          if (!(Boolean) got[2]) {
            break;
          }
        }
        double refined = (System.nanoTime() - r0) / 1e6;
        say(
            String.format(
                Locale.ROOT,
                "| %s | **%.1f** | %d×%d | %.0f |",
                names[k],
                rate,
                lastPreview.width(),
                lastPreview.height(),
                refined));
      }
    }
    say("");
    say(
        "(Section `drag`: `LEVERSC_BENCH_NAPARI=0 JAVA_OPTS=-Dleversc.bench.only=drag bash"
            + " scripts/bench FILE`; on the shared machine, other work running beside it.)");
    say("");
  }

  /**
   * A scripted capture after a parameter change (SPEC §8: a headless figure draws only what is
   * asked for): through the view's frame (the figure started at the capture's size) and as a sized
   * capture of a figure whose view has another size, against one render of the same scene and,
   * where napari is given, napari's frame of it.
   */
  private void capturePaths(GlRenderer gl) throws Exception {
    say("## A scripted capture after a parameter change");
    say("");
    int frame = 512;
    Volume v = spheroidVoxels(256, 128, 2, true);
    Scene s0 = scene(v, frame, frame);
    s0 = s0.withView(s0.view().withSampleRate(1.25));
    String python = System.getProperty("leversc.bench.python");
    double theirs = Double.NaN;
    double zoom = 0;
    String peer = "napari not run (no Python with napari given)";
    if (python != null) {
      com.fasterxml.jackson.databind.JsonNode n = napariFrames(python, v, s0, "dense");
      theirs = n.get("ms").asDouble();
      double target = n.get("covered").asDouble();
      Scene s = s0;
      for (int i = 0; i < 3; i++) {
        double got = covered(gl.render(s));
        zoom = 1 - (1 - zoom) * Math.sqrt(got / target);
        s = s0.withView(s0.view().withZoom(zoom));
      }
      peer = "napari " + n.get("napari").asText() + " on `" + n.get("gl").asText() + "`";
    }
    Scene fitted = s0.withView(s0.view().withZoom(zoom));
    double[][] rots = {
      Mat3.rotation(0, 1, 0, 0.2).times(fitted.view().rotation()).toColumnMajor4x4(),
      Mat3.rotation(0, 1, 0, -0.2).times(fitted.view().rotation()).toColumnMajor4x4()
    };
    int reps = 7;
    double[] render = new double[reps];
    double[] view = new double[reps];
    double[] sized = new double[reps];
    try (org.leversc.fiji.figure.Figure atSize =
            new org.leversc.fiji.figure.Figure(
                11, "view", new GlRenderer(), frame, frame, m -> {});
        org.leversc.fiji.figure.Figure other =
            new org.leversc.fiji.figure.Figure(12, "sized", new GlRenderer(), 800, 600, m -> {})) {
      for (org.leversc.fiji.figure.Figure f : List.of(atSize, other)) {
        f.show(spheroidSource(256, 128, 2, true));
        f.model()
            .update(
                st -> {
                  st =
                      st.withView(fitted.view())
                          .withUi(
                              st.ui()
                                  .withShown(UiElement.SCALE_BAR, false)
                                  .withShown(UiElement.AXES, false)
                                  .withShown(UiElement.PLANE_GRID, false));
                  for (int c = 0; c < fitted.channels().size(); c++) {
                    st = st.withChannel(c, fitted.channels().get(c));
                  }
                  return st;
                });
      }
      atSize.screenCap(); // warm: programs and textures
      other.screenCap(frame, frame);
      gl.render(fitted);
      // Each path in turn per round, so that the machine's drift falls on all three alike.
      for (int i = 0; i < reps + 1; i++) {
        double[] rot = rots[i % 2];
        Scene r = fitted.withView(fitted.view().withWorldRot(rot));
        double a = time(() -> gl.render(r));
        atSize.model().update(st -> st.withView(st.view().withWorldRot(rot)));
        double b = time(atSize::screenCap);
        other.model().update(st -> st.withView(st.view().withWorldRot(rot)));
        double c = time(() -> other.screenCap(frame, frame));
        if (i > 0) {
          render[i - 1] = a;
          view[i - 1] = b;
          sized[i - 1] = c;
        }
      }
    }
    double mr = median(render);
    double mv = median(view);
    double ms = median(sized);
    say(
        String.format(
            Locale.ROOT,
            "The dense scene of the napari comparison (256×256×128, 2 channels with a noise floor,"
                + " sampleRate 1.25), a %d² frame on the GL renderer, zoomed to cover what napari's"
                + " frame covers; each round rotates the view and times, side by side: one render"
                + " of the scene (`Renderer.render`), the view path (a figure whose view is %d²:"
                + " the change, then `screenCap()`), and the sized path (a figure whose view is"
                + " 800×600: the change, then `screenCap(%d, %d)`), medians of %d rounds. The HTTP"
                + " routes add the same PNG encoding and transfer to both paths. Peer: %s.",
            frame,
            frame,
            frame,
            frame,
            reps,
            peer));
    say("");
    say("| one render ms | view path ms | sized path ms | sized / render | view / render |");
    say("| --- | --- | --- | --- | --- |");
    say(
        String.format(
            Locale.ROOT, "| %.0f | %.0f | %.0f | **%.2f** | %.2f |", mr, mv, ms, ms / mr, mv / mr));
    say("");
    if (!Double.isNaN(theirs)) {
      say(
          String.format(
              Locale.ROOT,
              "napari's frame of the same scene: %.0f ms. Sized path / napari **%.2f×**, view path /"
                  + " napari **%.2f×**.",
              theirs,
              ms / theirs,
              mv / theirs));
      say("");
    }
    say(
        "(Section `capture`: `JAVA_OPTS=-Dleversc.bench.only=capture bash scripts/bench FILE`;"
            + " `LEVERSC_BENCH_NAPARI=0` leaves napari out.)");
    say("");
  }

  private static double median(double[] a) {
    double[] b = a.clone();
    java.util.Arrays.sort(b);
    return b[b.length / 2];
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
