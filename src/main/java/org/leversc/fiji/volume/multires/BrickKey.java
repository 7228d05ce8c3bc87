package org.leversc.fiji.volume.multires;

/**
 * Names one brick: level, time point, and brick indices along x, y, z in that level's brick grid
 * ({@link BrickGrid}).
 */
public record BrickKey(int level, int time, int bx, int by, int bz) {}
