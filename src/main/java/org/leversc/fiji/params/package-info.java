/**
 * The parameter model shared by the Swing UI and the HTTP API (SPEC §5): view, render and UI
 * parameters as immutable values, one {@link org.leversc.fiji.params.ParameterModel} per figure
 * holding the current set with atomic, validated updates and change listeners, and their JSON wire
 * form.
 */
package org.leversc.fiji.params;
