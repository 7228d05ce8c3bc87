package org.leversc.fiji.ui;

import java.awt.Dimension;
import java.awt.Point;
import java.awt.Rectangle;

/**
 * Where a new viewer window goes, as ImageJ places its own: beside the window it comes from, never
 * over it where the screen has room, always on the screen.
 */
public final class WindowPlacement {

  /** The gap between the source window and the new one. */
  static final int GAP = 8;

  /** The narrowest a window is made to fit beside its source. */
  static final int MIN_WIDTH = 640;

  private WindowPlacement() {}

  /**
   * The bounds of a window of {@code size}: as {@link #place}, but where it fits beside the source
   * on neither side at full width, narrowed (to at least {@link #MIN_WIDTH}) to fit on the roomier
   * side, as ImageJ shrinks windows to the screen.
   */
  public static Rectangle bounds(
      Rectangle source, Rectangle anchor, Dimension size, Rectangle screen) {
    if (source != null) {
      int right = screen.x + screen.width - (source.x + source.width + GAP);
      int left = source.x - GAP - screen.x;
      int room = Math.max(right, left);
      if (size.width > room && room >= Math.min(MIN_WIDTH, size.width)) {
        Dimension narrowed = new Dimension(room, size.height);
        return new Rectangle(place(source, anchor, narrowed, screen), narrowed);
      }
    }
    return new Rectangle(place(source, anchor, size, screen), size);
  }

  /**
   * The top-left corner of a window of {@code size}: right of {@code source} where it fits on
   * {@code screen}, else left of it, else offset from its corner; below {@code anchor} (the ImageJ
   * toolbar) where there is no source window; centred on the screen where there is neither.
   *
   * @param source the bounds of the window the image is shown in, or null
   * @param anchor the bounds of the application's main window, or null
   * @param size the new window's size
   * @param screen the usable screen area
   */
  public static Point place(Rectangle source, Rectangle anchor, Dimension size, Rectangle screen) {
    int x;
    int y;
    if (source != null) {
      y = source.y;
      if (source.x + source.width + GAP + size.width <= screen.x + screen.width) {
        x = source.x + source.width + GAP;
      } else if (source.x - GAP - size.width >= screen.x) {
        x = source.x - GAP - size.width;
      } else {
        x = source.x + 4 * GAP;
        y = source.y + 4 * GAP;
      }
    } else if (anchor != null) {
      x = anchor.x;
      y = anchor.y + anchor.height + GAP;
    } else {
      x = screen.x + (screen.width - size.width) / 2;
      y = screen.y + (screen.height - size.height) / 2;
    }
    x = Math.max(screen.x, Math.min(x, screen.x + screen.width - size.width));
    y = Math.max(screen.y, Math.min(y, screen.y + screen.height - size.height));
    return new Point(x, y);
  }
}
