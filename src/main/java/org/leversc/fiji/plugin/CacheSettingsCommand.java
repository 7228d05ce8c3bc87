package org.leversc.fiji.plugin;

import ij.IJ;
import ij.gui.GenericDialog;
import org.leversc.fiji.volume.multires.CacheBudgets;
import org.scijava.ItemVisibility;
import org.scijava.command.Command;
import org.scijava.log.LogService;
import org.scijava.plugin.Parameter;
import org.scijava.plugin.Plugin;
import org.scijava.prefs.PrefService;

/**
 * Plugins › Leversc Cache Settings…: the budgets of the GPU and RAM brick caches of multiresolution
 * images (SPEC §2a), as sizes such as {@code 256m} or {@code 2g}, for images opened from now on and
 * kept in Fiji's preferences. Without values it asks for them, showing the current ones.
 */
@Plugin(type = Command.class, menuPath = "Plugins>Leversc Cache Settings...")
public final class CacheSettingsCommand implements Command {

  @Parameter private LeverscService leversc;

  @Parameter private PrefService prefs;

  /** GPU budget, e.g. {@code 256m}; asked for where neither value is given. */
  @Parameter(required = false, persist = false, visibility = ItemVisibility.INVISIBLE)
  private String gpu;

  /** RAM budget, e.g. {@code 2g}. */
  @Parameter(required = false, persist = false, visibility = ItemVisibility.INVISIBLE)
  private String ram;

  @Parameter(required = false)
  private LogService log;

  @Override
  public void run() {
    CacheBudgets now = leversc.cacheBudgets();
    String gpu = this.gpu;
    String ram = this.ram;
    if (gpu == null && ram == null) {
      if (leversc.isHeadless() || IJ.getInstance() == null) { // no one to ask
        CommandErrors.report(
            leversc,
            log,
            "Leversc Cache Settings: give gpu= and/or ram= (sizes such as 256m, 2g).");
        return;
      }
      GenericDialog gd = new GenericDialog("Leversc Cache Settings");
      gd.addStringField("GPU cache", CacheSettings.format(now.gpuBytes()), 8);
      gd.addStringField("RAM cache", CacheSettings.format(now.ramBytes()), 8);
      gd.addMessage(
          "Sizes such as 256m or 2g, for multiresolution images opened from now on.\n"
              + "Java's own heap limit (-Xmx) is "
              + CacheSettings.format(Runtime.getRuntime().maxMemory())
              + ".");
      gd.showDialog();
      if (gd.wasCanceled()) {
        return;
      }
      gpu = gd.getNextString().trim();
      ram = gd.getNextString().trim();
    }
    try {
      CacheBudgets b = now;
      if (gpu != null && !gpu.isBlank()) {
        b = b.withGpuBytes(CacheSettings.parse("GPU cache", gpu.trim()));
      }
      if (ram != null && !ram.isBlank()) {
        b = b.withRamBytes(CacheSettings.parse("RAM cache", ram.trim()));
      }
      leversc.setCacheBudgets(b);
      CacheSettings.save(prefs, b);
    } catch (IllegalArgumentException e) {
      CommandErrors.report(leversc, log, "Leversc Cache Settings: " + e.getMessage());
    }
  }
}
