/**
 * Renderers behind one interface: {@link org.leversc.fiji.render.CpuRenderer}, the literal
 * implementation of SPEC §3–4 and the oracle for the GPU, and the JOGL raycaster in {@code
 * render.gl}, the only GL code of the project. {@link org.leversc.fiji.render.RaySetup} derives
 * everything both need from a {@link org.leversc.fiji.render.Scene}, so they cannot drift apart.
 */
package org.leversc.fiji.render;
