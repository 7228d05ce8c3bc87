package org.leversc.fiji.ui;

import java.awt.event.InputEvent;
import java.awt.event.KeyAdapter;
import java.awt.event.KeyEvent;
import java.awt.event.KeyListener;
import java.util.ArrayDeque;
import java.util.Arrays;
import java.util.Deque;
import java.util.function.LongSupplier;
import org.leversc.fiji.params.ClipMode;
import org.leversc.fiji.params.FigureModel;
import org.leversc.fiji.params.FigureState;
import org.leversc.fiji.params.ViewParams;

/**
 * Undo/redo of view changes and numbered bookmarks, as BigDataViewer has them. A step is a pose
 * (rotation, zoom, pan, plane, clip mode): changes less than {@link #COALESCE_MS} apart (one drag,
 * one run of wheel notches) make one step, whoever made them. A new image clears both.
 *
 * <p>Keys (on the render area): Ctrl-Z undo, Ctrl-Shift-Z or Ctrl-Y redo, Shift-1…9 store bookmark
 * 1…9, 1…9 recall it (an undoable step).
 */
final class ViewHistory {

  /** Changes closer together than this are one step. */
  static final long COALESCE_MS = 500;

  /** Steps kept. */
  static final int MAX_STEPS = 100;

  /** What a step restores; the rest of the view (time, background, sample rate) stays. */
  record Pose(
      double[] worldRot, double zoom, double[] pan, double[] planeCenter, ClipMode clipMode) {

    static Pose of(ViewParams v) {
      return new Pose(v.worldRot(), v.zoom(), v.pan(), v.planeCenter(), v.clipMode());
    }

    ViewParams applyTo(ViewParams v) {
      return v.withWorldRot(worldRot)
          .withZoom(zoom)
          .withPan(pan[0], pan[1])
          .withPlaneCenter(planeCenter)
          .withClipMode(clipMode);
    }

    boolean sameAs(Pose o) {
      return Arrays.equals(worldRot, o.worldRot)
          && zoom == o.zoom
          && Arrays.equals(pan, o.pan)
          && Arrays.equals(planeCenter, o.planeCenter)
          && clipMode == o.clipMode;
    }
  }

  private final FigureModel model;
  private LongSupplier clockMs; // guarded by this
  private final FigureModel.Listener listener = this::changed;
  // Guarded by this: the model's listeners run on whichever thread changed it.
  private final Deque<Pose> undo = new ArrayDeque<>();
  private final Deque<Pose> redo = new ArrayDeque<>();
  private final Pose[] bookmarks = new Pose[10];
  private long lastChangeMs = Long.MIN_VALUE / 2;
  private Thread applying; // the thread applying an undo/redo, whose change is not a new step

  ViewHistory(FigureModel model) {
    this(model, System::currentTimeMillis);
  }

  ViewHistory(FigureModel model, LongSupplier clockMs) {
    this.model = model;
    this.clockMs = clockMs;
    model.addListener(listener);
  }

  /**
   * Replaces the clock (tests of a window's history: which changes are one step must not depend on
   * how fast a busy machine delivers a drag's events).
   */
  synchronized void setClock(LongSupplier clockMs) {
    this.clockMs = clockMs;
  }

  private synchronized void changed(
      FigureState before, FigureState now, java.util.Set<FigureModel.Change> changes) {
    if (before.volume() != now.volume()) {
      undo.clear();
      redo.clear();
      Arrays.fill(bookmarks, null);
      return;
    }
    if (applying == Thread.currentThread() || now.volume() == null) {
      return;
    }
    Pose b = Pose.of(before.view());
    if (b.sameAs(Pose.of(now.view()))) {
      return;
    }
    long t = clockMs.getAsLong();
    if (t - lastChangeMs >= COALESCE_MS) {
      undo.push(b);
      while (undo.size() > MAX_STEPS) {
        undo.removeLast();
      }
      redo.clear();
    }
    lastChangeMs = t;
  }

  /** Goes back one step; false where there is none. */
  boolean undo() {
    return step(undo, redo);
  }

  /** Goes forward one undone step; false where there is none. */
  boolean redo() {
    return step(redo, undo);
  }

  synchronized int undoSteps() {
    return undo.size();
  }

  synchronized int redoSteps() {
    return redo.size();
  }

  private synchronized boolean step(Deque<Pose> from, Deque<Pose> to) {
    Pose target = from.poll();
    if (target == null) {
      return false;
    }
    to.push(Pose.of(model.state().view()));
    restore(target);
    lastChangeMs = Long.MIN_VALUE / 2; // the next edit is a step of its own
    return true;
  }

  /** Stores the current pose as bookmark {@code n} (1…9). */
  synchronized void store(int n) {
    bookmarks[n] = Pose.of(model.state().view());
  }

  /** Recalls bookmark {@code n} as a new undoable step; false where it is not set. */
  synchronized boolean recall(int n) {
    Pose p = bookmarks[n];
    if (p == null) {
      return false;
    }
    undo.push(Pose.of(model.state().view()));
    redo.clear();
    restore(p);
    lastChangeMs = Long.MIN_VALUE / 2;
    return true;
  }

  private void restore(Pose p) {
    applying = Thread.currentThread();
    try {
      model.update(s -> s.volume() == null ? s : s.withView(p.applyTo(s.view())));
    } finally {
      applying = null;
    }
  }

  /** The keys, for the render area. */
  KeyListener keys() {
    return new KeyAdapter() {
      @Override
      public void keyPressed(KeyEvent e) {
        int code = e.getKeyCode();
        boolean ctrl = (e.getModifiersEx() & InputEvent.CTRL_DOWN_MASK) != 0;
        boolean shift = (e.getModifiersEx() & InputEvent.SHIFT_DOWN_MASK) != 0;
        if (ctrl && code == KeyEvent.VK_Z) {
          if (shift) {
            redo();
          } else {
            undo();
          }
        } else if (ctrl && code == KeyEvent.VK_Y) {
          redo();
        } else if (!ctrl && code >= KeyEvent.VK_1 && code <= KeyEvent.VK_9) {
          int n = code - KeyEvent.VK_0;
          if (shift) {
            store(n);
          } else {
            recall(n);
          }
        } else {
          return;
        }
        e.consume();
      }
    };
  }

  void dispose() {
    model.removeListener(listener);
  }
}
