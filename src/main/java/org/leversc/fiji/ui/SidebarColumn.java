package org.leversc.fiji.ui;

import java.awt.BorderLayout;
import java.awt.Dimension;
import java.awt.Rectangle;
import javax.swing.JPanel;
import javax.swing.JScrollPane;
import javax.swing.ScrollPaneConstants;
import javax.swing.Scrollable;
import javax.swing.SwingConstants;

/**
 * The sidebar's column of channel panels inside its scroll pane: as wide as the pane (so there is
 * never a horizontal scrollbar; panels shrink to fit), scrolled a sensible amount per wheel notch.
 */
final class SidebarColumn extends JPanel implements Scrollable {

  private static final long serialVersionUID = 1L;

  /** Pixels per wheel notch or arrow click: about one slider row. */
  static final int UNIT_INCREMENT = 24;

  SidebarColumn() {
    super(new BorderLayout());
  }

  /** Sets the pane up for a column: vertical scrolling only, {@link #UNIT_INCREMENT} a notch. */
  static void configure(JScrollPane pane) {
    pane.setHorizontalScrollBarPolicy(ScrollPaneConstants.HORIZONTAL_SCROLLBAR_NEVER);
    pane.getVerticalScrollBar().setUnitIncrement(UNIT_INCREMENT);
  }

  @Override
  public Dimension getPreferredScrollableViewportSize() {
    return getPreferredSize();
  }

  @Override
  public int getScrollableUnitIncrement(Rectangle visible, int orientation, int direction) {
    return UNIT_INCREMENT;
  }

  @Override
  public int getScrollableBlockIncrement(Rectangle visible, int orientation, int direction) {
    return orientation == SwingConstants.VERTICAL
        ? Math.max(UNIT_INCREMENT, visible.height - UNIT_INCREMENT)
        : visible.width;
  }

  @Override
  public boolean getScrollableTracksViewportWidth() {
    return true;
  }

  @Override
  public boolean getScrollableTracksViewportHeight() {
    return false;
  }
}
