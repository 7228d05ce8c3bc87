package org.leversc.fiji.render.gl;

import com.jogamp.opengl.GL2ES2;
import com.jogamp.opengl.GL3;
import java.nio.charset.StandardCharsets;
import java.util.HashMap;
import java.util.Map;

/** A linked GLSL program of one context, with its uniform locations cached by name. */
final class ShaderProgram {

  private final int id;
  private final Map<String, Integer> uniforms = new HashMap<>();

  private ShaderProgram(int id) {
    this.id = id;
  }

  /**
   * Compiles and links a vertex and a fragment shader.
   *
   * @throws ShaderException with file, line and GL log where compiling or linking fails
   */
  static ShaderProgram build(GL3 gl, ShaderSource vertex, ShaderSource fragment) {
    int vs = compile(gl, GL2ES2.GL_VERTEX_SHADER, vertex);
    int fs;
    try {
      fs = compile(gl, GL2ES2.GL_FRAGMENT_SHADER, fragment);
    } catch (ShaderException e) {
      gl.glDeleteShader(vs);
      throw e;
    }
    int program = gl.glCreateProgram();
    gl.glAttachShader(program, vs);
    gl.glAttachShader(program, fs);
    gl.glLinkProgram(program);
    gl.glDeleteShader(vs);
    gl.glDeleteShader(fs);
    int[] ok = new int[1];
    gl.glGetProgramiv(program, GL2ES2.GL_LINK_STATUS, ok, 0);
    if (ok[0] == 0) {
      String log = programLog(gl, program);
      gl.glDeleteProgram(program);
      throw new ShaderException(
          "linking "
              + vertex.path()
              + " + "
              + fragment.path()
              + " failed:\n"
              + fragment.describeLog(log));
    }
    return new ShaderProgram(program);
  }

  /**
   * Compiles one shader.
   *
   * @throws ShaderException with file, line and GL log where compiling fails
   */
  static int compile(GL3 gl, int type, ShaderSource source) {
    int shader = gl.glCreateShader(type);
    gl.glShaderSource(shader, 1, new String[] {source.text()}, null, 0);
    gl.glCompileShader(shader);
    int[] ok = new int[1];
    gl.glGetShaderiv(shader, GL2ES2.GL_COMPILE_STATUS, ok, 0);
    if (ok[0] == 0) {
      int[] len = new int[1];
      gl.glGetShaderiv(shader, GL2ES2.GL_INFO_LOG_LENGTH, len, 0);
      byte[] log = new byte[Math.max(1, len[0])];
      gl.glGetShaderInfoLog(shader, log.length, null, 0, log, 0);
      gl.glDeleteShader(shader);
      throw new ShaderException(
          "compiling "
              + source.path()
              + " failed:\n"
              + source.describeLog(new String(log, StandardCharsets.UTF_8).replace("\0", "")));
    }
    return shader;
  }

  private static String programLog(GL3 gl, int program) {
    int[] len = new int[1];
    gl.glGetProgramiv(program, GL2ES2.GL_INFO_LOG_LENGTH, len, 0);
    byte[] log = new byte[Math.max(1, len[0])];
    gl.glGetProgramInfoLog(program, log.length, null, 0, log, 0);
    return new String(log, StandardCharsets.UTF_8).replace("\0", "");
  }

  int id() {
    return id;
  }

  /** Location of a uniform, or −1 where the compiler removed it as unused. */
  int uniform(GL3 gl, String name) {
    return uniforms.computeIfAbsent(name, n -> gl.glGetUniformLocation(id, n));
  }

  void dispose(GL3 gl) {
    gl.glDeleteProgram(id);
  }
}
