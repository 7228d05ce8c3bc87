package org.leversc.fiji.plugin;

import ij.ImagePlus;
import ij.ImageStack;
import java.util.Arrays;
import org.leversc.fiji.render.RenderLimits;
import org.leversc.fiji.volume.ImagePlusSource;
import org.leversc.fiji.volume.LoadOptions;
import org.leversc.fiji.volume.VolumeLoader;
import org.leversc.fiji.volume.multires.CacheBudgets;
import org.leversc.fiji.volume.multires.MultiResolutionImage;
import org.leversc.fiji.volume.multires.PreviewLimits;
import org.leversc.fiji.volume.multires.VirtualStackSource;

/**
 * Which way an ImageJ image goes into a figure (SPEC §2a): in core, read whole ({@link
 * org.leversc.fiji.volume.ImagePlusSource}), or out of core as a multiresolution image ({@link
 * org.leversc.fiji.volume.multires.VirtualStackSource}: planes read on demand, coarser levels
 * derived, the preview filling behind, bricks loaded as the view needs them).
 *
 * <p>An image whose stack is in memory always opens in core: its planes are in the heap already. A
 * virtual stack ({@link ImageStack#isVirtual()}) opens in core only where the in-core loader holds
 * it whole at its own resolution and bit depth (no side over the renderer's largest 3-D texture,
 * one time point within the renderer's bytes per volume) in at most {@link
 * MultiResolutionImage#coarseBytes} (half the RAM cache budget, 16 to 512 MiB): in core such a
 * stack costs no more memory than the out-of-core route's own preview may, it draws faster and its
 * values are all there at once. Every other virtual stack, however large, goes out of core, where
 * nothing requires it to fit in RAM or on the GPU.
 */
final class ImagePlusRoute {

  private ImagePlusRoute() {}

  /** Whether {@code imp} is shown out of core under the renderer's limits and the budgets. */
  static boolean outOfCore(ImagePlus imp, RenderLimits limits, CacheBudgets budgets) {
    ImageStack stack = imp.getStack();
    if (stack == null || !stack.isVirtual()) {
      return false;
    }
    if (inCoreBytes(imp) > MultiResolutionImage.coarseBytes(budgets)) {
      return true;
    }
    int[] dims = {imp.getWidth(), imp.getHeight(), imp.getNSlices()};
    LoadOptions options =
        LoadOptions.DEFAULT
            .withLimits(limits.maxTextureSize(), limits.maxVolumeBytes())
            .withBitDepth(storedBits(imp));
    // Downsampled in core (or at fewer bits) is a loss the out-of-core route does not make.
    return !Arrays.equals(VolumeLoader.fittedDims(dims, channels(imp), options), dims);
  }

  /**
   * The source of a virtual stack shown out of core under {@code budgets}: it keeps the planes its
   * preview fill needs to read each plane about once ({@link VirtualStackSource#previewPlaneBytes})
   * or the default, whichever is more, within half the RAM cache budget; {@link #brickBudgets}
   * gives the brick cache the rest, so that both together stay within the budget.
   */
  static VirtualStackSource source(ImagePlus imp, CacheBudgets budgets) {
    long most = budgets.ramBytes() / 2;
    VirtualStackSource s = new VirtualStackSource(imp, 1); // sized below, before any read
    long want =
        s.previewPlaneBytes(
            PreviewLimits.DEFAULT.maxSide(),
            MultiResolutionImage.coarseBytes(budgets.withRamBytes(budgets.ramBytes() - most)));
    return s.keeping(Math.min(most, Math.max(want, VirtualStackSource.defaultPlaneCacheBytes())));
  }

  /**
   * The budgets of the brick cache beside a source's kept planes: the RAM cache less them, and at
   * least half of it (where one plane alone takes more than the other half, the plane is read
   * anyway: a virtual stack has no smaller unit).
   */
  static CacheBudgets brickBudgets(CacheBudgets budgets, VirtualStackSource s) {
    long ram = budgets.ramBytes();
    return budgets.withRamBytes(Math.max(ram - s.planeCacheBytes(), ram - ram / 2));
  }

  /**
   * The bytes the in-core loader stores the whole image in, all channels and time points: one a
   * value for 8-bit and RGB data, two for the rest.
   */
  static long inCoreBytes(ImagePlus imp) {
    return (long) imp.getWidth()
        * imp.getHeight()
        * imp.getNSlices()
        * channels(imp)
        * imp.getNFrames()
        * (storedBits(imp) / 8);
  }

  /** Channels as the viewer counts them (three per ImageJ channel of an RGB image). */
  private static int channels(ImagePlus imp) {
    return new ImagePlusSource(imp).channels();
  }

  private static int storedBits(ImagePlus imp) {
    int bits = imp.getBitDepth();
    return bits == 8 || bits == 24 ? 8 : 16;
  }
}
