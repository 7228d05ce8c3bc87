/**
 * The Swing viewer window: the render area (the figure's own frames) with the voxel readout, the
 * per-channel sidebar, the toolbar and the time control, all views of the figure's {@link
 * org.leversc.fiji.params.FigureState} whose edits are atomic model updates (so the API reads back
 * what the user set by hand, and a script's change meanwhile is kept). {@link
 * org.leversc.fiji.ui.Navigation} holds the gestures as pure functions.
 */
package org.leversc.fiji.ui;
