/** Standalone entry points, runnable without Fiji. */
package org.leversc.fiji.launcher;
