package org.leversc.fiji.ui;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.event.InputEvent;
import java.awt.event.KeyEvent;
import java.util.concurrent.atomic.AtomicLong;
import org.junit.jupiter.api.Test;
import org.leversc.fiji.params.ClipMode;
import org.leversc.fiji.params.FigureModel;
import org.leversc.fiji.params.FigureState;
import org.leversc.fiji.params.ViewParams;
import org.leversc.fiji.volume.SampleSpheroid;
import org.leversc.fiji.volume.Volume;
import org.leversc.fiji.volume.VolumeLoader;

/** Undo, redo and bookmarks of the view: in the window by keys, and the coalescing rule. */
class ViewHistoryTest {

  private static final int CTRL = InputEvent.CTRL_DOWN_MASK;
  private static final int SHIFT = InputEvent.SHIFT_DOWN_MASK;

  @Test
  void ctrlZUndoesADragAsOneStepAndCtrlShiftZRedoesIt() throws Exception {
    try (WindowHarness h = new WindowHarness(160, 120)) {
      // The history's own clock, so that the drag is one step however slowly its events come.
      AtomicLong now = new AtomicLong(1_000_000);
      h.window.history.setClock(now::get);
      ViewParams start = h.figure.state().view();
      h.drag(h.cx() - 30, h.cy(), h.cx() + 30, h.cy()); // four changes, one gesture
      ViewParams turned = h.figure.state().view();
      assertNotEquals(start.rotation().get(0, 2), turned.rotation().get(0, 2));
      now.addAndGet(ViewHistory.COALESCE_MS); // changes this far apart are two steps
      h.figure.model().updateView(v -> v.withZoom(0.3)); // a script's change is a step too
      assertEquals(2, h.window.history.undoSteps());
      h.key(KeyEvent.VK_Z, CTRL);
      assertEquals(turned, h.figure.state().view());
      h.key(KeyEvent.VK_Z, CTRL);
      assertArrayEquals(start.worldRot(), h.figure.state().view().worldRot(), "the whole drag");
      assertEquals(start, h.figure.state().view());
      h.key(KeyEvent.VK_Z, CTRL);
      assertEquals(start, h.figure.state().view(), "nothing more to undo");
      h.key(KeyEvent.VK_Z, CTRL | SHIFT);
      assertEquals(turned, h.figure.state().view());
      h.key(KeyEvent.VK_Y, CTRL);
      assertEquals(0.3, h.figure.state().view().zoom());
      assertEquals(0, h.window.history.redoSteps());
    }
  }

  @Test
  void shiftDigitsStoreBookmarksAndDigitsRecallThem() throws Exception {
    try (WindowHarness h = new WindowHarness(160, 120)) {
      h.figure.model().updateView(v -> v.withZoom(0.4).withClipMode(ClipMode.SLICE));
      h.key(KeyEvent.VK_3, SHIFT);
      ViewParams marked = h.figure.state().view();
      h.key(KeyEvent.VK_R, 0);
      h.figure.model().updateView(v -> v.withTime(0).withSampleRate(2));
      assertNotEquals(marked.zoom(), h.figure.state().view().zoom());
      h.key(KeyEvent.VK_3, 0);
      ViewParams back = h.figure.state().view();
      assertEquals(0.4, back.zoom());
      assertEquals(ClipMode.SLICE, back.clipMode());
      assertEquals(2, back.sampleRate(), "the sample rate is no part of a pose");
      h.key(KeyEvent.VK_4, 0);
      assertEquals(back, h.figure.state().view(), "an unset bookmark does nothing");
      h.key(KeyEvent.VK_Z, CTRL);
      assertEquals(
          ViewParams.defaults(h.figure.state().centre()).zoom(), h.figure.state().view().zoom());
      h.figure.show(new SampleSpheroid(20, 20, 10));
      h.key(KeyEvent.VK_3, 0);
      assertEquals(0, h.figure.state().view().zoom(), "a new image clears the bookmarks");
      assertEquals(0, h.window.history.undoSteps());
    }
  }

  @Test
  void changesCloseInTimeAreOneStep() {
    Volume v = VolumeLoader.load(new SampleSpheroid(16, 16, 8));
    FigureModel m = new FigureModel(FigureState.of(v));
    AtomicLong now = new AtomicLong(1000);
    ViewHistory hist = new ViewHistory(m, now::get);
    for (int i = 1; i <= 5; i++) {
      double z = i / 10.0;
      m.updateView(p -> p.withZoom(z));
      now.addAndGet(ViewHistory.COALESCE_MS - 1);
    }
    assertEquals(1, hist.undoSteps());
    now.addAndGet(ViewHistory.COALESCE_MS);
    m.updateView(p -> p.withZoom(0.9));
    m.updateView(p -> p.withTime(0).withSampleRate(3)); // not a pose change
    assertEquals(2, hist.undoSteps());
    assertTrue(hist.undo());
    assertEquals(0.5, m.state().view().zoom());
    assertEquals(3, m.state().view().sampleRate(), "undo keeps what is no part of a pose");
    assertTrue(hist.undo());
    assertEquals(0, m.state().view().zoom());
    assertFalse(hist.undo());
    hist.dispose();
  }
}
