/**
 * Multiresolution images larger than memory (SPEC §2a): the sources (levels of raw values read a
 * box at a time), the brick grid that the renderers sample, and the RAM brick cache that loads
 * bricks in the background. No GL and no Swing here.
 */
package org.leversc.fiji.volume.multires;
