package org.leversc.fiji.render.gl;

import com.jogamp.opengl.GL;
import com.jogamp.opengl.GL2ES2;
import com.jogamp.opengl.GL3;
import java.util.HashMap;
import java.util.Map;
import org.leversc.fiji.math.Camera;
import org.leversc.fiji.math.ColorMap;
import org.leversc.fiji.math.Mat3;
import org.leversc.fiji.math.PlaneGrid;
import org.leversc.fiji.math.TransferFunction;
import org.leversc.fiji.math.Vec3;
import org.leversc.fiji.render.FrameControl;
import org.leversc.fiji.render.LabelColors;
import org.leversc.fiji.render.RaySetup;
import org.leversc.fiji.render.RenderCancelledException;
import org.leversc.fiji.render.Scene;
import org.leversc.fiji.render.ShadingForm;
import org.leversc.fiji.volume.BrickMaxima;
import org.leversc.fiji.volume.Volume;

/**
 * The GL resources of one context (shader program, vertex array, volume textures) and the draw call
 * that raycasts a {@link Scene} into the bound framebuffer. Create, use and dispose it with that
 * context current; it touches no other GL state than it sets for its own draw.
 */
public final class GlRaycaster {

  static final String VERTEX = "shaders/raycast/fullscreen.vert";
  static final String FRAGMENT = "shaders/raycast/raycast.frag";

  /** One program per specialization (see {@link #programFor}), compiled on first use. */
  private final Map<ProgramKey, ShaderProgram> programs = new HashMap<>();

  private ShaderProgram program;
  private final int vertexArray;
  private TimePointTextures resident = new TimePointTextures(TimePointTextures.DEFAULT_BUDGET);
  private VolumeTextures textures;
  private BrickMaxima maxima;
  private int occupancyTexture;
  private String occupancyKey;
  private boolean skipEmpty = true;
  private boolean fetchOnly;
  private double occupiedFraction = 1;
  private double skipMaxOccupied = SKIP_MAX_OCCUPIED;
  private final int maxTexture;
  private BrickPool brickPool;
  private final LabelTextures labelTextures = new LabelTextures();
  private int lutTexture;
  private float[] lutTable; // what lutTexture holds

  /**
   * Skipping is used only where at most this fraction of the bricks is occupied. Its brick lookups
   * lengthen the chain of dependent operations from one sample to the next (under llvmpipe a dense
   * frame took 1.7× as long with them), so where little can be skipped they cost more than they
   * save; frames are the same either way.
   */
  static final double SKIP_MAX_OCCUPIED = 0.5;

  /**
   * Compiles the shaders in the current context (the single-channel variant at once, so that a
   * broken shader fails here; the others when first needed).
   *
   * @throws ShaderException where they do not compile or link
   */
  public GlRaycaster(GL3 gl) {
    programFor(
        gl,
        1,
        true,
        false,
        false,
        false,
        false,
        new ShadingForm(ShadingForm.Compositing.ONE_COLOUR, 0, ShadingForm.Transfer.LINEAR));
    int[] vao = new int[1];
    gl.glGenVertexArrays(1, vao, 0);
    vertexArray = vao[0];
    int[] max = new int[1];
    gl.glGetIntegerv(GL3.GL_MAX_3D_TEXTURE_SIZE, max, 0);
    maxTexture = max[0];
    GlErrors.check(gl, "creating the raycaster");
  }

  /**
   * Whether to skip bricks in which every sample is transparent (on by default). The frame is the
   * same either way; only the time differs.
   */
  public void setEmptySpaceSkipping(boolean on) {
    skipEmpty = on;
  }

  /** Tests: skip empty bricks where at most this fraction is occupied (1: always). */
  void setSkipMaxOccupied(double fraction) {
    skipMaxOccupied = fraction;
  }

  /**
   * For measurements only: draw with the cost floor instead (the same rays and steps, one texture
   * fetch a sample and no shading; the frame is not an image of the scene).
   */
  public void setFetchOnly(boolean on) {
    fetchOnly = on;
  }

