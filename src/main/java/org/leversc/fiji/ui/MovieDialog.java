package org.leversc.fiji.ui;

import javax.swing.JButton;
import javax.swing.JDialog;
import javax.swing.JFrame;

/** The Movie panel in a window of its own beside the figure's, opened from the toolbar. */
final class MovieDialog {

  private MovieDialog() {}

  /** The toolbar's "Movie…" button: shows the panel (one dialog per figure window). */
  static JButton button(JFrame owner, MoviePanel panel) {
    JButton b = new JButton("Movie…");
    b.setName("movie");
    b.setToolTipText("keyframes, preview, 360° turn, AVI or stack");
    JDialog[] dialog = new JDialog[1];
    b.addActionListener(
        e -> {
          // one dialog per window, made on first use
          if (dialog[0] == null) {
            JDialog d = new JDialog(owner, "Movie: " + owner.getTitle(), false);
            d.setContentPane(panel);
            d.pack();
            java.awt.Rectangle screen = screen(owner);
            d.setSize(Math.min(d.getWidth(), screen.width), Math.min(d.getHeight(), screen.height));
            d.setLocation(placement(owner.getBounds(), d.getSize(), screen));
            dialog[0] = d;
          }
          dialog[0].setVisible(true);
        });
    return b;
  }

  /** The usable area of the screen {@code w} is on (less task bars and docks). */
  static java.awt.Rectangle screen(java.awt.Window w) {
    java.awt.GraphicsConfiguration gc = w.getGraphicsConfiguration();
    java.awt.Rectangle s = gc.getBounds();
    java.awt.Insets in = java.awt.Toolkit.getDefaultToolkit().getScreenInsets(gc);
    return new java.awt.Rectangle(
        s.x + in.left, s.y + in.top, s.width - in.left - in.right, s.height - in.top - in.bottom);
  }

  /**
   * Beside the figure window (right of it where it fits, else left, else over its corner), always
   * wholly on the screen: it opened partly off-screen beside a window near the screen's edge.
   */
  static java.awt.Point placement(
      java.awt.Rectangle owner, java.awt.Dimension size, java.awt.Rectangle screen) {
    return WindowPlacement.place(owner, null, size, screen);
  }
}
