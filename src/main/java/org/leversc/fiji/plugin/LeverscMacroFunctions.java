package org.leversc.fiji.plugin;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.JsonNodeFactory;
import com.fasterxml.jackson.databind.node.ObjectNode;
import ij.ImagePlus;
import ij.ImageStack;
import ij.WindowManager;
import ij.macro.ExtensionDescriptor;
import ij.macro.Functions;
import ij.macro.Interpreter;
import ij.macro.MacroExtension;
import java.io.IOException;
import org.leversc.fiji.params.ParamsJson;

/**
 * Fiji macro functions, available as {@code Ext.leverscXxx(...)} once {@code run("Leversc Viewer")}
 * has run in a macro. They act on the figure that command opened (or the one chosen with {@code
 * Ext.leverscFigure(n)}). Parameter kinds are "viewParams", "renderParams" and "uiParams"; values
 * are JSON.
 *
 * <pre>
 * Ext.leverscSet("viewParams", "{\"zoom\": 0.4, \"clipMode\": 1}");
 * Ext.leverscSetValue("viewParams", "zoom", "0.4");
 * Ext.leverscSetValue("viewParams", "renderMode", "mip"); // maximum intensity projection
 * Ext.leverscSetChannel(2, "alpha", "0.3");          // channels from 1, as in ImageJ
 * zoom = parseFloat(Ext.leverscGetValue("viewParams", "zoom"));
 * Ext.leverscRotate(0, 1, 0, 10);                    // 10° about the screen's y axis
 * Ext.leverscOpen("/data/embryo.ome.zarr");         // an OME-Zarr in place of the image
 * Ext.leverscAddFrame("movie", 0, 0);                // append the view to a stack
 * run("AVI... ", "compression=JPEG frame=10 save=[movie.avi]");
 * </pre>
 */
public final class LeverscMacroFunctions implements MacroExtension {

  private static volatile String lastError;

  private final LeverscService service;
  private int figure;

  LeverscMacroFunctions(LeverscService service, int figure) {
    this.service = service;
    this.figure = figure;
  }

  /**
   * The error that stopped the last macro in one of these functions, cleared by reading it (a macro
   * stopped this way reports no error of its own to its caller).
   */
  public static String takeLastError() {
    String e = lastError;
    lastError = null;
    return e;
  }

  /** Registers the functions with the running macro, if one is running. */
  static void registerIfInMacro(LeverscService service, int figure) {
    if (Interpreter.getInstance() != null) {
      Functions.registerExtensions(new LeverscMacroFunctions(service, figure));
    }
  }

  @Override
  public ExtensionDescriptor[] getExtensionFunctions() {
    int s = ARG_STRING;
    int n = ARG_NUMBER;
    return new ExtensionDescriptor[] {
      ExtensionDescriptor.newDescriptor("leverscFigure", this, n),
      ExtensionDescriptor.newDescriptor("leverscGet", this, s),
      ExtensionDescriptor.newDescriptor("leverscGetValue", this, s, s),
      ExtensionDescriptor.newDescriptor("leverscSet", this, s, s),
      ExtensionDescriptor.newDescriptor("leverscSetValue", this, s, s, s),
      ExtensionDescriptor.newDescriptor("leverscSetChannel", this, n, s, s),
      ExtensionDescriptor.newDescriptor("leverscRotate", this, n, n, n, n),
      ExtensionDescriptor.newDescriptor("leverscWaitForDraw", this),
      ExtensionDescriptor.newDescriptor("leverscCapture", this, n, n),
      ExtensionDescriptor.newDescriptor("leverscAddFrame", this, s, n, n),
      ExtensionDescriptor.newDescriptor("leverscSaveParams", this, s),
      ExtensionDescriptor.newDescriptor("leverscLoadParams", this, s),
      ExtensionDescriptor.newDescriptor("leverscClose", this),
      ExtensionDescriptor.newDescriptor("leverscPick", this, n, n),
      ExtensionDescriptor.newDescriptor("leverscRenderKeyframes", this, s, s, n, n),
      ExtensionDescriptor.newDescriptor("leverscOpen", this, s),
    };
  }

  @Override
  public String handleExtension(String name, Object[] args) {
    try {
      return handle(name, args);
    } catch (RuntimeException | IOException e) {
      // Stop the macro with the reason, as a built-in function's error would.
      String msg = "Ext." + name + ": " + e.getMessage();
      lastError = msg;
      ij.IJ.log(msg);
      Interpreter interp = Interpreter.getInstance();
      if (interp != null) {
        interp.abortMacro(); // no dialog: scripts may run where nobody can close one
      }
      return null;
    }
  }

