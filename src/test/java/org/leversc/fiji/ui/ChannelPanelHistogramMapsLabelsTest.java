package org.leversc.fiji.ui;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.event.InputEvent;
import java.awt.event.MouseEvent;
import javax.swing.SwingUtilities;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.leversc.fiji.figure.Figure;
import org.leversc.fiji.math.ColorMap;
import org.leversc.fiji.params.ParamsJson;
import org.leversc.fiji.volume.SampleSpheroid;

/** The sidebar's histogram with draggable levels, the colour map chooser and the label row. */
class ChannelPanelHistogramMapsLabelsTest {

  private WindowHarness h;
  private Figure figure;
  private FigureWindow window;

  @BeforeEach
  void open() throws Exception {
    h = new WindowHarness(160, 120, new SampleSpheroid(48, 48, 24));
    figure = h.figure;
    window = h.window;
  }

  @AfterEach
  void close() throws Exception {
    if (h != null) {
      h.close();
    }
  }

  private void post(String json) throws Exception {
    var update = ParamsJson.parse(json);
    figure.model().update(s -> ParamsJson.merge(s, "renderParams", update));
    WindowHarness.settle();
  }

  private void plotMouse(TransferPlot plot, int id, int x, int y, int mods) throws Exception {
    SwingUtilities.invokeAndWait(
        () ->
            plot.dispatchEvent(
                new MouseEvent(
                    plot,
                    id,
                    System.currentTimeMillis(),
                    mods,
                    x,
                    y,
                    id == MouseEvent.MOUSE_DRAGGED ? 0 : 1,
                    false,
                    id == MouseEvent.MOUSE_DRAGGED ? MouseEvent.NOBUTTON : MouseEvent.BUTTON1)));
  }

  private void dragOnPlot(TransferPlot plot, int x0, int y0, int x1, int y1) throws Exception {
    int down = InputEvent.BUTTON1_DOWN_MASK;
    plotMouse(plot, MouseEvent.MOUSE_PRESSED, x0, y0, down);
    plotMouse(plot, MouseEvent.MOUSE_DRAGGED, (x0 + x1) / 2, (y0 + y1) / 2, down);
    plotMouse(plot, MouseEvent.MOUSE_DRAGGED, x1, y1, down);
    plotMouse(plot, MouseEvent.MOUSE_RELEASED, x1, y1, 0);
  }

  @Test
  void draggingALevelOnTheHistogramMovesIt() throws Exception {
    post("[{\"dark\": 0.1, \"medium\": 0.5, \"bright\": 0.9}]");
    TransferPlot plot = window.channelPanel(0).plot;
    assertTrue(plot.getWidth() > 50 && plot.getHeight() > 30, "laid out: " + plot.getSize());
    int w = plot.getWidth() - 1;
    int y = plot.getHeight() / 4;
    dragOnPlot(plot, plot.xOf(0.1), y, (int) Math.round(0.4 * w), y);
    assertEquals(0.4, figure.state().render().get(0).dark(), 1.0 / w);
    dragOnPlot(plot, plot.xOf(0.9), y, (int) Math.round(0.7 * w), y);
    assertEquals(0.7, figure.state().render().get(0).bright(), 1.0 / w);
    // Medium's handle sits at the levels' midpoint; dragging it up raises medium.
    int mx = plot.xOf(0.55);
    dragOnPlot(plot, mx, plot.yOf(0.5), mx, plot.yOf(0.8));
    assertEquals(0.8, figure.state().render().get(0).medium(), 0.05);
    assertEquals(0.4, figure.state().render().get(0).dark(), 1.0 / w, "dark stays");
    // A press away from every handle moves nothing.
    var was = figure.state().render().get(0);
    double[] before = {was.dark(), was.medium(), was.bright()};
    plotMouse(plot, MouseEvent.MOUSE_PRESSED, plot.xOf(0.05), y, InputEvent.BUTTON1_DOWN_MASK);
    plotMouse(plot, MouseEvent.MOUSE_DRAGGED, plot.xOf(0.2), y, InputEvent.BUTTON1_DOWN_MASK);
    var p = figure.state().render().get(0);
    assertArrayEquals(before, new double[] {p.dark(), p.medium(), p.bright()}, 1.0 / w);
  }

  @Test
  void theHistogramCountsTheChannelsValues() throws Exception {
    long[] counts = window.channelPanel(0).histogramCounts();
    long total = 0;
    for (long n : counts) {
      total += n;
    }
    assertEquals(48L * 48 * 24, total, "every voxel of a small image");
    assertTrue(counts[0] > 0, "the background");
  }

  @Test
  void theMapChooserAndTheApiAreOneState() throws Exception {
    ChannelPanel panel = window.channelPanel(0);
    SwingUtilities.invokeAndWait(() -> panel.lut.setSelectedItem(ColorMap.named("fire")));
    assertEquals(ColorMap.named("fire"), figure.state().render().get(0).lut());
    post("[{\"lut\": \"viridis\", \"gamma\": 2}]");
    assertEquals(ColorMap.named("viridis"), panel.lut.getSelectedItem());
    assertEquals(2.0, ((Number) panel.gamma.getValue()).doubleValue());
    SwingUtilities.invokeAndWait(() -> panel.gamma.setValue(0.5));
    assertEquals(0.5, figure.state().render().get(0).gamma());
  }

  @Test
  void aClickedIdCanBeHiddenOrShownAlone() throws Exception {
    h.close();
    // Blocks of 8³ voxels, each its own id (1…), beside nothing else.
    h =
        new WindowHarness(
            160,
            120,
            org.leversc.fiji.render.TestScenes.function(
                32,
                32,
                16,
                1,
                1,
                new double[] {1, 1, 1},
                (t, c, x, y, z) -> 1 + x / 8 + 4 * (y / 8) + 16 * (z / 8)));
    figure = h.figure;
    window = h.window;
    post("[{\"labels\": true}]");
    ChannelPanel panel = window.channelPanel(0);
    assertTrue(panel.pickedId.isShowing(), "a label channel shows its id row");
    // A point of the view over a voxel whose value (taken as an id) is not 0.
    int x = -1;
    int y = -1;
    for (int d = 0; d < 40 && x < 0; d++) {
      var p = figure.pick(h.cx() + d, h.cy());
      if (p != null && p.raw() != null && Math.round(p.raw()[0]) != 0) {
        x = h.cx() + d;
        y = h.cy();
      }
    }
    assertTrue(x >= 0, "some voxel near the centre holds an id");
    h.mouse(MouseEvent.MOUSE_PRESSED, x, y, InputEvent.BUTTON1_DOWN_MASK, 1, 1);
    h.mouse(MouseEvent.MOUSE_RELEASED, x, y, 0, MouseEvent.BUTTON1, 1);
    WindowHarness.settle();
    long id = Math.round(figure.pick(x, y).raw()[0]);
    assertEquals("id " + id, panel.pickedId.getText());
    SwingUtilities.invokeAndWait(panel.hideId::doClick);
    assertArrayEquals(new int[] {(int) id}, figure.state().render().get(0).hiddenLabels());
    SwingUtilities.invokeAndWait(panel.onlyId::doClick);
    assertEquals((int) id, figure.state().render().get(0).soloLabel());
    SwingUtilities.invokeAndWait(panel.allIds::doClick);
    assertEquals(0, figure.state().render().get(0).hiddenLabels().length);
    assertNull(figure.state().render().get(0).soloLabel());
  }
}
