/**
 * The JOGL raycaster: the project's only GL code. {@link org.leversc.fiji.render.gl.GlRaycaster}
 * owns the GL resources of one context and draws a {@link org.leversc.fiji.render.Scene}; {@link
 * org.leversc.fiji.render.gl.GlRenderer} runs it offscreen into a framebuffer of any size, for
 * captures and for the window alike (which shows the frames it reads back). GLSL lives in {@code
 * src/main/resources/shaders/}, loaded by {@link org.leversc.fiji.render.gl.ShaderSource}.
 */
package org.leversc.fiji.render.gl;
