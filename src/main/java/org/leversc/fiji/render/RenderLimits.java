package org.leversc.fiji.render;

/**
 * What a renderer can hold and draw.
 *
 * @param maxTextureSize largest side of a 3-D texture ({@code GL_MAX_3D_TEXTURE_SIZE})
 * @param maxVolumeBytes bytes one time point of a volume may take
 * @param maxFrameSize largest side of an offscreen frame
 * @param maxChannels most channels one volume may have
 */
public record RenderLimits(
    int maxTextureSize, long maxVolumeBytes, int maxFrameSize, int maxChannels) {}
