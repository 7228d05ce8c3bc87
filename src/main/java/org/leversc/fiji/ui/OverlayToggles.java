package org.leversc.fiji.ui;

import java.util.LinkedHashMap;
import java.util.Map;
import javax.swing.JToggleButton;
import javax.swing.JToolBar;
import javax.swing.SwingUtilities;
import org.leversc.fiji.params.FigureModel;
import org.leversc.fiji.params.UiElement;
import org.leversc.fiji.params.UiParams;

/**
 * Toolbar toggles for what is drawn over the volume: the plane grid, the scale bar and the axes
 * triad, each one {@code uiParams} field, so a script's change shows in the button and back.
 */
final class OverlayToggles {

  private final FigureModel model;
  final Map<UiElement, JToggleButton> buttons = new LinkedHashMap<>();
  private final FigureModel.Listener listener;
  private boolean updating;

  /** Adds the toggles to {@code toolbar}; {@link #dispose()} stops them following the model. */
  OverlayToggles(FigureModel model, JToolBar toolbar) {
    this.model = model;
    add(toolbar, UiElement.PLANE_GRID, "Grid", "the yellow grid on the sampling plane");
    add(
        toolbar,
        UiElement.SCALE_BAR,
        "Scale bar",
        "a scale bar at the plane's depth (in captures too)");
    add(toolbar, UiElement.AXES, "Axes", "the x/y/z orientation triad (in captures too)");
    listener = (b, n, c) -> SwingUtilities.invokeLater(this::refresh);
    model.addListener(listener);
    refresh();
  }

  private void add(JToolBar toolbar, UiElement element, String label, String tip) {
    JToggleButton b = new JToggleButton(label);
    b.setName(element.wireName());
    b.setToolTipText("show " + tip);
    b.setFocusable(false);
    b.addActionListener(
        e -> {
          if (!updating) {
            boolean shown = b.isSelected();
            model.update(s -> s.withUi(s.ui().withShown(element, shown)));
          }
        });
    buttons.put(element, b);
    toolbar.add(b);
  }

  void refresh() {
    updating = true;
    try {
      UiParams ui = model.state().ui();
      buttons.forEach((element, b) -> b.setSelected(ui.isShown(element)));
    } finally {
      updating = false;
    }
  }

  void dispose() {
    model.removeListener(listener);
  }
}
