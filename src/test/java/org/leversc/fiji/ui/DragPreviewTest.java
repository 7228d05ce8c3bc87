package org.leversc.fiji.ui;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.event.InputEvent;
import java.awt.event.MouseEvent;
import java.util.concurrent.BlockingQueue;
import java.util.concurrent.LinkedBlockingQueue;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.leversc.fiji.figure.Figure;
import org.leversc.fiji.render.Frame;
import org.leversc.fiji.volume.SampleSpheroid;

/** While the user drags, the window gets previews; once the pointer rests, the refined frame. */
class DragPreviewTest {

  private record Drawn(Frame frame, long version, boolean preview) {}

  private WindowHarness h;

  @BeforeEach
  void open() throws Exception {
    h = new WindowHarness(160, 120, new SampleSpheroid(48, 48, 24), p -> {});
  }

  @AfterEach
  void close() throws Exception {
    if (h != null) {
      h.close();
    }
  }

  @Test
  void theRefinedFrameFollowsWhenThePointerRestsWithoutARelease() throws Exception {
    Figure figure = h.figure;
    h.shown();
    BlockingQueue<Drawn> frames = new LinkedBlockingQueue<>();
    figure.addFrameListener((f, version, preview) -> frames.add(new Drawn(f, version, preview)));
    int down = InputEvent.BUTTON1_DOWN_MASK;
    h.mouse(MouseEvent.MOUSE_PRESSED, h.cx() - 20, h.cy(), down, MouseEvent.BUTTON1, 1);
    for (int k = 1; k <= 4; k++) {
      h.mouse(MouseEvent.MOUSE_DRAGGED, h.cx() - 20 + 10 * k, h.cy(), down, MouseEvent.NOBUTTON, 0);
    }
    // The button stays down: the drag rests.
    long dragged = figure.version();
    Drawn preview;
    do { // a full frame asked for before the drag may come first
      preview = frames.poll(20, TimeUnit.SECONDS);
      assertNotNull(preview, "a preview came");
    } while (!preview.preview() && preview.version() < dragged);
    assertTrue(preview.preview(), "frames of the drag are previews");
    assertTrue(preview.frame().width() <= figure.viewWidth());
    Drawn refined;
    do {
      refined = frames.poll(20, TimeUnit.SECONDS);
      assertNotNull(refined, "the refined frame came");
    } while (refined.preview());
    assertEquals(dragged, refined.version(), "the refined frame shows the last gesture");
    assertEquals(figure.viewWidth(), refined.frame().width(), "at full resolution");
    assertFalse(figure.previewing(), "the drag counts as resting");
    assertTrue(figure.drawComplete(), "the refined frame is the view's frame");
    h.mouse(MouseEvent.MOUSE_RELEASED, h.cx() + 20, h.cy(), 0, MouseEvent.BUTTON1, 1);
  }
}
