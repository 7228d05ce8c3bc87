/**
 * The figure model: one window's worth of state (a volume, its parameters, a renderer) with a
 * render scheduler that draws on demand and knows when every accepted change is on screen. Shared
 * by the HTTP API and the Swing window; knows renderers only through {@link
 * org.leversc.fiji.render.Renderer}.
 */
package org.leversc.fiji.figure;
