package org.leversc.fiji.figure;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;
import org.leversc.fiji.render.CpuRenderer;
import org.leversc.fiji.render.Frame;
import org.leversc.fiji.volume.SampleSpheroid;

/** Previews for a view drawn elsewhere (the browser view) keep to the figure's preview budget. */
class FigurePreviewTest {

  private Figure figure;

  @AfterEach
  void close() {
    if (figure != null) {
      figure.close();
    }
  }

  @Test
  void previewCapturesShrinkToMeetTheRateAndKeepFullSizeWhereFramesAreCheap() {
    figure = new Figure(6, "t", new CpuRenderer(2), 40, 30, m -> {});
    figure.show(new SampleSpheroid(64, 64, 32));
    figure.setPreviewRate(1000); // 1 ms a preview: no frame of this size is that quick
    Frame f = null;
    for (int i = 0; i < 6; i++) {
      f = figure.previewCapture(400, 300, () -> true).frame();
    }
    assertTrue(figure.previewing(), "a preview capture counts as a preview request");
    assertTrue(f.width() <= 100 && f.height() <= 75, "coarsened: " + f.width() + "×" + f.height());
    figure.setPreviewRate(0.5); // 2 s a preview: cheap frames come at full size
    for (int i = 0; i < 30; i++) { // refining by half again a frame from the coarsest
      f = figure.previewCapture(80, 60, () -> true).frame();
    }
    assertEquals(80, f.width());
    assertEquals(60, f.height());
  }
}
