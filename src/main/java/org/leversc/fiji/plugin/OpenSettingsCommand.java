package org.leversc.fiji.plugin;

import ij.IJ;
import ij.gui.GenericDialog;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import org.leversc.fiji.http.OpenPolicy;
import org.scijava.ItemVisibility;
import org.scijava.command.Command;
import org.scijava.log.LogService;
import org.scijava.plugin.Parameter;
import org.scijava.plugin.Plugin;
import org.scijava.prefs.PrefService;

/**
 * Plugins › Leversc Open Settings…: what scripts may open by path or URL in Fiji's figures ({@code
 * POST /open}, SPEC §2a), the counterpart of {@code leverjs --open-roots} and {@code --open-urls}:
 * comma-separated directories (by default the user's home; empty for none) and whether http(s) URLs
 * may be opened. For figures opened from now on, kept in Fiji's preferences. Without values it asks
 * for them, showing the current ones; a macro gives {@code roots=} and/or {@code urls=}.
 */
@Plugin(type = Command.class, menuPath = "Plugins>Leversc Open Settings...")
public final class OpenSettingsCommand implements Command {

  @Parameter private LeverscService leversc;

  @Parameter private PrefService prefs;

  /** Comma-separated directories; asked for where neither value is given. */
  @Parameter(required = false, persist = false, visibility = ItemVisibility.INVISIBLE)
  private String roots;

  /** Whether URLs may be opened: {@code true} or {@code false}. */
  @Parameter(required = false, persist = false, visibility = ItemVisibility.INVISIBLE)
  private String urls;

  @Parameter(required = false)
  private LogService log;

  @Override
  public void run() {
    OpenPolicy now = leversc.openPolicy();
    String roots = this.roots;
    String urls = this.urls;
    if (roots == null && urls == null) {
      if (leversc.isHeadless() || IJ.getInstance() == null) { // no one to ask
        CommandErrors.report(
            leversc,
            log,
            "Leversc Open Settings: give roots= (directories, comma-separated) and/or urls=");
        return;
      }
      GenericDialog gd = new GenericDialog("Leversc Open Settings");
      gd.addStringField("Open roots", OpenSettings.format(now.roots()), 40);
      gd.addCheckbox("Open http(s) URLs", now.urls());
      gd.addMessage(
          "What scripts may open by path (inside these directories, comma-separated;\n"
              + "empty for none) or URL over the HTTP API, for figures opened from now on.");
      gd.showDialog();
      if (gd.wasCanceled()) {
        return;
      }
      roots = gd.getNextString();
      urls = Boolean.toString(gd.getNextBoolean());
    }
    try {
      List<Path> r = roots == null ? now.roots() : OpenSettings.parse(roots);
      boolean u = urls == null ? now.urls() : parseBoolean(urls);
      OpenPolicy p = new OpenPolicy(r, u);
      leversc.setOpenPolicy(p);
      OpenSettings.save(prefs, p);
    } catch (IllegalArgumentException e) {
      CommandErrors.report(leversc, log, "Leversc Open Settings: " + e.getMessage());
    }
  }

  private static boolean parseBoolean(String s) {
    return switch (s.trim().toLowerCase(Locale.ROOT)) {
      case "true", "yes", "1" -> true;
      case "false", "no", "0" -> false;
      default ->
          throw new IllegalArgumentException("urls must be true or false, got \"" + s + "\"");
    };
  }
}
