/**
 * The HTTP API of SPEC §6: one Javalin server per figure on 127.0.0.1:3000+N, wire-compatible with
 * the original LEVERSC clients. Depends on the figure model, never on GL.
 */
package org.leversc.fiji.http;