  private String handle(String name, Object[] a) throws IOException {
    switch (name) {
      case "leverscFigure" -> {
        int n = num(a[0]);
        if (service.figure(n) == null) {
          throw new IllegalArgumentException("no figure " + n);
        }
        figure = n;
        return null;
      }
      case "leverscGet" -> {
        return params(str(a[0])).toString();
      }
      case "leverscGetValue" -> {
        JsonNode v = params(str(a[0])).get(str(a[1]));
        if (v == null) {
          throw new IllegalArgumentException(str(a[0]) + " has no field " + str(a[1]));
        }
        return v.isTextual() ? v.asText() : v.toString();
      }
      case "leverscSet" -> {
        set(str(a[0]), ParamsJson.parse(str(a[1])));
        return null;
      }
      case "leverscSetValue" -> {
        ObjectNode o = ParamsJson.object();
        o.set(str(a[1]), value(str(a[2])));
        set(str(a[0]), o);
        return null;
      }
      case "leverscSetChannel" -> {
        int channel = num(a[0]);
        int count = current().figure().state().channels();
        if (channel < 1 || channel > count) {
          // One numbering per language: macros count channels from 1, as ImageJ does.
          throw new IllegalArgumentException(
              "channel " + channel + ": macros number channels 1…" + count + " (as ImageJ)");
        }
        var list = JsonNodeFactory.instance.arrayNode();
        for (int c = 1; c < channel; c++) {
          list.addObject();
        }
        list.addObject().set(str(a[1]), value(str(a[2])));
        set("renderParams", list);
        return null;
      }
      case "leverscRotate" -> {
        current().rotate(dbl(a[0]), dbl(a[1]), dbl(a[2]), dbl(a[3]));
        return null;
      }
      case "leverscWaitForDraw" -> {
        current().figure().capture(); // returns once the current state is drawn
        return null;
      }
      case "leverscCapture" -> {
        ImagePlus frame = capture(num(a[0]), num(a[1]));
        frame.setTitle("Leversc frame");
        frame.show();
        return null;
      }
      case "leverscAddFrame" -> {
        addFrame(str(a[0]), capture(num(a[1]), num(a[2])));
        return null;
      }
      case "leverscSaveParams" -> {
        current().saveParams(str(a[0]));
        return null;
      }
      case "leverscLoadParams" -> {
        current().loadParams(str(a[0]));
        return null;
      }
      case "leverscPick" -> {
        // JSON: voxel (0-based), inside, time (0-based), values (normalized) and raw.
        return ParamsJson.tree(current().pick(dbl(a[0]), dbl(a[1]))).toString();
      }
      case "leverscRenderKeyframes" -> {
        return renderKeyframes(str(a[0]), str(a[1]), num(a[2]), num(a[3]));
      }
      case "leverscOpen" -> {
        // A multiresolution image (directory or URL) in place of this figure's image.
        service.open(str(a[0]), current().number());
        return null;
      }
      case "leverscClose" -> {
        service.close(figure);
        return null;
      }
      default -> throw new IllegalArgumentException("unknown function " + name);
    }
  }

  /**
   * Renders a keyframe movie saved by the window's Movie panel: to an AVI file where {@code out}
   * ends in .avi, else into a stack of that title (shown); size 0×0 is the view's.
   */
  private String renderKeyframes(String json, String out, int w, int h) throws IOException {
    org.leversc.fiji.figure.Figure f = current().figure();
    org.leversc.fiji.params.Movie movie =
        org.leversc.fiji.params.Movie.fromJson(
            ParamsJson.parse(java.nio.file.Path.of(json)), f.state());
    boolean avi = out.toLowerCase(java.util.Locale.ROOT).endsWith(".avi");
    int width = w > 0 && h > 0 ? w : f.viewWidth();
    int height = w > 0 && h > 0 ? h : f.viewHeight();
    var sink =
        new ImageJMovies()
            .open(avi ? java.nio.file.Path.of(out) : null, width, height, movie.fps(), out);
    org.leversc.fiji.ui.MovieRecorder.record(f, movie, width, height, sink, k -> {}, () -> false);
    return Integer.toString(movie.frames());
  }

  private LeverscFigure current() {
    LeverscFigure f = service.figure(figure);
    if (f == null) {
      throw new IllegalStateException("figure " + figure + " is closed");
    }
    return f;
  }

  private JsonNode params(String kind) {
    return ParamsJson.read(current().figure().state(), kind);
  }

  private void set(String kind, JsonNode value) {
    current().figure().model().update(s -> ParamsJson.merge(s, kind, value));
  }

  /** A macro value as JSON: numbers, true/false, [lists] and {objects} as such, else text. */
  private static JsonNode value(String text) {
    try {
      return ParamsJson.parse(text);
    } catch (IllegalArgumentException e) {
      return JsonNodeFactory.instance.textNode(text);
    }
  }

  private ImagePlus capture(int w, int h) {
    return w > 0 && h > 0 ? current().capture(w, h) : current().capture();
  }

  /** Appends a frame to the stack image of that title, creating (and showing) it first. */
  private static void addFrame(String title, ImagePlus frame) {
    ImagePlus stack = WindowManager.getImage(title);
    if (stack == null) {
      ImageStack s = new ImageStack(frame.getWidth(), frame.getHeight());
      s.addSlice(frame.getProcessor());
      stack = new ImagePlus(title, s);
      stack.show();
      return;
    }
    if (stack.getWidth() != frame.getWidth() || stack.getHeight() != frame.getHeight()) {
      throw new IllegalArgumentException(
          "frame is "
              + frame.getWidth()
              + "×"
              + frame.getHeight()
              + ", the stack \""
              + title
              + "\" is "
              + stack.getWidth()
              + "×"
              + stack.getHeight());
    }
    stack.getStack().addSlice(frame.getProcessor());
    stack.setStack(stack.getStack());
  }

  private static String str(Object o) {
    return (String) o;
  }

  private static int num(Object o) {
    return (int) Math.round((Double) o);
  }

  private static double dbl(Object o) {
    return (Double) o;
  }
}
