package org.leversc.fiji.render.gl;

import java.io.IOException;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Deque;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

/**
 * GLSL source assembled from class-path resources: the {@code #version} line is added, {@code
 * #include "file"} lines (relative to the including file) are replaced by that file, and {@code
 * #line} directives give each file its own source-string number, so that compiler messages can be
 * mapped back to file and line by {@link #describeLog(String)}. Optional {@code #define}s after the
 * version line specialize a shader (e.g. to a channel count) at compile time.
 */
public final class ShaderSource {

  /** GLSL 3.30 core: OpenGL 3.3, available on Mesa, macOS and every current driver. */
  public static final String VERSION = "#version 330 core";

  private static final Pattern INCLUDE = Pattern.compile("^\\s*#include\\s+\"([^\"]+)\"\\s*$");
  // Mesa "0:12(5): error", NVIDIA "0(12) : error", AMD/Intel "ERROR: 0:12:".
  private static final Pattern LOG_LOCATION = Pattern.compile("(\\d+)(?::(\\d+)|\\((\\d+)\\))");

  private final String path;
  private final String text;
  private final List<String> files;

  private ShaderSource(String path, String text, List<String> files) {
    this.path = path;
    this.text = text;
    this.files = files;
  }

  /**
   * Loads a shader and its includes from the class path.
   *
   * @param resourcePath e.g. {@code shaders/raycast/raycast.frag}
   * @throws ShaderException naming the file (and the including line) that cannot be read
   */
  public static ShaderSource load(String resourcePath) {
    return load(resourcePath, Map.of());
  }

  /**
   * Loads a shader with {@code #define name value} lines put in after the version line.
   *
   * @param defines macro names (GLSL identifiers) and their values
   * @throws ShaderException naming the file that cannot be read, or a malformed macro name
   */
  public static ShaderSource load(String resourcePath, Map<String, String> defines) {
    List<String> files = new ArrayList<>();
    StringBuilder out = new StringBuilder(VERSION).append('\n');
    for (Map.Entry<String, String> d : new TreeMap<>(defines).entrySet()) {
      if (!d.getKey().matches("[A-Za-z_][A-Za-z0-9_]*") || d.getValue().contains("\n")) {
        throw new ShaderException(
            resourcePath + ": malformed #define " + d.getKey() + " " + d.getValue());
      }
      out.append("#define ").append(d.getKey()).append(' ').append(d.getValue()).append('\n');
    }
    append(resourcePath, out, files, new ArrayDeque<>(), null);
    return new ShaderSource(resourcePath, out.toString(), files);
  }

  private static void append(
      String file, StringBuilder out, List<String> files, Deque<String> stack, String from) {
    if (stack.contains(file)) {
      throw new ShaderException(from + ": #include cycle through " + file);
    }
    String body = read(file, from);
    int index = files.size();
    files.add(file);
    stack.push(file);
    out.append("#line 1 ").append(index).append('\n');
    String[] lines = body.split("\r?\n", -1);
    for (int i = 0; i < lines.length; i++) {
      Matcher m = INCLUDE.matcher(lines[i]);
      if (m.matches()) {
        append(resolve(file, m.group(1)), out, files, stack, file + ":" + (i + 1));
        out.append("#line ").append(i + 2).append(' ').append(index).append('\n');
      } else if (lines[i].trim().startsWith("#version")) {
        throw new ShaderException(
            file + ":" + (i + 1) + ": leave out #version, the loader adds " + VERSION);
      } else {
        out.append(lines[i]).append('\n');
      }
    }
    stack.pop();
  }

  private static String resolve(String file, String include) {
    int slash = file.lastIndexOf('/');
    String dir = slash < 0 ? "" : file.substring(0, slash + 1);
    Deque<String> parts = new ArrayDeque<>();
    for (String p : (dir + include).split("/")) {
      if (p.equals("..")) {
        if (!parts.isEmpty()) {
          parts.removeLast();
        }
      } else if (!p.isEmpty() && !p.equals(".")) {
        parts.addLast(p);
      }
    }
    return String.join("/", parts);
  }

  private static String read(String file, String from) {
    try (InputStream in = ShaderSource.class.getClassLoader().getResourceAsStream(file)) {
      if (in == null) {
        throw new ShaderException(
            (from != null ? from + ": " : "") + "shader file not found: " + file);
      }
      return new String(in.readAllBytes(), StandardCharsets.UTF_8);
    } catch (IOException e) {
      throw new ShaderException("cannot read shader file " + file + ": " + e.getMessage());
    }
  }

  /** The resource the shader was loaded from. */
  public String path() {
    return path;
  }

  /** The complete source as handed to the GL. */
  public String text() {
    return text;
  }

  /** The files in source-string order: index 0 is the main file. */
  public List<String> files() {
    return List.copyOf(files);
  }

  /**
   * A GL info log with each "string:line" location rewritten as "file:line", so that a message
   * points at the resource to edit.
   */
  public String describeLog(String log) {
    StringBuilder sb = new StringBuilder();
    for (String line : log.split("\r?\n")) {
      if (line.isBlank()) {
        continue;
      }
      Matcher m = LOG_LOCATION.matcher(line);
      if (m.find()) {
        int index = Integer.parseInt(m.group(1));
        String lineNo = m.group(2) != null ? m.group(2) : m.group(3);
        if (index < files.size()) {
          line =
              line.substring(0, m.start())
                  + files.get(index)
                  + ":"
                  + lineNo
                  + line.substring(m.end());
        }
      }
      sb.append(line).append('\n');
    }
    return sb.toString().trim();
  }
}
