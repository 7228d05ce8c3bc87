package org.leversc.fiji.plugin;

import com.fasterxml.jackson.databind.JsonNode;
import ij.ImagePlus;
import ij.process.ColorProcessor;
import java.util.List;
import java.util.Map;
import org.leversc.fiji.figure.Figure;
import org.leversc.fiji.http.FigureServer;
import org.leversc.fiji.math.Mat3;
import org.leversc.fiji.params.ParamsJson;
import org.leversc.fiji.render.Frame;
import org.leversc.fiji.ui.FigureWindow;

/**
 * A figure as scripts see it: its number and port, its parameters as plain maps and lists (what
 * Groovy, Python and the macro language handle), frame capture as ImageJ images.
 */
public final class LeverscFigure {

  private final Figure figure;
  private final FigureServer server;
  private volatile FigureWindow window;

  LeverscFigure(Figure figure, FigureServer server) {
    this.figure = figure;
    this.server = server;
  }

  public int number() {
    return figure.number();
  }

  /** The port of this figure's HTTP API. */
  public int port() {
    return server.port();
  }

  /** The figure model (volume, parameter model, renderer). */
  public Figure figure() {
    return figure;
  }

  /** The window, or null for a headless figure. */
  public FigureWindow window() {
    return window;
  }

  void setWindow(FigureWindow w) {
    window = w;
  }

  /**
   * The ImageJ image shown, or null where the image shown came from elsewhere (a script's upload
   * replaces the link, so the window stops following an ImagePlus it no longer shows).
   */
  public ImagePlus source() {
    return figure.state().link().source() instanceof ImagePlus imp ? imp : null;
  }

  FigureServer server() {
    return server;
  }

  /** The view parameters as a map (SPEC §5 field names). */
  public Map<String, Object> getViewParams() {
    return ParamsJson.toMap(ParamsJson.read(figure.state(), "viewParams"));
  }

  /** The render parameters, one map per channel. */
  @SuppressWarnings("unchecked")
  public List<Map<String, Object>> getRenderParams() {
    return (List<Map<String, Object>>)
        (List<?>) ParamsJson.toList(ParamsJson.read(figure.state(), "renderParams"));
  }

  public Map<String, Object> getUiParams() {
    return ParamsJson.toMap(ParamsJson.read(figure.state(), "uiParams"));
  }

  /** Writes all three parameter sets to a JSON file, to reproduce this view later. */
  public void saveParams(String path) throws java.io.IOException {
    java.nio.file.Files.writeString(
        java.nio.file.Path.of(path),
        ParamsJson.snapshot(figure.state()).toPrettyString(),
        java.nio.charset.StandardCharsets.UTF_8);
  }

  /** Applies a file written by {@link #saveParams} (or by the Python client), atomically. */
  public void loadParams(String path) throws java.io.IOException {
    JsonNode snapshot = ParamsJson.parse(java.nio.file.Path.of(path));
    figure.model().update(s -> ParamsJson.restore(s, snapshot));
  }

  /**
   * Updates view parameters from a map or a JSON string; fields not named keep their values.
   *
   * @throws org.leversc.fiji.params.InvalidParameterException naming a bad field (nothing changes)
   */
  public void setViewParams(Object mapOrJson) {
    set("viewParams", mapOrJson);
  }

  /** Updates render parameters from a list of maps, one map (channel 1), or JSON. */
  public void setRenderParams(Object listMapOrJson) {
    set("renderParams", listMapOrJson);
  }

  public void setUiParams(Object mapOrJson) {
    set("uiParams", mapOrJson);
  }

  /**
   * Turns the view by {@code degrees} about an axis of the screen (x right, y down, z into the
   * screen), from whatever view is current, in one atomic step.
   */
  public void rotate(double ax, double ay, double az, double degrees) {
    Mat3 delta = Mat3.rotation(ax, ay, az, Math.toRadians(degrees));
    figure
        .model()
        .updateView(
            v -> v.withWorldRot(delta.times(v.rotation()).orthonormalized().toColumnMajor4x4()));
  }

  private void set(String kind, Object value) {
    JsonNode tree = ParamsJson.tree(value);
    figure.model().update(s -> ParamsJson.merge(s, kind, tree));
  }

  /** True once every accepted change is drawn (asking schedules the drawing). */
  public boolean drawComplete() {
    return figure.drawComplete();
  }

  /** The current view as an RGB ImageJ image of its own (not shown). */
  public ImagePlus capture() {
    return toImagePlus(figure.capture());
  }

  /** The current view rendered offscreen at a given size, as an RGB ImageJ image. */
  public ImagePlus capture(int width, int height) {
    return toImagePlus(figure.capture(width, height));
  }

  private ImagePlus toImagePlus(Frame f) {
    return new ImagePlus(
        "figure " + number() + " frame", new ColorProcessor(f.width(), f.height(), f.rgb()));
  }

  @Override
  public String toString() {
    return "LeverscFigure[" + number() + ", port " + port() + ", " + figure.title() + "]";
  }

  /**
   * What lies under a pixel of the render area (as {@code GET /pick}): {@code voxel}, {@code
   * inside}, {@code time}, {@code values} (normalized) and {@code raw} (the image's own values), or
   * null while no image is shown.
   */
  public Map<String, Object> pick(double x, double y) {
    org.leversc.fiji.figure.PickResult p = figure.pick(x, y);
    if (p == null) {
      return null;
    }
    Map<String, Object> out = new java.util.LinkedHashMap<>();
    out.put("voxel", p.voxel() == null ? null : p.voxel().clone());
    out.put("inside", p.inside());
    out.put("time", p.time());
    out.put("values", p.values() == null ? null : p.values().clone());
    out.put("raw", p.raw() == null ? null : p.raw().clone());
    return out;
  }
}
