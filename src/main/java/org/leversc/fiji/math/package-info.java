/**
 * Pure geometry and transfer-function math of SPEC §3–4: coordinates, camera, rays, the transfer
 * function, the sampling plane, picking and the plane grid. No GL, Swing or ImageJ here, so every
 * formula can be unit-tested and shared by the CPU and GL renderers.
 */
package org.leversc.fiji.math;
