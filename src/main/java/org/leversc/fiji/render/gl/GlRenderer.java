package org.leversc.fiji.render.gl;

import com.jogamp.opengl.GL;
import com.jogamp.opengl.GL3;
import com.jogamp.opengl.GLCapabilities;
import com.jogamp.opengl.GLContext;
import com.jogamp.opengl.GLDrawableFactory;
import com.jogamp.opengl.GLException;
import com.jogamp.opengl.GLOffscreenAutoDrawable;
import com.jogamp.opengl.GLProfile;
import org.leversc.fiji.render.Frame;
import org.leversc.fiji.render.FrameControl;
import org.leversc.fiji.render.RenderLimits;
import org.leversc.fiji.render.Renderer;
import org.leversc.fiji.render.Scene;
import org.leversc.fiji.volume.Volume;

/**
 * The GL raycaster rendering offscreen: its own context, a framebuffer object of the requested
 * size, and a read-back into a {@link Frame}. Thread-safe; calls are serialized.
 */
public final class GlRenderer implements Renderer {

  /** Used where the driver does not say how much memory is free. */
  static final long DEFAULT_VOLUME_BYTES = 2L << 30;

  private static final int GPU_MEMORY_INFO_CURRENT_AVAILABLE_VIDMEM_NVX = 0x9049;
  private static final int TEXTURE_FREE_MEMORY_ATI = 0x87FC;

  private final GLOffscreenAutoDrawable drawable;
  private final GLContext context;
  private final String description;
  private final RenderLimits limits;
  private GlRaycaster raycaster;
  private final Framebuffer framebuffer = new Framebuffer();
  private boolean closed;

  /**
   * Creates a GL 3.3 core context offscreen and compiles the shaders.
   *
   * @throws GlUnavailableException where no such OpenGL can be had (e.g. no display)
   * @throws ShaderException where the shaders do not compile
   */
  public GlRenderer() {
    GLProfile profile;
    try {
      profile = GLProfile.get(GLProfile.GL3);
    } catch (GLException | UnsatisfiedLinkError | java.awt.AWTError e) {
      // AWTError: JOGL starts AWT, which throws where DISPLAY names no X server that answers.
      throw new GlUnavailableException("no OpenGL 3.3 core profile: " + e.getMessage(), e);
    }
    GLCapabilities caps = new GLCapabilities(profile);
    caps.setOnscreen(false);
    caps.setFBO(true);
    GLDrawableFactory factory = GLDrawableFactory.getFactory(profile);
    try {
      drawable = factory.createOffscreenAutoDrawable(null, caps, null, 16, 16);
      drawable.display(); // realizes the drawable and its context
    } catch (GLException e) {
      throw new GlUnavailableException("cannot create an offscreen GL context: " + e, e);
    }
    context = drawable.getContext();
    String[] info = new String[1];
    RenderLimits[] lim = new RenderLimits[1];
    try {
      withContext(
          gl -> {
            info[0] = gl.glGetString(GL.GL_RENDERER) + " (" + gl.glGetString(GL.GL_VERSION) + ")";
            lim[0] = queryLimits(gl);
            raycaster = new GlRaycaster(gl);
          });
    } catch (RuntimeException e) {
      drawable.destroy();
      throw e;
    }
    description = "gl: " + info[0];
    limits = lim[0];
  }

  private static RenderLimits queryLimits(GL3 gl) {
    int[] v = new int[2];
    gl.glGetIntegerv(GL3.GL_MAX_3D_TEXTURE_SIZE, v, 0);
    int max3d = v[0];
    gl.glGetIntegerv(GL.GL_MAX_TEXTURE_SIZE, v, 0);
    int max2d = v[0];
    gl.glGetIntegerv(GL.GL_MAX_RENDERBUFFER_SIZE, v, 0);
    int maxRb = v[0];
    gl.glGetIntegerv(GL.GL_MAX_VIEWPORT_DIMS, v, 0);
    int maxView = Math.min(v[0], v[1]);
    long bytes = DEFAULT_VOLUME_BYTES;
    // Free memory in KiB where the driver reports it; keep a quarter for everything else.
    if (gl.isExtensionAvailable("GL_NVX_gpu_memory_info")) {
      gl.glGetIntegerv(GPU_MEMORY_INFO_CURRENT_AVAILABLE_VIDMEM_NVX, v, 0);
      bytes = Math.max(64L << 20, (long) v[0] * 1024 * 3 / 4);
    } else if (gl.isExtensionAvailable("GL_ATI_meminfo")) {
      int[] four = new int[4];
      gl.glGetIntegerv(TEXTURE_FREE_MEMORY_ATI, four, 0);
      bytes = Math.max(64L << 20, (long) four[0] * 1024 * 3 / 4);
    }
    gl.glGetError(); // an unsupported query must not be blamed on the next call
    return new RenderLimits(
        max3d, bytes, Math.min(Math.min(max2d, maxRb), maxView), VolumeTextures.MAX_CHANNELS);
  }

  @Override
  public String description() {
    return description;
  }

  @Override
  public RenderLimits limits() {
    return limits;
  }

  /**
   * Time points on the GPU now, texture sets uploaded so far, and of those the ones a frame had to
   * upload itself (not prefetched) (tests and benchmarks).
   */
  public synchronized int[] residentTimePoints() {
    int[][] out = new int[1][];
    withContext(gl -> out[0] = raycaster.residentTimePoints());
    return out[0];
  }

