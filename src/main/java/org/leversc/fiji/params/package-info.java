/**
 * The state shared by the Swing UI and the HTTP API (SPEC §5): view, render and UI parameters as
 * immutable values, gathered with the image into one immutable {@link
 * org.leversc.fiji.params.FigureState} per moment, held by a {@link
 * org.leversc.fiji.params.FigureModel} whose updates are atomic (compare-and-set) and whose
 * listeners run outside every lock; {@link org.leversc.fiji.params.ParamsJson}, their JSON wire
 * form as pure functions; and {@link org.leversc.fiji.params.ViewCamera}, the camera and plane the
 * parameters define, for the renderers and picking alike.
 */
package org.leversc.fiji.params;
