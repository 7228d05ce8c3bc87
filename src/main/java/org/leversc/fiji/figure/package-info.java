/**
 * One figure: its {@link org.leversc.fiji.params.FigureModel} (the state every window, macro,
 * script and route updates), the render scheduler that draws that state on demand on the figure's
 * own thread (view frames, previews, bounded offscreen captures) and knows when every accepted
 * change is on screen, and picking. Shared by the HTTP API and the Swing window; knows renderers
 * only through {@link org.leversc.fiji.render.Renderer}.
 */
package org.leversc.fiji.figure;
