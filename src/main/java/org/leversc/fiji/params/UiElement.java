package org.leversc.fiji.params;

/**
 * The parts of a figure's window that {@code uiParams} show or hide, each with its wire name. The
 * window and the renderers ask {@link UiParams#isShown(UiElement)}; only this package knows the
 * strings the wire carries.
 */
public enum UiElement {
  /** The per-channel controls beside the view. */
  SIDEBAR("sidebar"),
  /** The toolbar. */
  WEB_TOOLBAR("webToolbar"),
  /** The time-point control. */
  CLOCK_BUTTON("clockButton"),
  /** The grid on the sampling plane, drawn in frames. */
  PLANE_GRID("planeGrid"),
  /** The readout of the voxel under the mouse. */
  COORDINATES("coordinates"),
  /** The scale bar, drawn over frames. */
  SCALE_BAR("scaleBar"),
  /** The x/y/z orientation triad, drawn over frames. */
  AXES("axes");

  private final String wireName;

  UiElement(String wireName) {
    this.wireName = wireName;
  }

  /** The field's name in {@code uiParams}. */
  public String wireName() {
    return wireName;
  }
}
