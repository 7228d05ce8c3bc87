package org.leversc.fiji.launcher;

import groovy.lang.Binding;
import groovy.lang.GroovyShell;
import ij.IJ;
import ij.ImagePlus;
import ij.Menus;
import ij.WindowManager;
import java.io.Reader;
import java.lang.invoke.MethodType;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.Hashtable;
import java.util.List;
import java.util.Map;
import org.leversc.fiji.figure.Renderers;
import org.leversc.fiji.plugin.DefaultLeverscService;
import org.leversc.fiji.plugin.LeverscMacroFunctions;
import org.leversc.fiji.plugin.LeverscService;
import org.leversc.fiji.plugin.LeverscViewerPlugin;
import org.leversc.fiji.volume.ImagePlusExport;
import org.leversc.fiji.volume.SampleSpheroid;
import org.scijava.Context;
import org.scijava.convert.ConvertService;
import org.scijava.module.ModuleItem;
import org.scijava.script.ScriptInfo;
import org.scijava.script.ScriptService;
import org.scijava.service.Service;

/**
 * Runs a Fiji macro ({@code .ijm}) or a Groovy script ({@code .groovy}) outside Fiji, with Plugins
 * › Leversc Viewer available and the built-in sample as the current image: how the example scripts
 * run in CI. Groovy scripts get their {@code #@ Type name} parameters as in Fiji (parsed by
 * SciJava's {@link ScriptInfo}): services from the SciJava context, {@code ImagePlus} the current
 * image, and values of other types ({@code String}, {@code File}, numbers, …) converted from {@code
 * name=value} arguments or the parameter's declared default.
 *
 * <p>Usage: {@code ScriptRunner [--no-sample] [--windows] SCRIPT [name=value ...]}
 */
public final class ScriptRunner {

  private ScriptRunner() {}

  public static void main(String[] args) throws Exception {
    System.setProperty("org.slf4j.simpleLogger.defaultLogLevel", "warn");
    boolean sample = true;
    boolean windows = false;
    Path script = null;
    Map<String, String> values = new HashMap<>();
    List<String> rest = new ArrayList<>();
    for (String a : args) {
      if (a.equals("--no-sample")) {
        sample = false;
      } else if (a.equals("--windows")) {
        windows = true;
      } else if (script == null) {
        script = Path.of(a);
      } else {
        rest.add(a);
        int eq = a.indexOf('=');
        if (eq > 0) {
          values.put(a.substring(0, eq), a.substring(eq + 1));
        }
      }
    }
    if (script == null) {
      System.err.println("usage: ScriptRunner [--no-sample] [--windows] SCRIPT [name=value ...]");
      System.exit(2);
    }
    // Figures render offscreen (no windows) unless asked; ImageJ 1 still needs a display to
    // build its command table for macros.
    if (!windows) {
      System.setProperty(DefaultLeverscService.HEADLESS_PROPERTY, "true");
    }
    if (!Renderers.displayAvailable()) {
      System.setProperty("java.awt.headless", "true");
    }
    Context context = new Context();
    LeverscViewerPlugin.setContext(context);
    installCommand();
    ImagePlus current = null;
    if (sample) {
      current = ImagePlusExport.toImagePlus(new SampleSpheroid(), "Sample spheroid");
      WindowManager.setTempCurrentImage(current);
    }
    if (!windows) {
      UnseenDialogs.watch(); // nobody can answer a dialog here: say what it said and stop
    }
    int status;
    try {
      String name = script.getFileName().toString();
      if (name.endsWith(".ijm")) {
        status = runMacro(script, String.join(" ", rest));
      } else if (name.endsWith(".groovy")) {
        runGroovy(script, context, current, values);
        status = 0;
      } else {
        System.err.println("scripts are .ijm (macro) or .groovy, not " + name);
        status = 2;
      }
    } catch (Exception | LinkageError e) {
      // Exiting here, not from main: AWT's threads would keep a display's JVM alive.
      System.err.println(script.getFileName() + " failed: " + e);
      e.printStackTrace();
      status = 1;
    } finally {
      context.service(LeverscService.class).closeAll();
    }
    context.dispose();
    System.exit(status);
  }

  /**
   * Runs a macro file with its argument: 1 where the macro failed or was aborted, else 0. The
   * viewer's errors are printed; ImageJ's own error dialog, which nobody could close on a private
   * display, is printed and ends the process by {@link UnseenDialogs} (unless windows are asked
   * for).
   */
  static int runMacro(Path file, String argument) throws java.io.IOException {
    String code = Files.readString(file, StandardCharsets.UTF_8);
    ij.macro.Interpreter interp = new ij.macro.Interpreter();
    String result = interp.run(code, argument);
    String error = LeverscMacroFunctions.takeLastError();
    if (error == null && interp.getErrorMessage() != null) {
      error = file.getFileName() + ": macro error: " + interp.getErrorMessage();
    }
    if (error != null) {
      System.err.println(error);
    }
    return "[aborted]".equals(result) || error != null ? 1 : 0;
  }

