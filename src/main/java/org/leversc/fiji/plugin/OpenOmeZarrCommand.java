package org.leversc.fiji.plugin;

import ij.IJ;
import ij.gui.GenericDialog;
import org.scijava.ItemVisibility;
import org.scijava.command.Command;
import org.scijava.log.LogService;
import org.scijava.plugin.Parameter;
import org.scijava.plugin.Plugin;
import org.scijava.prefs.PrefService;

/**
 * Plugins › Leversc Open OME-Zarr…: opens a multiresolution image (an OME-Zarr directory, or an
 * http(s) URL of one) in a new figure (SPEC §2a). Without a {@code location} it asks for one: a
 * directory (Browse… is ImageJ's directory chooser) or a URL typed into the same field. Fiji's own
 * dialog may open anything the user can read, so no {@code --open-roots} applies here.
 */
@Plugin(type = Command.class, menuPath = "Plugins>Leversc Open OME-Zarr...")
public final class OpenOmeZarrCommand implements Command {

  /** {@link LeverscPrefs} key of the last location opened, offered next time. */
  static final String LAST_KEY = "lastOpened";

  @Parameter private LeverscService leversc;

  @Parameter private PrefService prefs;

  /** The directory or URL; asked for where not given (macros: {@code location=…}). */
  @Parameter(required = false, persist = false, visibility = ItemVisibility.INVISIBLE)
  private String location;

  @Parameter(required = false)
  private LogService log;

  private LeverscFigure shown;

  @Override
  public void run() {
    String where = location == null ? "" : location.trim();
    if (where.isEmpty()) {
      if (leversc.isHeadless() || IJ.getInstance() == null) { // no one to ask
        CommandErrors.report(
            leversc,
            log,
            "Leversc Open OME-Zarr: give the location (a directory or an http(s) URL).");
        return;
      }
      where = ask(LeverscPrefs.get(prefs, LAST_KEY));
      if (where == null) {
        return; // cancelled
      }
    }
    try {
      shown = leversc.open(where);
      LeverscPrefs.put(prefs, LAST_KEY, where);
      LeverscMacroFunctions.registerIfInMacro(leversc, shown.number());
    } catch (java.io.IOException | RuntimeException e) {
      CommandErrors.report(
          leversc, log, "Leversc Open OME-Zarr: cannot open " + where + ": " + e.getMessage());
    }
  }

  /**
   * The location typed or chosen, or null where the dialog was cancelled or left empty.
   *
   * @param last the location offered (the last one opened), or null for none
   */
  static String ask(String last) {
    GenericDialog gd = new GenericDialog("Open OME-Zarr");
    gd.addDirectoryField("Location", last == null ? "" : last, 40);
    gd.addMessage("An OME-Zarr directory (Browse...), or an http(s) URL of one.");
    gd.showDialog();
    if (gd.wasCanceled()) {
      return null;
    }
    String s = gd.getNextString().trim();
    return s.isEmpty() ? null : s;
  }

  /** The figure opened, after {@link #run()}; null where nothing was opened. */
  public LeverscFigure shown() {
    return shown;
  }
}
