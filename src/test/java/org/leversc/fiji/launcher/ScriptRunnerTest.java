package org.leversc.fiji.launcher;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import ij.ImagePlus;
import ij.process.ByteProcessor;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Map;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.scijava.Context;

/** Groovy scripts outside Fiji get their {@code #@} parameters as Fiji would give them. */
class ScriptRunnerTest {

  @TempDir Path dir;
  private final Context context = new Context();

  @AfterEach
  void close() {
    context.dispose();
  }

  @Test
  void parametersComeFromTheContextTheCurrentImageAndTheArguments() throws Exception {
    Path out = dir.resolve("out.txt");
    Path script = dir.resolve("params.groovy");
    Files.writeString(
        script,
        String.join(
            "\n",
            "#@ LeverscService lsc",
            "#@ Context ctx",
            "#@ ImagePlus imp",
            "#@ File output",
            "#@ int fps",
            "#@ (label=\"Scale\") double scale",
            "#@ String(value=\"fallback\") name",
            "output.text = [lsc.getClass().simpleName, ctx != null, imp.title, fps + 1,"
                + " scale * 2, name, new Throwable().stackTrace.find {"
                + " it.fileName == 'params.groovy' }.lineNumber].join(' ')",
            ""));
    ImagePlus imp = new ImagePlus("current", new ByteProcessor(4, 3));
    ScriptRunner.runGroovy(
        script, context, imp, Map.of("output", out.toString(), "fps", "24", "scale", "1.25"));
    // Line 8: the parameter lines kept their places, so errors name the script's own lines.
    assertEquals(
        "DefaultLeverscService true current 25 2.5 fallback 8", Files.readString(out).trim());
  }

  @Test
  void aMissingOrUnconvertibleValueIsRefusedNamingTheParameter() throws Exception {
    Path script = dir.resolve("missing.groovy");
    Files.writeString(script, "#@ int width\nprintln width\n");
    var missing =
        assertThrows(
            IllegalArgumentException.class,
            () -> ScriptRunner.runGroovy(script, context, null, Map.of()));
    assertTrue(
        missing.getMessage().contains("#@ int width: pass it as width=value"),
        missing.getMessage());
    var bad =
        assertThrows(
            IllegalArgumentException.class,
            () -> ScriptRunner.runGroovy(script, context, null, Map.of("width", "wide")));
    assertTrue(bad.getMessage().contains("width"), bad.getMessage());
  }
}
