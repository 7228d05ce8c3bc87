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

  /** The argument of the ImageJ 1 command that opens an OME-Zarr. */
  public static final String OPEN = "open";

  /** The argument of the ImageJ 1 command that sets what {@code POST /open} may open. */
  public static final String OPEN_SETTINGS = "opensettings";

  /** The argument of the ImageJ 1 command that sets the cache budgets. */
  public static final String CACHE = "cache";

  @Override
  public void run(String arg) {
    Context c = context;
    if (c == null) {
      c = new Context();
      context = c;
    }
    // Read the current image and the macro's options here: ImageJ 1 knows them on this thread,
    // not on the command's. Waits for the command, so that a macro's next line can use it.
    try {
      CommandService commands = c.service(CommandService.class);
      if (OPEN.equals(arg)) {
        commands.run(OpenOmeZarrCommand.class, true, "location", macroValue("location")).get();
      } else if (OPEN_SETTINGS.equals(arg)) {
        commands
            .run(
                OpenSettingsCommand.class,
                true,
                "roots",
                macroValue("roots"),
                "urls",
                macroValue("urls"))
            .get();
      } else if (CACHE.equals(arg)) {
        commands
            .run(
                CacheSettingsCommand.class,
                true,
                "gpu",
                macroValue("gpu"),
                "ram",
                macroValue("ram"))
            .get();
      } else {
        commands
            .run(LeverscViewerCommand.class, true, "image", WindowManager.getCurrentImage())
            .get();
      }
    } catch (InterruptedException e) {
      Thread.currentThread().interrupt();
    } catch (java.util.concurrent.ExecutionException e) {
      ij.IJ.log("Leversc Viewer: " + e.getCause());
    }
  }

  /** A value of the running macro's options ({@code key=value}), or null. */
  private static String macroValue(String key) {
    String options = ij.Macro.getOptions();
    return options == null ? null : ij.Macro.getValue(options, key, null);
  }
}
