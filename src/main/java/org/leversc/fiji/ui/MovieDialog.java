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
            d.setLocation(owner.getX() + owner.getWidth(), owner.getY());
            dialog[0] = d;
          }
          dialog[0].setVisible(true);
        });
    return b;
  }
}
