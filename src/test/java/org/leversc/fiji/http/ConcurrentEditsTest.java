package org.leversc.fiji.http;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;
import org.leversc.fiji.params.ChannelParams;
import org.leversc.fiji.params.FigureModel;
import org.leversc.fiji.volume.SampleSpheroid;

/**
 * Window-style edits (read the current value, change it, write it back) and a script's POSTs at the
 * same time, thousands of each on several threads: every edit lands, none overwrites another.
 */
class ConcurrentEditsTest {

  private static final int UI_EDITS = 3000;
  private static final int POSTS = 600;

  @Test
  void windowGesturesAndScriptPostsLoseNoField() throws Exception {
    try (ServerFixture fx = new ServerFixture()) {
      fx.figure.show(new SampleSpheroid(12, 12, 6));
      FigureModel model = fx.figure.model();
      ExecutorService pool = Executors.newFixedThreadPool(4);
      List<Future<?>> work = new ArrayList<>();
      // The window: wheel zooms (each a step from the zoom it finds) and a channel's medium slider.
      work.add(
          pool.submit(
              () -> {
                for (int i = 0; i < UI_EDITS; i++) {
                  model.updateView(v -> v.withZoom(v.zoom() - 0.001));
                }
              }));
      work.add(
          pool.submit(
              () -> {
                for (int i = 0; i < UI_EDITS; i++) {
                  model.update(
                      s -> {
                        ChannelParams c = s.render().get(1);
                        return s.withChannel(
                            1, c.withLevels(c.dark(), c.medium() + 1e-4, c.bright()));
                      });
                }
              }));
      // A script: pan and channel 1's opacity, each an absolute value.
      work.add(
          pool.submit(
              () -> {
                for (int i = 1; i <= POSTS; i++) {
                  String json = String.format(Locale.ROOT, "{\"pan\": [%d, -%d]}", i, i);
                  assertEquals(200, RawHttp.postJson(fx.port, "/viewParams", json).status());
                }
                return null;
              }));
      work.add(
          pool.submit(
              () -> {
                for (int i = 1; i <= POSTS; i++) {
                  String json = String.format(Locale.ROOT, "[{\"alpha\": %.6f}]", i / 1000.0);
                  assertEquals(200, RawHttp.postJson(fx.port, "/renderParams", json).status());
                }
                return null;
              }));
      for (Future<?> f : work) {
        f.get(120, TimeUnit.SECONDS);
      }
      pool.shutdown();
      double zoom = 0;
      double medium = 0.5;
      for (int i = 0; i < UI_EDITS; i++) {
        zoom -= 0.001;
        medium += 1e-4;
      }
      var s = model.state();
      assertEquals(zoom, s.view().zoom(), 0, "every wheel step counted");
      assertEquals(medium, s.render().get(1).medium(), 0, "every slider step counted");
      assertArrayEquals(new double[] {POSTS, -POSTS}, s.view().pan(), "the script's last pan");
      assertEquals(POSTS / 1000.0, s.render().get(0).alpha(), 1e-12, "the script's last alpha");
      assertEquals(2L * UI_EDITS + 2L * POSTS + 1, s.version(), "one version per change");
    }
  }
}