  /** Replaces the time points' byte budget, deleting what is resident. */
  void setTimePointBudget(GL3 gl, long bytes) {
    resident.clear(gl);
    resident = new TimePointTextures(bytes);
    textures = null;
    maxima = null;
    occupancyKey = null;
  }

  /**
   * Bricks on the GPU now, bricks uploaded so far, bricks the last frame uploaded and the atlas's
   * slots, or zeros before any (tests).
   */
  int[] brickCounts() {
    return brickPool == null ? new int[4] : brickPool.counts();
  }

  /** Uploads the scene's time point ahead of its frame where the budget allows (see prefetch). */
  void prefetch(GL3 gl, Scene scene) {
    resident.prefetch(gl, scene.volume(), scene.view().time());
    GlErrors.check(gl, "uploading a time point ahead");
  }

  /**
   * Draws the scene into the currently bound framebuffer over a viewport of the scene's size at (0,
   * 0).
   *
   * @return false where the scene's bricks did not all fit the brick pool or this frame's upload
   *     budget, so that some were drawn from the in-core volume instead ({@link
   *     org.leversc.fiji.render.Frame#allBricksDrawn})
   */
  public boolean draw(GL3 gl, Scene scene) {
    return draw(gl, scene, FrameControl.NEVER, Integer.MAX_VALUE);
  }