  /**
   * Frames larger than this many pixels a side are drawn in tiles of it, so that a frame can be
   * stopped between tiles (a tile is about a 512² frame's cost).
   */
  static final int TILE_SIDE = 512;

  private int tileSide = TILE_SIDE;

  /** Tests: the tile side, so that small frames are drawn in several tiles too. */
  synchronized void setTileSide(int side) {
    if (side < 1) {
      throw new IllegalArgumentException("tile side must be positive, got " + side);
    }
    tileSide = side;
  }

  @Override
  public Frame render(Scene scene) {
    return render(scene, FrameControl.NEVER);
  }

  /** Draws frames larger than a tile tile by tile, asking {@code control} between tiles. */
  @Override
  public synchronized Frame render(Scene scene, FrameControl control) {
    int w = scene.width();
    int h = scene.height();
    if (w > limits.maxFrameSize() || h > limits.maxFrameSize()) {
      throw new IllegalArgumentException(
          "frame " + w + "×" + h + " exceeds the GL limit of " + limits.maxFrameSize());
    }
    Volume v = scene.volume();
    int largest = Math.max(v.sizeX(), Math.max(v.sizeY(), v.sizeZ()));
    if (largest > limits.maxTextureSize() || v.bytesPerFrame() > limits.maxVolumeBytes()) {
      throw new IllegalArgumentException(
          "volume "
              + v.sizeX()
              + "×"
              + v.sizeY()
              + "×"
              + v.sizeZ()
              + " exceeds the GL limits;"
              + " load it with these limits so that it is downsampled to fit");
    }
    Frame[] out = new Frame[1];
    withContext(
        gl -> {
          gl.glBindFramebuffer(GL.GL_FRAMEBUFFER, framebuffer.ensure(gl, w, h));
          try {
            boolean all = raycaster.draw(gl, scene, control, tileSide);
            out[0] = GlFrames.read(gl, w, h).withAllBricksDrawn(all);
          } finally {
            gl.glBindFramebuffer(GL.GL_FRAMEBUFFER, 0);
          }
        });
    return out[0];
  }

  /**
   * Uploads the scene's time point now where it fits the time points' budget beside the one drawn
   * last, so that its frame finds it resident; where it does not fit, nothing happens.
   */
  @Override
  public synchronized void prefetch(Scene scene) {
    Volume v = scene.volume();
    int largest = Math.max(v.sizeX(), Math.max(v.sizeY(), v.sizeZ()));
    if (largest > limits.maxTextureSize() || v.bytesPerFrame() > limits.maxVolumeBytes()) {
      return; // its frame will say why it cannot be drawn
    }
    withContext(gl -> raycaster.prefetch(gl, scene));
  }

  /**
   * The bytes of time points kept on the GPU (by default {@link TimePointTextures#DEFAULT_BUDGET});
   * setting it deletes what is resident. For tests and measurements of series that do not fit.
   */
  public synchronized void setTimePointBudget(long bytes) {
    if (bytes < 1) {
      throw new IllegalArgumentException("time point budget must be positive, got " + bytes);
    }
    withContext(gl -> raycaster.setTimePointBudget(gl, bytes));
  }

  /**
   * Bricks on the GPU now, bricks uploaded so far, bricks the last frame uploaded and the atlas's
   * slots (tests and benchmarks). The pool's budgets come with each frame's {@link
   * org.leversc.fiji.render.BrickPlan}.
   */
  public synchronized int[] brickCounts() {
    int[][] out = new int[1][];
    withContext(gl -> out[0] = raycaster.brickCounts());
    return out[0];
  }

  /** Empty-space skipping on (the default) or off; frames are the same either way. */
  public synchronized void setEmptySpaceSkipping(boolean on) {
    withContext(gl -> raycaster.setEmptySpaceSkipping(on));
  }

  /** Tests: skip empty bricks where at most this fraction is occupied (1: always). */
  synchronized void setSkipMaxOccupied(double fraction) {
    withContext(gl -> raycaster.setSkipMaxOccupied(fraction));
  }

  /**
   * For measurements only (the benchmarks' per-sample floor): draw the same rays and steps with one
   * texture fetch a sample and no shading. Off by default; frames drawn with it are not images.
   */
  public synchronized void setFetchOnly(boolean on) {
    withContext(gl -> raycaster.setFetchOnly(on));
  }

  /** Compiles one shader resource in this context, then deletes it: a check for shader files. */
  void compileShader(int type, String resource) {
    withContext(
        gl -> gl.glDeleteShader(ShaderProgram.compile(gl, type, ShaderSource.load(resource))));
  }

  private interface GlWork {
    void run(GL3 gl);
  }

  private synchronized void withContext(GlWork work) {
    if (closed) {
      throw new IllegalStateException("renderer is closed");
    }
    if (context.makeCurrent() == GLContext.CONTEXT_NOT_CURRENT) {
      throw new IllegalStateException("cannot make the GL context current");
    }
    try {
      work.run(context.getGL().getGL3());
    } finally {
      context.release();
    }
  }

  @Override
  public synchronized void close() {
    if (closed) {
      return;
    }
    try {
      withContext(
          gl -> {
            framebuffer.dispose(gl);
            if (raycaster != null) {
              raycaster.dispose(gl);
            }
          });
    } finally {
      closed = true;
      drawable.destroy();
    }
  }
}
