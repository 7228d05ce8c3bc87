package org.leversc.fiji.render.gl;

import com.jogamp.opengl.GL;
import com.jogamp.opengl.GL3;
import com.jogamp.opengl.GLAutoDrawable;
import com.jogamp.opengl.GLCapabilities;
import com.jogamp.opengl.GLEventListener;
import com.jogamp.opengl.GLException;
import com.jogamp.opengl.GLProfile;
import com.jogamp.opengl.awt.GLJPanel;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CompletableFuture;
import org.leversc.fiji.render.Frame;
import org.leversc.fiji.render.Scene;

/**
 * A Swing component that raycasts a {@link Scene} at its own size. The scene's frame size is
 * ignored; the panel's surface size is used. Its GL resources live and die with the component's
 * context (created when shown, released when removed).
 */
public final class GlVolumePanel extends GLJPanel {

  private static final long serialVersionUID = 1L;

  private final transient List<CompletableFuture<Frame>> captures = new ArrayList<>();
  private transient volatile Scene scene;
  private transient volatile RuntimeException lastError;
  private transient GlRaycaster raycaster;
  private final transient Framebuffer reduced = new Framebuffer();
  private transient volatile double resolutionScale = 1;

  /**
   * @throws GlUnavailableException where no OpenGL 3.3 core profile can be had
   */
  public GlVolumePanel() {
    super(capabilities());
    addGLEventListener(new Painter());
  }

  private static GLCapabilities capabilities() {
    try {
      return new GLCapabilities(GLProfile.get(GLProfile.GL3));
    } catch (GLException | UnsatisfiedLinkError e) {
      throw new GlUnavailableException("no OpenGL 3.3 core profile: " + e.getMessage(), e);
    }
  }

  /** Shows a scene (null: background only) and schedules a repaint. */
  public void setScene(Scene s) {
    scene = s;
    repaint();
  }

  /**
   * Renders at this fraction of the panel's resolution and scales up (e.g. 0.5 while the user
   * drags, so large volumes stay responsive); 1 renders every pixel.
   */
  public void setResolutionScale(double scale) {
    if (!(scale > 0 && scale <= 1)) {
      throw new IllegalArgumentException("resolution scale must be in (0, 1], got " + scale);
    }
    if (scale != resolutionScale) {
      resolutionScale = scale;
      repaint();
    }
  }

  public double resolutionScale() {
    return resolutionScale;
  }

  /** The error of the last paint, or null where it succeeded. */
  public RuntimeException lastError() {
    return lastError;
  }

  /** The next frame painted, as shown (at the panel's surface size). */
  public CompletableFuture<Frame> captureNextFrame() {
    CompletableFuture<Frame> f = new CompletableFuture<>();
    synchronized (captures) {
      captures.add(f);
    }
    repaint();
    return f;
  }

  private List<CompletableFuture<Frame>> takeCaptures() {
    synchronized (captures) {
      List<CompletableFuture<Frame>> out = new ArrayList<>(captures);
      captures.clear();
      return out;
    }
  }

  private final class Painter implements GLEventListener {

    @Override
    public void init(GLAutoDrawable drawable) {
      try {
        raycaster = new GlRaycaster(drawable.getGL().getGL3());
        lastError = null;
      } catch (RuntimeException e) {
        lastError = e;
      }
    }

    @Override
    public void display(GLAutoDrawable drawable) {
      GL3 gl = drawable.getGL().getGL3();
      int w = drawable.getSurfaceWidth();
      int h = drawable.getSurfaceHeight();
      List<CompletableFuture<Frame>> pending = takeCaptures();
      try {
        Scene s = scene;
        if (raycaster == null || s == null || w < 1 || h < 1) {
          gl.glClearColor(0, 0, 0, 1);
          gl.glClear(GL.GL_COLOR_BUFFER_BIT);
          if (lastError != null) {
            throw lastError;
          }
        } else {
          draw(gl, s, w, h);
          lastError = null;
        }
        if (!pending.isEmpty()) {
          Frame f = GlFrames.read(gl, w, h);
          pending.forEach(p -> p.complete(f));
        }
      } catch (RuntimeException e) {
        lastError = e;
        pending.forEach(p -> p.completeExceptionally(e));
      }
    }

    private void draw(GL3 gl, Scene s, int w, int h) {
      double scale = resolutionScale;
      if (scale >= 1) {
        raycaster.draw(gl, s.withSize(w, h));
        return;
      }
      int target = Framebuffer.boundDrawFramebuffer(gl);
      int sw = Math.max(1, (int) Math.round(w * scale));
      int sh = Math.max(1, (int) Math.round(h * scale));
      int fbo = reduced.ensure(gl, sw, sh);
      gl.glBindFramebuffer(GL.GL_FRAMEBUFFER, fbo);
      raycaster.draw(gl, s.withSize(sw, sh));
      gl.glBindFramebuffer(GL3.GL_READ_FRAMEBUFFER, fbo);
      gl.glBindFramebuffer(GL3.GL_DRAW_FRAMEBUFFER, target);
      gl.glBlitFramebuffer(0, 0, sw, sh, 0, 0, w, h, GL.GL_COLOR_BUFFER_BIT, GL.GL_LINEAR);
      gl.glBindFramebuffer(GL.GL_FRAMEBUFFER, target);
      GlErrors.check(gl, "scaling the reduced frame up");
    }

    @Override
    public void reshape(GLAutoDrawable drawable, int x, int y, int width, int height) {}

    @Override
    public void dispose(GLAutoDrawable drawable) {
      GL3 gl = drawable.getGL().getGL3();
      reduced.dispose(gl);
      if (raycaster != null) {
        raycaster.dispose(gl);
        raycaster = null;
      }
    }
  }
}
