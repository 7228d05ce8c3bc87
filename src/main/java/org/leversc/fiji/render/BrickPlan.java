package org.leversc.fiji.render;

import org.leversc.fiji.volume.multires.BrickGrid;
import org.leversc.fiji.volume.multires.BrickView;

/**
 * Everything one frame of a multiresolution image needs to know about its bricks, planned once (by
 * the figure's brick planner) and read by both renderers: the bricks drawn ({@link BrickView}), the
 * page table both renderers look samples up in ({@link BrickPages}, built once per plan), and the
 * GPU budgets: the bytes the renderer's brick pool may hold, and the bytes of bricks it may upload
 * for this one frame (what does not fit is drawn from the in-core volume, the frame says so, and
 * the next frame goes on).
 *
 * <p>Bricks are counted in bytes with the one formula, {@link BrickGrid#brickBytes}: the
 * selection's cap, the GPU pool's slots and its per-frame upload count all use it.
 */
public final class BrickPlan {

  /** GPU pool budget where none is set: 1 GiB (SPEC §2a's default). */
  public static final long DEFAULT_GPU_BYTES =
      org.leversc.fiji.volume.multires.CacheBudgets.DEFAULT_GPU_BYTES;

  /** Bytes of bricks one frame uploads at most, by default. */
  public static final long DEFAULT_UPLOAD_BYTES =
      org.leversc.fiji.volume.multires.CacheBudgets.DEFAULT_UPLOAD_BYTES;

  private final BrickView view;
  private final long gpuBytes;
  private final long uploadBytes;
  private BrickPages pages; // built on first use, once
  private int pagesTime = -1;
  private volatile int deferred;

  /**
   * @param view the bricks drawn (whether the frame still waits for bricks is its {@link
   *     BrickView#complete()})
   * @param gpuBytes bytes of bricks the GPU pool may hold, > 0
   * @param uploadBytes bytes of bricks a frame may upload, > 0 (at least one brick is always let
   *     through, so every frame makes progress)
   */
  public BrickPlan(BrickView view, long gpuBytes, long uploadBytes) {
    if (gpuBytes < 1 || uploadBytes < 1) {
      throw new IllegalArgumentException(
          "brick budgets must be positive, got gpu " + gpuBytes + ", upload " + uploadBytes);
    }
    this.view = java.util.Objects.requireNonNull(view, "view");
    this.gpuBytes = gpuBytes;
    this.uploadBytes = uploadBytes;
  }

  /** A plan of a view under the default budgets (tests and benchmarks). */
  public static BrickPlan of(BrickView view) {
    return new BrickPlan(view, DEFAULT_GPU_BYTES, DEFAULT_UPLOAD_BYTES);
  }

  /**
   * Bytes one brick of this many channels takes on the GPU: {@link BrickGrid#PADDED}³ × 16 bits.
   */
  public static long brickBytes(int channels) {
    return (long) BrickGrid.PADDED * BrickGrid.PADDED * BrickGrid.PADDED * channels * 2;
  }

  /** How many bricks of this many channels a byte budget holds (at least 1). */
  public static long bricksWithin(long bytes, int channels) {
    return Math.max(1, bytes / brickBytes(channels));
  }

  public BrickView view() {
    return view;
  }

  /** Whether every brick the frame needs, at its chosen level, is drawn (or failed for good). */
  public boolean complete() {
    return view.complete();
  }

  public long gpuBytes() {
    return gpuBytes;
  }

  public long uploadBytes() {
    return uploadBytes;
  }

  /** This plan with other GPU budgets (tests, benchmarks). */
  public BrickPlan withBudgets(long gpu, long upload) {
    return new BrickPlan(view, gpu, upload);
  }

  /**
   * Bricks the renderer that drew this plan left for the next frame because its upload budget was
   * spent (0 until drawn, and for the CPU reference): where this is positive, drawing again makes
   * progress, and the figure does so at once.
   */
  public int deferred() {
    return deferred;
  }

  /** Set by the renderer that draws this plan (see {@link #deferred()}). */
  public void setDeferred(int bricks) {
    deferred = bricks;
  }

  /**
   * The page table of the view for time point {@code time}, built on the first call and shared by
   * every renderer that draws this plan.
   *
   * @throws IllegalArgumentException as {@link BrickPages#BrickPages} does
   */
  public synchronized BrickPages pages(int time) {
    if (pages == null || pagesTime != time) {
      pages = new BrickPages(view, time);
      pagesTime = time;
    }
    return pages;
  }
}