  /**
   * As {@link #draw(GL3, Scene)}, in square tiles of {@code tileSide} pixels where the frame is
   * larger (each tile scissored out of the same full-frame draw, so the pixels are those of one
   * draw), finishing each tile and asking {@code control} before the next.
   *
   * @throws RenderCancelledException where {@code control} stopped the frame
   */
  boolean draw(GL3 gl, Scene scene, FrameControl control, int tileSide) {
    GlErrors.check(gl, "entering the raycaster (an earlier call failed)");
    Volume volume = scene.volume();
    int t = scene.view().time();
    TimePointTextures.Entry e = resident.get(gl, volume, t);
    if (e.textures() != textures) {
      textures = e.textures();
      maxima = e.maxima();
      occupancyKey = null;
    }
    RaySetup s = new RaySetup(scene);
    boolean bricked = scene.plan() != null;
    BrickPool.Frame brickFrame = null;
    if (bricked) {
      if (brickPool == null) {
        brickPool = new BrickPool(maxTexture);
      }
      brickFrame = brickPool.prepare(gl, scene.plan(), t, volume.channels(), volume.frames());
      scene.plan().setDeferred(brickFrame.deferred());
    }
    // The bricked path does not skip empty space yet: the in-core volume's brick maxima do not
    // describe the finer bricks drawn over it.
    // A label channel whose stored 0 is not id 0 has no empty bricks.
    boolean labelsSkippable = true;
    for (int c = 0; c < s.channels; c++) {
      if (s.label(c) && LabelColors.id(volume.channelInfo().get(c), 0) != 0) {
        labelsSkippable = false;
      }
    }
    if (skipEmpty && !bricked && labelsSkippable) {
      updateOccupancy(gl, s);
    }
    boolean skip = skipEmpty && !bricked && labelsSkippable && occupiedFraction <= skipMaxOccupied;
    boolean floor = fetchOnly && !bricked;
    ShadingForm form = floor ? null : ShadingForm.of(s);
    program =
        floor
            ? programFor(gl, s.channels, false, false, false, true, false, null)
            : programFor(gl, s.channels, skip, s.sampleRate != 1, s.mip, false, bricked, form);
    // Whoever owns the context may rely on its bindings (a toolkit's panel keeps its own vertex
    // array bound for presenting the frame), so they are restored afterwards.
    int[] saved = new int[3];
    gl.glGetIntegerv(GL3.GL_VERTEX_ARRAY_BINDING, saved, 0);
    gl.glGetIntegerv(GL2ES2.GL_CURRENT_PROGRAM, saved, 1);
    gl.glGetIntegerv(GL.GL_ACTIVE_TEXTURE, saved, 2);
    int id = program.id();
    gl.glUseProgram(id);
    boolean mapped = form != null && form.mapped();
    setUniforms(gl, s, form != null && form.transfer() == ShadingForm.Transfer.LINEAR, mapped);
    if (mapped) {
      bindColorMaps(gl, s);
    }
    if (form != null && form.labels() > 0) {
      bindLabels(gl, s);
    }
    if (form != null && form.correction() != null) {
      float[] c = java.util.Arrays.copyOf(form.correction(), 16);
      gl.glUniform4fv(u(gl, "uCorrection"), 4, c, 0);
    }
    if (form != null) {
      double[] one = s.color[form.colourChannel()];
      gl.glUniform3f(u(gl, "uOneColour"), (float) one[0], (float) one[1], (float) one[2]);
    }
    for (int k = 0; k < 4; k++) {
      gl.glActiveTexture(GL.GL_TEXTURE0 + k);
      gl.glBindTexture(GL2ES2.GL_TEXTURE_3D, textures.id(Math.min(k, textures.count() - 1)));
      gl.glUniform1i(program.uniform(gl, "uVolume" + k), k);
    }
    gl.glActiveTexture(GL.GL_TEXTURE0 + OCCUPANCY_UNIT);
    gl.glBindTexture(GL2ES2.GL_TEXTURE_3D, skip ? occupancyTexture : 0);
    gl.glUniform1i(program.uniform(gl, "uOccupancy"), OCCUPANCY_UNIT);
    gl.glUniform3f(program.uniform(gl, "uVoxels"), volume.sizeX(), volume.sizeY(), volume.sizeZ());
    if (bricked) {
      BrickUniforms.set(gl, program, brickPool, brickFrame.pages(), s, ATLAS_UNIT, PAGES_UNIT);
    }
    gl.glViewport(0, 0, scene.width(), scene.height());
    gl.glDisable(GL.GL_DEPTH_TEST);
    gl.glDisable(GL.GL_BLEND);
    gl.glBindVertexArray(vertexArray);
    double stoppedAt = drawTiles(gl, scene.width(), scene.height(), control, tileSide);
    gl.glBindVertexArray(saved[0]);
    for (int k = bricked ? PAGES_UNIT : OCCUPANCY_UNIT; k >= 0; k--) {
      gl.glActiveTexture(GL.GL_TEXTURE0 + k);
      gl.glBindTexture(GL2ES2.GL_TEXTURE_3D, 0);
    }
    if (mapped) {
      gl.glActiveTexture(GL.GL_TEXTURE0 + LUT_UNIT);
      gl.glBindTexture(GL.GL_TEXTURE_2D, 0);
    }
    if (form != null && form.labels() > 0) {
      gl.glActiveTexture(GL.GL_TEXTURE0 + LABELS_UNIT);
      gl.glBindTexture(GL2ES2.GL_TEXTURE_3D, 0);
      gl.glActiveTexture(GL.GL_TEXTURE0 + LABEL_COLORS_UNIT);
      gl.glBindTexture(GL.GL_TEXTURE_2D, 0);
    }
    gl.glActiveTexture(saved[2]);
    gl.glUseProgram(saved[1]);
    GlErrors.check(gl, "drawing the volume");
    if (stoppedAt >= 0) {
      throw new RenderCancelledException(stoppedAt);
    }
    return brickFrame == null || brickFrame.missing() == 0;
  }

  /**
   * Draws the full-screen triangle once, or where the frame is larger than a tile, once per tile
   * with the scissor test limiting it to the tile: every fragment is computed as in one draw (the
   * same gl_FragCoord and uniforms), so the frame is the same. Each tile is finished before {@code
   * control} is asked, so that a stop takes effect within a tile's time.
   *
   * @return the fraction of the frame drawn where {@code control} stopped it, else −1
   */
  private static double drawTiles(GL3 gl, int w, int h, FrameControl control, int side) {
    if (w <= side && h <= side) {
      gl.glDrawArrays(GL.GL_TRIANGLES, 0, 3);
      return -1;
    }
    double pixels = (double) w * h;
    long done = 0;
    gl.glEnable(GL.GL_SCISSOR_TEST);
    try {
      for (int y = 0; y < h; y += side) {
        for (int x = 0; x < w; x += side) {
          if (done > 0 && control.stop(done / pixels)) {
            return done / pixels;
          }
          int tw = Math.min(side, w - x);
          int th = Math.min(side, h - y);
          gl.glScissor(x, y, tw, th);
          gl.glDrawArrays(GL.GL_TRIANGLES, 0, 3);
          gl.glFinish();
          done += (long) tw * th;
        }
      }
    } finally {
      gl.glDisable(GL.GL_SCISSOR_TEST);
    }
    return -1;
  }

