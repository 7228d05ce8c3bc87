package org.leversc.fiji.render;

import org.leversc.fiji.volume.LoadOptions;
import org.leversc.fiji.volume.Volume;
import org.leversc.fiji.volume.VolumeLoader;
import org.leversc.fiji.volume.VoxelSource;

/**
 * What a renderer can hold and draw.
 *
 * @param maxTextureSize largest side of a 3-D texture ({@code GL_MAX_3D_TEXTURE_SIZE})
 * @param maxVolumeBytes bytes one time point of a volume may take
 * @param maxFrameSize largest side of an offscreen frame
 * @param maxChannels most channels one volume may have
 */
public record RenderLimits(
    int maxTextureSize, long maxVolumeBytes, int maxFrameSize, int maxChannels) {

  /**
   * Loads an image as these limits allow (downsampled to fit where it is too large).
   *
   * @throws IllegalArgumentException where the image has more channels than a renderer shows
   */
  public Volume load(VoxelSource source) {
    return VolumeLoader.load(source, optionsFor(source));
  }

  /**
   * Loads the first time point of a series of {@code frames}, streamed a point at a time, as {@link
   * #load} does; the other points are blank until they are sent.
   */
  public Volume loadFirstOf(VoxelSource one, int frames) {
    return VolumeLoader.loadFirstOf(one, frames, optionsFor(one));
  }

  private LoadOptions optionsFor(VoxelSource source) {
    if (source.channels() > maxChannels) {
      throw new IllegalArgumentException(
          "the image has "
              + source.channels()
              + " channels; the renderer shows at most "
              + maxChannels);
    }
    return LoadOptions.DEFAULT.withLimits(maxTextureSize, maxVolumeBytes);
  }
}
