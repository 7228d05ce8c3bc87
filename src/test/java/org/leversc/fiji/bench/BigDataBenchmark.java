package org.leversc.fiji.bench;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.LocalDate;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.atomic.AtomicLong;
import org.leversc.fiji.figure.Capture;
import org.leversc.fiji.figure.Figure;
import org.leversc.fiji.figure.FrameListener;
import org.leversc.fiji.math.Mat3;
import org.leversc.fiji.params.FigureState;
import org.leversc.fiji.params.ViewParams;
import org.leversc.fiji.render.Frame;
import org.leversc.fiji.render.gl.GlRenderer;
import org.leversc.fiji.volume.multires.BrickCache;
import org.leversc.fiji.volume.multires.CacheBudgets;
import org.leversc.fiji.volume.multires.MultiResolutionImage;
import org.leversc.fiji.volume.zarr.Sources;

/**
 * The out-of-core headline (SPEC §2a, issue 16): a large sparse OME-Zarr pyramid opened under a
 * small heap and GPU cache, rendered at 512² on the GL renderer: time to the first preview and to
 * the complete frame, preview latency while rotating as bricks load, fast view changes that must
 * lose no brick, and the process's resident memory throughout. Run by {@code
 * scripts/bench-bigdata}.
 */
public final class BigDataBenchmark {

  private static final int SIZE = 512;
  private final List<String> lines = new ArrayList<>();
  private final AtomicLong peakRss = new AtomicLong();

  private BigDataBenchmark() {}

  public static void main(String[] args) throws Exception {
    System.setProperty("org.slf4j.simpleLogger.defaultLogLevel", "warn");
    if (args.length < 2) {
      System.err.println("usage: BigDataBenchmark PYRAMID OUT.md [GPU_CACHE]");
      System.exit(2);
    }
    String gpu = args.length > 2 ? args[2] : "256m";
    new BigDataBenchmark().run(args[0], Path.of(args[1]), CacheBudgets.parseBytes(gpu));
    System.exit(0);
  }

  private void say(String line) {
    System.out.println(line);
    lines.add(line);
  }

  /** Resident set size of this process in bytes, from /proc (0 where there is none). */
  private static long rss() {
    try {
      for (String l : Files.readAllLines(Path.of("/proc/self/status"))) {
        if (l.startsWith("VmRSS:")) {
          return Long.parseLong(l.replaceAll("[^0-9]", "")) * 1024;
        }
      }
    } catch (IOException | NumberFormatException e) {
      return 0;
    }
    return 0;
  }

  private void sampleRss() {
    Thread t =
        new Thread(
            () -> {
              while (true) {
                peakRss.accumulateAndGet(rss(), Math::max);
                try {
                  Thread.sleep(20);
                } catch (InterruptedException e) {
                  return;
                }
              }
            },
            "rss");
    t.setDaemon(true);
    t.start();
  }

  /** Frames delivered, with the time they arrived. */
  private static final class Frames implements FrameListener {
    final List<long[]> seen = new ArrayList<>(); // {version, nanos, preview}

    @Override
    public synchronized void frameDrawn(Frame frame, long version, boolean preview) {
      seen.add(new long[] {version, System.nanoTime(), preview ? 1 : 0});
      notifyAll();
    }

    /** Waits for a frame of at least a version; its arrival time. */
    synchronized long await(long version, long timeoutMs) throws InterruptedException {
      long end = System.currentTimeMillis() + timeoutMs;
      while (true) {
        for (long[] f : seen) {
          if (f[0] >= version) {
            return f[1];
          }
        }
        long left = end - System.currentTimeMillis();
        if (left <= 0) {
          return -1;
        }
        wait(left);
      }
    }
  }

  private static double ms(long nanos) {
    return nanos / 1e6;
  }

  private static double[] rotation(double angle) {
    return Mat3.rotation(0.3, 1, 0.2, angle).toColumnMajor4x4();
  }