  /**
   * The program specialized to a channel count, with or without empty-space skipping and opacity
   * correction for sampleRate ≠ 1, compositing or projecting (MIP), in the shading form of the
   * frame's channels (null: the general one). Settings that hold for a whole frame are compiled in
   * rather than tested per sample: software rasterizers (Mesa llvmpipe) execute both sides of every
   * branch, uniform or not, so each texture fetch written in the loop is paid for.
   */
  private ShaderProgram programFor(
      GL3 gl,
      int channels,
      boolean skip,
      boolean correct,
      boolean mip,
      boolean fetchOnly,
      boolean bricked,
      ShadingForm form) {
    // A projection composites nothing: its programs need no compositing form.
    int compositing = form == null || mip ? 0 : form.compositing().ordinal();
    int transfer = form == null ? 0 : form.transfer().ordinal();
    int correction = form == null || !correct ? 0 : form.correctionDegree();
    boolean mapped = form != null && form.mapped();
    int labels = form == null ? 0 : form.labels();
    ProgramKey key =
        new ProgramKey(
            channels,
            skip,
            correct,
            mip,
            fetchOnly,
            bricked,
            compositing,
            transfer,
            correction,
            mapped,
            labels);
    ShaderProgram p = programs.get(key);
    if (p == null) {
      p =
          ShaderProgram.build(
              gl, ShaderSource.load(VERTEX), ShaderSource.load(FRAGMENT, key.defines()));
      programs.put(key, p);
    }
    return p;
  }

  /**
   * What a raycasting program is specialized to; one program is compiled per distinct key.
   *
   * @param channels the channel count (1…16)
   * @param skip empty-space skipping
   * @param correct opacity correction for sampleRate ≠ 1
   * @param mip maximum intensity projection rather than compositing
   * @param fetchOnly the fetch-only floor (no shading)
   * @param bricked drawing a multiresolution image's bricks
   * @param compositing the {@link ShadingForm} compositing form's ordinal (0 for projections)
   * @param transfer the shading form's transfer ordinal
   * @param correction the degree of the opacity correction's polynomial (0: none)
   * @param mapped whether a channel takes its colour from a colour map
   * @param labels how many channels are label channels (0: none)
   */
  record ProgramKey(
      int channels,
      boolean skip,
      boolean correct,
      boolean mip,
      boolean fetchOnly,
      boolean bricked,
      int compositing,
      int transfer,
      int correction,
      boolean mapped,
      int labels) {

    /** The shader's defines for this key. */
    Map<String, String> defines() {
      Map<String, String> d = new HashMap<>();
      d.put("CHANNELS", Integer.toString(channels));
      d.put("SKIP_EMPTY", skip ? "1" : "0");
      d.put("CORRECT_OPACITY", correct ? "1" : "0");
      d.put("MIP", mip ? "1" : "0");
      d.put("FETCH_ONLY", fetchOnly ? "1" : "0");
      d.put("FORM", Integer.toString(compositing));
      d.put("TRANSFER", Integer.toString(transfer));
      d.put("CORRECTION_DEGREE", Integer.toString(correction));
      // Only where used: the other programs are compiled from the same text as before.
      if (mapped) {
        d.put("COLOR_MAPS", "1");
      }
      if (labels > 0) {
        d.put("LABELS", Integer.toString(labels));
      }
      if (bricked) {
        // Only then: an in-core image's programs are compiled from the same text as before.
        d.put("BRICKED", "1");
      }
      return d;
    }
  }

