package org.leversc.fiji.plugin;

import java.util.HashSet;
import java.util.Map;
import java.util.Set;
import java.util.TreeMap;
import java.util.function.Consumer;
import java.util.function.Supplier;
import org.leversc.fiji.figure.Figure;
import org.leversc.fiji.figure.MultiResolutionShower;
import org.leversc.fiji.figure.Renderers;
import org.leversc.fiji.http.FigureServer;
import org.leversc.fiji.http.OpenPolicy;
import org.leversc.fiji.http.ServerOptions;
import org.leversc.fiji.render.Renderer;
import org.leversc.fiji.volume.multires.CacheBudgets;

/**
 * The open figures by number, and how new ones get a number: the lowest free one whose port (3000 +
 * number) can be had. Numbers are reserved under a short lock; the renderer (and its GL context)
 * and the server are created outside it.
 */
final class FigureOpener {

  /** Highest figure number tried for a new figure. */
  static final int MAX_FIGURES = 99;

  private final Map<Integer, LeverscFigure> figures = new TreeMap<>();
  private final Set<Integer> opening = new HashSet<>();
  private final Consumer<String> info;
  private final Consumer<String> warn;
  private final Supplier<OpenPolicy> openPolicy;
  private final MultiResolutionShower shower;

  FigureOpener(Consumer<String> info, Consumer<String> warn) {
    this(
        info, warn, () -> OpenPolicy.NONE, MultiResolutionShower.standard(CacheBudgets.defaults()));
  }

  /**
   * @param openPolicy what a new figure's {@code POST /open} may open (read as each figure opens)
   * @param shower how figures show multiresolution sources
   */
  FigureOpener(
      Consumer<String> info,
      Consumer<String> warn,
      Supplier<OpenPolicy> openPolicy,
      MultiResolutionShower shower) {
    this.info = info;
    this.warn = warn;
    this.openPolicy = openPolicy;
    this.shower = shower;
  }

  synchronized LeverscFigure get(int number) {
    return figures.get(number);
  }

  synchronized java.util.List<LeverscFigure> all() {
    return new java.util.ArrayList<>(figures.values());
  }

  synchronized LeverscFigure remove(int number) {
    return figures.remove(number);
  }

  /**
   * Opens an empty figure with its server: figure {@code number}, or (0) the lowest free number.
   *
   * @throws IllegalStateException where that number's port is taken, or no number is free
   */
  LeverscFigure open(int number) {
    Renderer renderer = Renderers.create("auto", warn);
    int first = number > 0 ? number : 1;
    int last = number > 0 ? number : MAX_FIGURES;
    try {
      for (int n = first; n <= last; n++) {
        if (!reserve(n)) {
          if (number > 0) {
            throw new IllegalStateException("figure " + n + " is open or being opened");
          }
          continue;
        }
        LeverscFigure f = null;
        try {
          f = start(n, renderer);
        } finally {
          release(n, f);
        }
        if (f != null) {
          renderer = null; // the figure owns it now
          return f;
        }
        if (number > 0) {
          throw new IllegalStateException("port " + (FigureServer.BASE_PORT + n) + " is taken");
        }
      }
      throw new IllegalStateException(
          "no free figure number (ports 3001…" + (3000 + MAX_FIGURES) + ")");
    } finally {
      if (renderer != null) {
        renderer.close();
      }
    }
  }

  /** A figure and its server on number {@code n}, or null where the port is taken. */
  private LeverscFigure start(int n, Renderer renderer) {
    Figure figure = new Figure(n, "figure " + n, renderer, 800, 600, warn);
    try {
      FigureServer server =
          FigureServer.start(
              figure,
              FigureServer.BASE_PORT + n,
              ServerOptions.fromEnvironment().withOpenPolicy(openPolicy.get()),
              shower);
      info.accept(
          "figure "
              + n
              + " on http://127.0.0.1:"
              + server.port()
              + "/ ("
              + renderer.description()
              + ")");
      return new LeverscFigure(figure, server);
    } catch (IllegalStateException portTaken) {
      return null; // another viewer has this number; the renderer stays with the caller
    }
  }

  private synchronized boolean reserve(int n) {
    return !figures.containsKey(n) && opening.add(n);
  }

  private synchronized void release(int n, LeverscFigure opened) {
    opening.remove(n);
    if (opened != null) {
      figures.put(n, opened);
    }
  }
}
