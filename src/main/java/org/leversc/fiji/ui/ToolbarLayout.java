package org.leversc.fiji.ui;

import java.awt.Component;
import java.awt.Container;
import java.awt.Dimension;
import java.awt.FlowLayout;
import java.awt.Insets;
import java.util.function.IntSupplier;

/**
 * A flow layout for the window's toolbar that wraps onto more rows where the window is narrower
 * than the controls, so none is cut off, and tells its preferred height for the width it will get:
 * its parent's, or while nothing is laid out yet (a window being packed) the width the rest of the
 * window asks for, so the toolbar never widens the window it opens in.
 */
final class ToolbarLayout extends FlowLayout {

  private static final long serialVersionUID = 1L;
  private final transient IntSupplier widthBeforeLayout;

  /**
   * @param widthBeforeLayout the width to wrap at while the parent has none
   */
  ToolbarLayout(IntSupplier widthBeforeLayout) {
    super(FlowLayout.LEFT, 2, 2);
    this.widthBeforeLayout = widthBeforeLayout;
  }

  @Override
  public Dimension preferredLayoutSize(Container target) {
    return size(target, true);
  }

  @Override
  public Dimension minimumLayoutSize(Container target) {
    Dimension d = size(target, false);
    d.width = Math.min(d.width, 1); // any width will do: the rows wrap
    return d;
  }

  /** The width the toolbar has to lay its rows out in. */
  private int available(Container target) {
    Container parent = target.getParent();
    int w = parent != null && parent.getWidth() > 0 ? parent.getWidth() : target.getWidth();
    if (parent != null && parent.getWidth() > 0) {
      Insets pi = parent.getInsets();
      w -= pi.left + pi.right;
    }
    if (w <= 0) {
      w = widthBeforeLayout.getAsInt();
    }
    return w > 0 ? w : Integer.MAX_VALUE;
  }

  private Dimension size(Container target, boolean preferred) {
    synchronized (target.getTreeLock()) {
      Insets in = target.getInsets();
      int maxRow = available(target) - in.left - in.right - 2 * getHgap();
      int width = 0;
      int height = 0;
      int rowWidth = 0;
      int rowHeight = 0;
      for (Component c : target.getComponents()) {
        if (!c.isVisible()) {
          continue;
        }
        Dimension d = preferred ? c.getPreferredSize() : c.getMinimumSize();
        if (rowWidth > 0 && rowWidth + getHgap() + d.width > maxRow) {
          width = Math.max(width, rowWidth);
          height += rowHeight + getVgap();
          rowWidth = 0;
          rowHeight = 0;
        }
        rowWidth += (rowWidth > 0 ? getHgap() : 0) + d.width;
        rowHeight = Math.max(rowHeight, d.height);
      }
      width = Math.max(width, rowWidth);
      height += rowHeight;
      return new Dimension(
          width + in.left + in.right + 2 * getHgap(), height + in.top + in.bottom + 2 * getVgap());
    }
  }
}
