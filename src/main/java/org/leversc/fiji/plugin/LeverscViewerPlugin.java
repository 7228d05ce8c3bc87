package org.leversc.fiji.plugin;

import ij.WindowManager;
import ij.plugin.PlugIn;
import org.scijava.Context;
import org.scijava.command.CommandService;

/**
 * The ImageJ 1 face of {@link LeverscViewerCommand}, for the standalone launcher, which has ImageJ
 * 1 menus but no ImageJ 2 layer to show SciJava commands in them. Fiji does not use it: there the
 * command itself is in the menu.
 */
public final class LeverscViewerPlugin implements PlugIn {

  private static volatile Context context;

  /** The SciJava context that runs the command (the launcher sets it). */
  public static void setContext(Context c) {
    context = c;
  }

  @Override
  public void run(String arg) {
    Context c = context;
    if (c == null) {
      c = new Context();
      context = c;
    }
    // Read the current image here: ImageJ 1 knows it on this thread, not on the command's.
    // Waits for the figure, so that a macro's next line can use it.
    try {
      c.service(CommandService.class)
          .run(LeverscViewerCommand.class, true, "image", WindowManager.getCurrentImage())
          .get();
    } catch (InterruptedException e) {
      Thread.currentThread().interrupt();
    } catch (java.util.concurrent.ExecutionException e) {
      ij.IJ.log("Leversc Viewer: " + e.getCause());
    }
  }
}
