package org.leversc.fiji.params;

import java.util.EnumSet;
import java.util.List;
import java.util.Set;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.atomic.AtomicReference;
import java.util.function.UnaryOperator;

/**
 * Holds a figure's current {@link FigureState}. Every change, from the window, a macro, a script or
 * an HTTP route, is an {@link #update}: a function of the state it applies to, committed by
 * compare-and-set and retried on the state that won if another change landed first, so no change is
 * ever lost or half applied. Listeners hear each committed change on the thread that made it, after
 * it is committed and outside every lock.
 */
public final class FigureModel {

  /** What a committed change touched. */
  public enum Change {
    IMAGE,
    VIEW,
    RENDER,
    UI
  }

  /** Hears committed changes. */
  @FunctionalInterface
  public interface Listener {
    /**
     * Called after {@code now} was committed, on the committing thread, holding no lock. Changes
     * made on several threads at once may be heard out of order: compare {@link
     * FigureState#version()} where that matters, or read {@link FigureModel#state()}.
     */
    void stateChanged(FigureState before, FigureState now, Set<Change> changes);
  }

  private final AtomicReference<FigureState> state;
  private final List<Listener> listeners = new CopyOnWriteArrayList<>();

  public FigureModel() {
    this(FigureState.empty());
  }

  public FigureModel(FigureState initial) {
    state = new AtomicReference<>(initial);
  }

  /** The current state: one consistent value, never changed afterwards. */
  public FigureState state() {
    return state.get();
  }

  /**
   * Applies {@code change} atomically. The function may run more than once (when another update
   * lands meanwhile), so it must have no side effects. Where it throws, nothing changes and the
   * exception propagates; where it returns a state with the same content, nothing is committed.
   *
   * @return the state committed (or the current one, where nothing changed)
   */
  public FigureState update(UnaryOperator<FigureState> change) {
    while (true) {
      FigureState before = state.get();
      FigureState next = change.apply(before);
      if (next == before || next.sameContent(before)) {
        return before;
      }
      FigureState committed = next.withVersion(before.version() + 1);
      if (state.compareAndSet(before, committed)) {
        Set<Change> changes = changes(before, committed);
        for (Listener l : listeners) {
          l.stateChanged(before, committed, changes);
        }
        return committed;
      }
    }
  }

  /** {@link #update} of the view alone. */
  public FigureState updateView(UnaryOperator<ViewParams> change) {
    return update(s -> s.withView(change.apply(s.view())));
  }

  private static Set<Change> changes(FigureState a, FigureState b) {
    Set<Change> c = EnumSet.noneOf(Change.class);
    if (a.volume() != b.volume() || !a.link().equals(b.link())) {
      c.add(Change.IMAGE);
    }
    if (!a.view().equals(b.view())) {
      c.add(Change.VIEW);
    }
    if (!a.render().equals(b.render())) {
      c.add(Change.RENDER);
    }
    if (!a.ui().equals(b.ui())) {
      c.add(Change.UI);
    }
    return c;
  }

  public void addListener(Listener l) {
    listeners.add(l);
  }

  public void removeListener(Listener l) {
    listeners.remove(l);
  }
}