  /** Texture unit of the occupancy grid (units 0–3 hold the volume). */
  private static final int OCCUPANCY_UNIT = 4;

  /** First of the four texture units of the brick atlas. */
  private static final int ATLAS_UNIT = 5;

  /** Texture unit of the page table. */
  private static final int PAGES_UNIT = 9;

  /** Texture unit of the colour maps (COLOR_MAPS). */
  private static final int LUT_UNIT = 10;

  /** Texture units of the label channels' values and id colours (LABELS). */
  private static final int LABELS_UNIT = 11;

  private static final int LABEL_COLORS_UNIT = 12;

  /**
   * The channels' colour maps as rows of a 256 × 16 float texture (a solid map's row is its colour
   * throughout), read with the linear filter, and their gammas.
   */
  private void bindColorMaps(GL3 gl, RaySetup s) {
    int rows = VolumeTextures.MAX_CHANNELS;
    float[] table = new float[4 * ColorMap.SIZE * rows];
    float[] gamma = new float[rows];
    for (int c = 0; c < s.channels; c++) {
      float[] t = s.lut[c].table();
      for (int k = 0; k < ColorMap.SIZE; k++) {
        for (int j = 0; j < 3; j++) {
          table[4 * (ColorMap.SIZE * c + k) + j] = t == null ? (float) s.color[c][j] : t[3 * k + j];
        }
        table[4 * (ColorMap.SIZE * c + k) + 3] = 1;
      }
      gamma[c] = (float) s.gamma[c];
    }
    lutTexture = GlTextures.orNew(gl, lutTexture);
    gl.glActiveTexture(GL.GL_TEXTURE0 + LUT_UNIT);
    gl.glBindTexture(GL.GL_TEXTURE_2D, lutTexture);
    // The maps change only when a script or the sidebar changes them: previews at 15 a second
    // and time steps reuse the texture as it is.
    if (!java.util.Arrays.equals(table, lutTable)) {
      uploadColorMaps(gl, table, rows);
      lutTable = table;
    }
    gl.glUniform1i(u(gl, "uLut"), LUT_UNIT);
    gl.glUniform1fv(u(gl, "uGamma"), rows, gamma, 0);
    GlErrors.check(gl, "binding the colour maps");
  }

