package org.leversc.fiji.launcher;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.leversc.fiji.http.OpenPolicy;
import org.leversc.fiji.volume.multires.CacheBudgets;

/**
 * The launchers' options for multiresolution images (SPEC §2a): {@code --open-roots=DIR[,DIR…]} and
 * {@code --open-urls[=HOST|URL-PREFIX[,…]]} (what {@code POST /open} may open: bare, any public
 * host; with a list, only those hosts and prefixes, loopback and private ones included), {@code
 * --open-url-bytes=SIZE} (the most one open of a URL may fetch, all its requests together; 2 GiB by
 * default), {@code --gpu-cache=SIZE} and {@code --ram-cache=SIZE} (the caches' budgets, e.g. {@code
 * 256m}, {@code 2g}).
 */
final class OpenFlags {

  /** The usage text of these options. */
  static final String USAGE =
      "[--open-roots=DIR[,DIR…]] [--open-urls[=HOST|URL-PREFIX[,…]]] [--open-url-bytes=SIZE]"
          + " [--gpu-cache=SIZE] [--ram-cache=SIZE]";

  private final List<Path> roots = new ArrayList<>();
  private boolean urls;
  private final List<String> urlPrefixes = new ArrayList<>();
  private long urlOpenBytes = OpenPolicy.DEFAULT_URL_OPEN_BYTES;
  private long gpuBytes;
  private long ramBytes;

  /**
   * Takes one command-line argument if it is one of these options.
   *
   * @return whether it was
   * @throws IllegalArgumentException naming the option where its value is bad
   */
  boolean accept(String arg) {
    String[] kv = arg.split("=", 2);
    String v = kv.length > 1 ? kv[1] : null;
    switch (kv[0]) {
      case "--open-roots" -> roots.addAll(OpenPolicy.parseRoots(required(kv[0], v)));
      case "--open-urls" -> {
        if (v != null) {
          urlPrefixes.addAll(OpenPolicy.parseUrlPrefixes(required(kv[0], v)));
        }
        urls = true;
      }
      case "--open-url-bytes" -> urlOpenBytes = size(kv[0], v);
      case "--gpu-cache" -> gpuBytes = size(kv[0], v);
      case "--ram-cache" -> ramBytes = size(kv[0], v);
      default -> {
        return false;
      }
    }
    return true;
  }

  private static String required(String flag, String v) {
    if (v == null || v.isEmpty()) {
      throw new IllegalArgumentException(flag + " needs a value: " + flag + "=…");
    }
    return v;
  }

  private static long size(String flag, String v) {
    try {
      return CacheBudgets.parseBytes(required(flag, v));
    } catch (IllegalArgumentException e) {
      throw new IllegalArgumentException(flag + ": " + e.getMessage());
    }
  }

  /** What {@code POST /open} may open. */
  OpenPolicy policy() {
    return new OpenPolicy(roots, urls, urlPrefixes, urlOpenBytes);
  }

  /** The budgets given, the defaults for those not given. */
  CacheBudgets budgets() {
    return budgetsOver(CacheBudgets.defaults());
  }

  /** The budgets given, {@code base}'s for those not given. */
  CacheBudgets budgetsOver(CacheBudgets base) {
    CacheBudgets b = base;
    if (gpuBytes > 0) {
      b = b.withGpuBytes(gpuBytes);
    }
    if (ramBytes > 0) {
      b = b.withRamBytes(ramBytes);
    }
    return b;
  }
}
