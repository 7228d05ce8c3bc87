package org.leversc.fiji.launcher;

import java.awt.Component;
import java.awt.Container;
import java.awt.Dialog;
import java.awt.GraphicsEnvironment;
import java.awt.Label;
import java.awt.TextComponent;
import java.awt.Window;
import java.util.concurrent.Executors;
import java.util.concurrent.ScheduledExecutorService;
import java.util.concurrent.TimeUnit;
import javax.swing.AbstractButton;
import javax.swing.JLabel;
import javax.swing.text.JTextComponent;
import org.leversc.fiji.DaemonThreads;

/**
 * For scripts run where nobody sees the screen ({@code scripts/run-script}, whose display is often
 * a private Xvfb): a dialog that a script or ImageJ opens would wait forever for a click, so the
 * process prints its title and text and exits with status 1 instead.
 */
final class UnseenDialogs {

  /** How often open windows are looked at. */
  static final long PERIOD_MS = 250;

  private UnseenDialogs() {}

  /** Starts watching (a daemon thread); a no-op without a display, where no dialog can open. */
  static void watch() {
    if (GraphicsEnvironment.isHeadless()) {
      return;
    }
    ScheduledExecutorService watcher =
        Executors.newSingleThreadScheduledExecutor(DaemonThreads.named("leversc-unseen-dialogs"));
    watcher.scheduleWithFixedDelay(
        () -> {
          for (Window w : Window.getWindows()) {
            if (w instanceof Dialog d && d.isShowing()) {
              System.err.println(
                  "run-script: the script opened a dialog nobody can answer here, so it stops: "
                      + describe(d));
              System.err.flush();
              Runtime.getRuntime().halt(1); // exit hooks could wait on the blocked script
            }
          }
        },
        PERIOD_MS,
        PERIOD_MS,
        TimeUnit.MILLISECONDS);
  }

  /** The dialog's title and the texts it shows (labels, text fields; buttons in brackets). */
  static String describe(Dialog d) {
    StringBuilder sb = new StringBuilder("\"").append(d.getTitle()).append('"');
    texts(d, sb);
    return sb.toString();
  }

  /** ImageJ's MultiLineLabel keeps its text to itself: read its lines. */
  private static String multiLineText(Component label) {
    try {
      java.lang.reflect.Field f = ij.gui.MultiLineLabel.class.getDeclaredField("lines");
      f.setAccessible(true);
      String[] lines = (String[]) f.get(label);
      return lines == null ? null : String.join(" ", lines);
    } catch (ReflectiveOperationException | RuntimeException e) {
      return null; // another ImageJ version: the title says enough
    }
  }

  private static void texts(Container c, StringBuilder sb) {
    for (Component k : c.getComponents()) {
      String text = null;
      if (k instanceof Label l) {
        text = l.getText();
      } else if (k instanceof JLabel l) {
        text = l.getText();
      } else if (k instanceof TextComponent t) {
        text = t.getText();
      } else if (k instanceof JTextComponent t) {
        text = t.getText();
      } else if (k instanceof AbstractButton b) {
        text = b.getText() == null || b.getText().isEmpty() ? null : "[" + b.getText() + "]";
      } else if (k instanceof java.awt.Button b) {
        text = "[" + b.getLabel() + "]";
      } else if (k instanceof ij.gui.MultiLineLabel) {
        text = multiLineText(k); // ImageJ's messages, the macro error's included
      }
      if (text != null && !text.isBlank()) {
        sb.append(" | ").append(text.strip().replace('\n', ' '));
      }
      if (k instanceof Container inner) {
        texts(inner, sb);
      }
    }
  }
}
