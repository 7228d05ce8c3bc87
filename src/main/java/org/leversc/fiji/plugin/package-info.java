/**
 * The Fiji entry points: the {@code Plugins › Leversc Viewer} command, the {@link
 * org.leversc.fiji.plugin.LeverscService} that owns the figures (shared by commands, scripts and
 * the HTTP API), and the ImageJ 1 plugin the standalone launcher puts in its menu.
 */
package org.leversc.fiji.plugin;
