package org.leversc.fiji.plugin;

import ij.ImagePlus;
import ij.WindowManager;
import org.scijava.ItemVisibility;
import org.scijava.command.Command;
import org.scijava.log.LogService;
import org.scijava.plugin.Parameter;
import org.scijava.plugin.Plugin;

/**
 * Plugins › Leversc Viewer: shows the current image in a new figure. It reads the current image
 * from ImageJ itself, so it runs the same in Fiji and in the standalone launcher.
 */
@Plugin(type = Command.class, menuPath = "Plugins>Leversc Viewer")
public final class LeverscViewerCommand implements Command {

  @Parameter private LeverscService leversc;

  @Parameter(required = false, persist = false, visibility = ItemVisibility.INVISIBLE)
  private ImagePlus image;

  @Parameter(required = false)
  private LogService log;

  /** The figure shown, after {@link #run()}. */
  private LeverscFigure shown;

  @Override
  public void run() {
    ImagePlus imp = image != null ? image : WindowManager.getCurrentImage();
    if (imp == null) {
      CommandErrors.report(leversc, log, "Leversc Viewer: open an image first.");
      return;
    }
    try {
      shown = leversc.show(imp);
      LeverscMacroFunctions.registerIfInMacro(leversc, shown.number());
    } catch (RuntimeException e) {
      CommandErrors.report(leversc, log, "Leversc Viewer: " + e.getMessage());
    }
  }

  public LeverscFigure shown() {
    return shown;
  }
}
