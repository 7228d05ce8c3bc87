package org.leversc.fiji.figure;

import org.leversc.fiji.render.Frame;

/**
 * A captured frame and whether it is complete: false only for a multiresolution image whose bricks
 * did not all arrive within the capture's wait (SPEC §2a), so that a caller can say so ({@code
 * X-Leversc-Complete: false}).
 */
public record Capture(Frame frame, boolean complete) {}
