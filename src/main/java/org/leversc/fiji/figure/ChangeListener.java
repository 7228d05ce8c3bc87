package org.leversc.fiji.figure;

/** Hears of every accepted change of a figure (state or view size), on the changing thread. */
@FunctionalInterface
public interface ChangeListener {
  void figureChanged();
}