  private static void uploadColorMaps(GL3 gl, float[] table, int rows) {
    gl.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_LINEAR);
    gl.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MAG_FILTER, GL.GL_LINEAR);
    gl.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_WRAP_S, GL.GL_CLAMP_TO_EDGE);
    gl.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_WRAP_T, GL.GL_CLAMP_TO_EDGE);
    gl.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 4);
    gl.glTexImage2D(
        GL.GL_TEXTURE_2D,
        0,
        GL.GL_RGBA32F,
        ColorMap.SIZE,
        rows,
        0,
        GL.GL_RGBA,
        GL.GL_FLOAT,
        java.nio.FloatBuffer.wrap(table));
    GlErrors.check(gl, "uploading the colour maps");
  }

  /** The label channels' textures and uniforms (LABELS). */
  private void bindLabels(GL3 gl, RaySetup s) {
    java.util.List<Integer> slots = LabelTextures.slots(s);
    labelTextures.bind(gl, s, slots, LABELS_UNIT, LABEL_COLORS_UNIT);
    gl.glUniform1i(u(gl, "uLabels"), LABELS_UNIT);
    gl.glUniform1i(u(gl, "uLabelColors"), LABEL_COLORS_UNIT);
    gl.glUniform1i(u(gl, "uLabelRows"), LabelTextures.rows(s));
    float[] alpha = new float[4];
    for (int k = 0; k < slots.size(); k++) {
      alpha[k] = (float) s.alpha[slots.get(k)];
    }
    gl.glUniform4fv(u(gl, "uLabelAlpha"), 1, alpha, 0);
    double[] n = s.labelNormalScale;
    gl.glUniform3f(u(gl, "uNormalScale"), (float) n[0], (float) n[1], (float) n[2]);
    vec3(gl, "uOutlineX", toTexture(s.labelOutlineX, s.halfExtents));
    vec3(gl, "uOutlineY", toTexture(s.labelOutlineY, s.halfExtents));
  }

  /** A world offset as a texture-coordinate offset: w / (2h). */
  private static Vec3 toTexture(Vec3 w, Vec3 h) {
    return new Vec3(w.x() / (2 * h.x()), w.y() / (2 * h.y()), w.z() / (2 * h.z()));
  }

  /** Re-uploads the brick occupancy where the dark levels or opacities changed. */
  private void updateOccupancy(GL3 gl, RaySetup s) {
    String key = java.util.Arrays.toString(s.dark) + java.util.Arrays.toString(s.alpha);
    if (key.equals(occupancyKey)) {
      return;
    }
    // A label channel's brick is occupied where it holds any id but 0 (stored 0).
    double[] dark = s.dark.clone();
    for (int c = 0; c < s.channels; c++) {
      if (s.labels[c] != null) {
        dark[c] = 0;
      }
    }
    byte[] occ = maxima.occupancy(dark, s.alpha);
    occupiedFraction = BrickMaxima.occupiedFraction(occ);
    int[] n = maxima.bricks();
    occupancyTexture = GlTextures.orNew(gl, occupancyTexture);
    gl.glActiveTexture(GL.GL_TEXTURE0 + OCCUPANCY_UNIT);
    gl.glBindTexture(GL2ES2.GL_TEXTURE_3D, occupancyTexture);
    gl.glTexParameteri(GL2ES2.GL_TEXTURE_3D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_NEAREST);
    gl.glTexParameteri(GL2ES2.GL_TEXTURE_3D, GL.GL_TEXTURE_MAG_FILTER, GL.GL_NEAREST);
    gl.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1);
    gl.glTexImage3D(
        GL2ES2.GL_TEXTURE_3D,
        0,
        GL3.GL_R8UI,
        n[0],
        n[1],
        n[2],
        0,
        GL3.GL_RED_INTEGER,
        GL.GL_UNSIGNED_BYTE,
        java.nio.ByteBuffer.wrap(occ));
    gl.glBindTexture(GL2ES2.GL_TEXTURE_3D, 0);
    GlErrors.check(gl, "uploading the brick occupancy");
    occupancyKey = key;
  }

  /**
   * The frame's uniforms; linear: the transfer coefficients of TRANSFER 2 (transfer.glsl); mapped:
   * those of the colour-map path (without the opacity). Label channels get opacity 0 here: they
   * take no part in the intensity formulas.
   */
  private void setUniforms(GL3 gl, RaySetup s, boolean linear, boolean mapped) {
    Camera cam = s.camera;
    gl.glUniform2f(u(gl, "uViewport"), s.scene.width(), s.scene.height());
    gl.glUniform1f(u(gl, "uTanHalfFov"), (float) Camera.TAN_HALF_FOV);
    matrix(gl, "uEyeToWorld", cam.eyeToWorld());
    matrix(gl, "uWorldToEye", cam.rotation());
    vec3(gl, "uTranslation", cam.translation());
    vec3(gl, "uCameraWorld", cam.positionWorld());
    vec3(gl, "uHalfExtents", s.halfExtents);
    gl.glUniform1f(u(gl, "uStep"), (float) s.step);
    gl.glUniform1f(u(gl, "uInvSampleRate"), (float) (1 / s.sampleRate));
    gl.glUniform1f(u(gl, "uSampleRate"), (float) s.sampleRate);
    gl.glUniform1i(u(gl, "uClipMode"), s.clipMode.code());
    gl.glUniform1f(u(gl, "uPlaneDepth"), (float) s.plane.depth());
    Vec3 pc = s.plane.centreEye();
    gl.glUniform2f(u(gl, "uPlaneCentreXY"), (float) pc.x(), (float) pc.y());
    gl.glUniform1i(u(gl, "uGrid"), s.grid ? 1 : 0);
    gl.glUniform1f(u(gl, "uGridSpacing"), (float) PlaneGrid.SPACING);
    gl.glUniform1f(u(gl, "uGridHalfWidth"), (float) s.gridHalfWidth);
    gl.glUniform1f(u(gl, "uGridOpacity"), (float) PlaneGrid.OPACITY);
    double[] g = PlaneGrid.COLOR;
    gl.glUniform3f(u(gl, "uGridColor"), (float) g[0], (float) g[1], (float) g[2]);
    double[] bg = s.background;
    gl.glUniform3f(u(gl, "uBackground"), (float) bg[0], (float) bg[1], (float) bg[2]);
    // The shader tracks the transmittance 1 − A.
    gl.glUniform1f(u(gl, "uTermination"), (float) (1 - RaySetup.TERMINATION_OPACITY));
    float[] colorAlpha = new float[4 * VolumeTextures.MAX_CHANNELS];
    float[] transfer = new float[4 * VolumeTextures.MAX_CHANNELS];
    for (int c = 0; c < s.channels; c++) {
      double alpha = s.intensity(c) ? s.alpha[c] : 0;
      for (int k = 0; k < 3; k++) {
        colorAlpha[4 * c + k] = (float) s.color[c][k];
      }
      colorAlpha[4 * c + 3] = (float) alpha;
      double[] q = TransferFunction.shaderCoefficients(s.dark[c], s.medium[c], s.bright[c]);
      // The quadratic's coefficients times the opacity (transfer.glsl); for the linear form the
      // scale and offset too; the colour-map path takes them as they are.
      double outer = linear ? alpha : 1;
      double inner = mapped ? 1 : alpha;
      transfer[4 * c] = (float) (outer * q[0]);
      transfer[4 * c + 1] = (float) (outer * q[1]);
      transfer[4 * c + 2] = (float) (inner * q[2]);
      transfer[4 * c + 3] = (float) (inner * q[3]);
    }
    gl.glUniform4fv(u(gl, "uColorAlpha"), VolumeTextures.MAX_CHANNELS, colorAlpha, 0);
    gl.glUniform4fv(u(gl, "uTransfer"), VolumeTextures.MAX_CHANNELS, transfer, 0);
  }

  private int u(GL3 gl, String name) {
    return program.uniform(gl, name);
  }

  private void matrix(GL3 gl, String name, Mat3 m) {
    double[] r = m.toRowMajor();
    float[] f = new float[9];
    for (int i = 0; i < 9; i++) {
      f[i] = (float) r[i];
    }
    gl.glUniformMatrix3fv(u(gl, name), 1, true, f, 0);
  }

  private void vec3(GL3 gl, String name, Vec3 v) {
    gl.glUniform3f(u(gl, name), (float) v.x(), (float) v.y(), (float) v.z());
  }

  /** Drops the volume textures and bricks (e.g. when the figure shows another image). */
  public void releaseVolume(GL3 gl) {
    if (brickPool != null) {
      brickPool.dispose(gl);
      brickPool = null;
    }
    resident.clear(gl);
    textures = null;
    if (occupancyTexture != 0) {
      gl.glDeleteTextures(1, new int[] {occupancyTexture}, 0);
      occupancyTexture = 0;
    }
    maxima = null;
    occupancyKey = null;
    labelTextures.dispose(gl);
  }

  /** Time points on the GPU now, and texture sets uploaded so far (tests and benchmarks). */
  int[] residentTimePoints() {
    return new int[] {resident.resident(), resident.uploads(), resident.drawUploads()};
  }

  /** Releases every GL resource; the context must be current. */
  public void dispose(GL3 gl) {
    releaseVolume(gl);
    if (lutTexture != 0) {
      gl.glDeleteTextures(1, new int[] {lutTexture}, 0);
      lutTexture = 0;
      lutTable = null;
    }
    gl.glDeleteVertexArrays(1, new int[] {vertexArray}, 0);
    for (ShaderProgram p : programs.values()) {
      p.dispose(gl);
    }
    programs.clear();
  }
}