  private void run(String pyramid, Path out, long gpuBytes) throws Exception {
    sampleRss();
    long heap = Runtime.getRuntime().maxMemory();
    CacheBudgets budgets = CacheBudgets.defaults().withGpuBytes(gpuBytes);
    GlRenderer gl = new GlRenderer();
    Frames frames = new Frames();
    try (Figure f = new Figure(1, "big", gl, SIZE, SIZE, m -> System.err.println(m))) {
      // A figure that already shows something, as one does when a script opens a pyramid in it:
      // the GL context exists and the in-core programs are compiled.
      f.show(new org.leversc.fiji.volume.SampleSpheroid(64, 64, 32));
      f.capture();
      f.addFrameListener(frames);
      f.drawComplete(); // watched from here on, as a polling client makes it
      long rssBefore = rss();
      long t0 = System.nanoTime();
      MultiResolutionImage image = MultiResolutionImage.open(Sources.open(pyramid), budgets);
      f.show(image, new FigureState.ImageLink(image.source().title(), null));
      long opened = System.nanoTime();
      long v0 = f.version();
      f.requestDraw();
      long firstFrame = frames.await(v0, 60_000);
      boolean complete = f.drawComplete(120_000);
      long completeAt = System.nanoTime();
      BrickCache.Stats afterOpen = image.cache().stats();
      int[] d0 = image.grid().level(0).dims();
      long logical = 2L * d0[0] * d0[1] * d0[2] * image.source().channels();

      // Rotation while bricks load: previews at half resolution, each waited for.
      f.setPreviewScale(0.5);
      double[] latency = new double[24];
      for (int i = 0; i < latency.length; i++) {
        double a = 0.15 * (i + 1);
        long t = System.nanoTime();
        f.model().update(s -> s.withView(s.view().withWorldRot(rotation(a)).withZoom(0.35)));
        f.requestDraw(); // as the window asks for the frame of each gesture
        long got = frames.await(f.version(), 60_000);
        latency[i] = ms(got - t);
      }
      f.setPreviewScale(1);
      boolean rotatedComplete = f.drawComplete(120_000);

      // Fast view changes, nothing waited for, then the complete frame of the last one.
      long tFast = System.nanoTime();
      for (int i = 0; i < 60; i++) {
        double a = 0.4 * i;
        double zoom = (i % 3) * 0.3;
        f.model().update(s -> s.withView(s.view().withWorldRot(rotation(a)).withZoom(zoom)));
        f.requestDraw();
        Thread.sleep(15);
      }
      f.model().update(s -> s.withView(s.view().withWorldRot(rotation(0.5)).withZoom(0.6)));
      boolean fastComplete = f.drawComplete(120_000);
      long fastDone = System.nanoTime();
      BrickCache.Stats afterFast = image.cache().stats();

      // A close-up, and the picture for the README.
      f.model()
          .update(
              s ->
                  s.withView(
                      s.view()
                          .withWorldRot(rotation(0.6))
                          .withZoom(0.2)
                          .withLevel(ViewParams.LEVEL_AUTO)));
      Capture cap = f.screenCap();
      Path png = out.resolveSibling("big-pyramid.png");
      cap.frame().writePng(png);

      Arrays.sort(latency);
      say("## Larger than memory: a sparse OME-Zarr pyramid out of core");
      say("");
      say(
          String.format(
              Locale.ROOT,
              "Command: `bash scripts/bench-bigdata` (%s). The pyramid `scripts/make_big_zarr.py`"
                  + " writes: %d×%d×%d voxels, %d channels, uint16 (%.0f GiB at level 0), %d"
                  + " levels, 64³ Blosc-LZ4 chunks, only those that hold cells written. JVM heap"
                  + " limit %d MiB (`-Xmx`), GPU cache %d MiB, RAM cache %d MiB; GL renderer"
                  + " `%s`, %d² frames.",
              LocalDate.now(),
              d0[0],
              d0[1],
              d0[2],
              image.source().channels(),
              logical / (double) (1L << 30),
              image.grid().levels(),
              heap >> 20,
              gpuBytes >> 20,
              budgets.ramBytes() >> 20,
              gl.description(),
              SIZE));
      say("");
      say("| measure | value | target |");
      say("| --- | --- | --- |");
      say(
          String.format(
              Locale.ROOT,
              "| open (metadata, coarsest level read, figure shows it) | %.0f ms | |",
              ms(opened - t0)));
      say(
          String.format(
              Locale.ROOT,
              "| first preview frame after the open began (compiling the bricked program"
                  + " included) | %.0f ms | ≤ 1000 ms |",
              ms(firstFrame - t0)));
      say(
          String.format(
              Locale.ROOT,
              "| complete auto-level frame after the open began | %s | ≤ 10 s |",
              complete
                  ? String.format(Locale.ROOT, "%.1f s", ms(completeAt - t0) / 1000)
                  : "not within 120 s"));
      say(
          String.format(
              Locale.ROOT,
              "| bricks loaded for it (non-empty / reads) | %d / %d | |",
              afterOpen.loaded(),
              afterOpen.reads()));
      say(
          String.format(
              Locale.ROOT,
              "| rotation previews (256², %d views, each asked for and waited for): median / max"
                  + " latency | %.0f / %.0f ms | never waiting for I/O |",
              latency.length,
              latency[latency.length / 2],
              latency[latency.length - 1]));
      say(
          String.format(
              Locale.ROOT, "| complete after rotating | %s | |", rotatedComplete ? "yes" : "no"));
      say(
          String.format(
              Locale.ROOT,
              "| 60 fast view changes (15 ms apart), then the last view complete | %s in %.1f s; %d failed bricks, %d reads, %d evictions | zero lost bricks |",
              fastComplete ? "complete" : "NOT complete",
              ms(fastDone - tFast) / 1000,
              afterFast.failed(),
              afterFast.reads(),
              afterFast.evictions()));
      say(
          String.format(
              Locale.ROOT,
              "| close-up capture complete | %s | |",
              cap.complete() ? "yes" : "no (preview)"));
      say(
          String.format(
              Locale.ROOT,
              "| resident memory: before opening / peak | %.0f / %.0f MiB | ≤ 2048 MiB |",
              rssBefore / 1048576.0,
              peakRss.get() / 1048576.0));
      say("");
    }
    Files.write(out, lines);
  }
}
