/**
 * The volume model: normalized 8- or 16-bit channels ready for 3-D textures, built from any {@link
 * org.leversc.fiji.volume.VoxelSource} (ImageJ hyperstacks, imglib2 images, raw uint8 uploads, the
 * built-in sample) by one loader that also downsamples what the GPU cannot hold.
 */
package org.leversc.fiji.volume;
