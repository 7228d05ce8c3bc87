/**
 * The Swing viewer window: the GL render area with the voxel readout, the per-channel sidebar, the
 * toolbar and the time control, all views of one {@link org.leversc.fiji.params.ParameterModel} (so
 * the API reads back what the user set by hand). {@link org.leversc.fiji.ui.Navigation} holds the
 * gestures as pure functions.
 */
package org.leversc.fiji.ui;