  /**
   * Puts Plugins › Leversc Viewer (and Leversc Open OME-Zarr…, Leversc Cache Settings…, Leversc
   * Open Settings…) into ImageJ 1: into its menu where ImageJ runs, else into its command table
   * (what macros use), as Fiji's menu would.
   */
  static void installCommand() throws Exception {
    String plugin = LeverscViewerPlugin.class.getName();
    Map<String, String> entries = new java.util.LinkedHashMap<>();
    entries.put("Leversc Viewer", plugin);
    entries.put("Leversc Open OME-Zarr...", plugin + "(\"" + LeverscViewerPlugin.OPEN + "\")");
    entries.put("Leversc Cache Settings...", plugin + "(\"" + LeverscViewerPlugin.CACHE + "\")");
    entries.put(
        "Leversc Open Settings...", plugin + "(\"" + LeverscViewerPlugin.OPEN_SETTINGS + "\")");
    if (IJ.getInstance() != null) {
      for (Map.Entry<String, String> e : entries.entrySet()) {
        Menus.installPlugin(e.getValue(), Menus.PLUGINS_MENU, e.getKey(), "", IJ.getInstance());
      }
      return;
    }
    if (Menus.getCommands() == null) {
      if (java.awt.GraphicsEnvironment.isHeadless()) {
        // ImageJ 1 builds its command table together with AWT menus.
        throw new IllegalStateException(
            "macros need an X display for ImageJ 1's menus: run under xvfb-run -a");
      }
      // ImageJ 1 builds its command table on first use; build it now to add ours.
      var init = IJ.class.getDeclaredMethod("init");
      init.setAccessible(true);
      init.invoke(null);
    }
    @SuppressWarnings("unchecked")
    Hashtable<String, String> commands = Menus.getCommands();
    commands.putAll(entries);
  }

  /**
   * Runs a Groovy script with its {@code #@} parameters read by SciJava's own parser ({@link
   * ScriptInfo}, as Fiji reads them) and filled in as Fiji fills them: services and the context
   * from {@code context}, {@code ImagePlus} the current image, anything else converted from its
   * {@code name=value} argument (or its declared default).
   */
  static void runGroovy(Path script, Context context, ImagePlus current, Map<String, String> values)
      throws Exception {
    // Fiji's legacy layer makes "ImagePlus" a known type name; outside Fiji we do.
    context.service(ScriptService.class).addAlias(ImagePlus.class);
    ScriptInfo info;
    try (Reader in = Files.newBufferedReader(script, StandardCharsets.UTF_8)) {
      info = new ScriptInfo(context, script.toString(), in);
      info.inputs(); // parses the parameters
    }
    Binding binding = new Binding();
    for (ModuleItem<?> item : info.inputs()) {
      binding.setVariable(item.getName(), parameter(item, context, current, values));
    }
    // The script without its parameter lines (blank where they were, so line numbers hold).
    new GroovyShell(binding).evaluate(info.getProcessedScript(), script.getFileName().toString());
  }

  private static Object parameter(
      ModuleItem<?> item, Context context, ImagePlus current, Map<String, String> values) {
    Class<?> type = item.getType();
    String name = item.getName();
    String declared = "#@ " + type.getSimpleName() + " " + name;
    if (Service.class.isAssignableFrom(type)) {
      return context.service(type.asSubclass(Service.class));
    }
    if (type == Context.class) {
      return context;
    }
    if (type == ImagePlus.class) {
      if (current == null) {
        throw new IllegalArgumentException(declared + ": no current image");
      }
      return current;
    }
    String v = values.get(name);
    if (v == null) {
      Object d = item.getDefaultValue();
      // A primitive without value= reads as its zero: ask for it rather than run with 0.
      boolean given =
          d != null && !(type.isPrimitive() && (d.equals(0) || d.equals(0.0) || d.equals(false)));
      if (given) {
        return d;
      }
      throw new IllegalArgumentException(declared + ": pass it as " + name + "=value");
    }
    requireNumberWhereOneIsDeclared(declared, type, v);
    Object converted = context.service(ConvertService.class).convert(v, type);
    if (converted == null) {
      throw new IllegalArgumentException(declared + ": \"" + v + "\" is not a " + type.getName());
    }
    return converted;
  }

  /** Conversion reads "wide" as 0; a number parameter takes a number, an integer an integer. */
  private static void requireNumberWhereOneIsDeclared(String declared, Class<?> type, String v) {
    Class<?> boxed = type.isPrimitive() ? MethodType.methodType(type).wrap().returnType() : type;
    if (!Number.class.isAssignableFrom(boxed)) {
      return;
    }
    boolean integral =
        boxed == Integer.class
            || boxed == Long.class
            || boxed == Short.class
            || boxed == Byte.class;
    try {
      if (integral) {
        Long.parseLong(v.trim());
      } else {
        Double.parseDouble(v.trim());
      }
    } catch (NumberFormatException e) {
      throw new IllegalArgumentException(
          declared + ": \"" + v + "\" is not " + (integral ? "an integer" : "a number"));
    }
  }
}
