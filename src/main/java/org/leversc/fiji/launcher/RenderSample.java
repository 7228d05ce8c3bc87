package org.leversc.fiji.launcher;

import java.nio.file.Path;
import java.util.List;
import org.leversc.fiji.math.Mat3;
import org.leversc.fiji.params.ParameterModel;
import org.leversc.fiji.params.ViewParams;
import org.leversc.fiji.render.Frame;
import org.leversc.fiji.render.RenderLimits;
import org.leversc.fiji.render.Renderer;
import org.leversc.fiji.render.Renderers;
import org.leversc.fiji.render.Scene;
import org.leversc.fiji.volume.LoadOptions;
import org.leversc.fiji.volume.SampleSpheroid;
import org.leversc.fiji.volume.Volume;
import org.leversc.fiji.volume.VolumeLoader;

/**
 * Renders the built-in sample to a PNG: the first thing a new user runs. Options: {@code
 * --out=FILE} (sample.png), {@code --size=WxH} (512x512), {@code --renderer=auto|gl|cpu}, {@code
 * --clip=0|1|2}, {@code --zoom=Z}, {@code --rotate-y=DEGREES}.
 */
public final class RenderSample {

  private RenderSample() {}

  public static void main(String[] args) throws Exception {
    Path out = Path.of("sample.png");
    int w = 512;
    int h = 512;
    String kind = "auto";
    int clip = 0;
    double zoom = 0.35;
    double rotY = 30;
    for (String a : args) {
      String[] kv = a.split("=", 2);
      String value = kv.length > 1 ? kv[1] : "";
      switch (kv[0]) {
        case "--out" -> out = Path.of(value);
        case "--size" -> {
          String[] wh = value.split("x");
          w = Integer.parseInt(wh[0]);
          h = Integer.parseInt(wh[1]);
        }
        case "--renderer" -> kind = value;
        case "--clip" -> clip = Integer.parseInt(value);
        case "--zoom" -> zoom = Double.parseDouble(value);
        case "--rotate-y" -> rotY = Double.parseDouble(value);
        default -> {
          System.err.println("unknown option " + a);
          System.err.println(
              "usage: RenderSample [--out=FILE] [--size=WxH] [--renderer=auto|gl|cpu]"
                  + " [--clip=0|1|2] [--zoom=Z] [--rotate-y=DEGREES]");
          System.exit(2);
        }
      }
    }
    try (Renderer renderer = Renderers.create(kind, System.err::println)) {
      RenderLimits lim = renderer.limits();
      long t0 = System.nanoTime();
      Volume volume =
          VolumeLoader.load(
              new SampleSpheroid(),
              LoadOptions.DEFAULT.withLimits(lim.maxTextureSize(), lim.maxVolumeBytes()));
      if (volume.note() != null) {
        System.err.println(volume.note());
      }
      ParameterModel params = new ParameterModel(volume);
      ViewParams view =
          params
              .view()
              .withWorldRot(
                  Mat3.rotation(0, 1, 0, Math.toRadians(rotY))
                      .times(Mat3.rotation(1, 0, 0, Math.toRadians(-20)))
                      .toColumnMajor4x4())
              .withZoom(zoom)
              .withClipMode(clip);
      params.setView(view);
      Scene scene = new Scene(volume, params.view(), params.render(), clip != 0, w, h);
      long t1 = System.nanoTime();
      Frame frame = renderer.render(scene);
      long t2 = System.nanoTime();
      frame.writePng(out);
      System.out.printf(
          "%s: %d×%d×%d, %d channels, %s → %s (%d×%d) in %.0f ms (sample %.0f ms)%n",
          renderer.description(),
          volume.sizeX(),
          volume.sizeY(),
          volume.sizeZ(),
          volume.channels(),
          List.of(volume.channelInfo().get(0).name(), volume.channelInfo().get(1).name()),
          out,
          w,
          h,
          (t2 - t1) / 1e6,
          (t1 - t0) / 1e6);
    }
  }
}
