package org.leversc.fiji.http;

import java.io.IOException;
import java.net.URI;
import java.net.URISyntaxException;
import java.nio.file.AccessDeniedException;
import java.nio.file.InvalidPathException;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.regex.Pattern;
import org.leversc.fiji.volume.zarr.ZarrAccess;
import org.leversc.fiji.volume.zarr.ZarrLimits;

/**
 * What {@code POST /open} may open (SPEC §2a): local paths inside the roots a figure was started
 * with ({@code --open-roots}), after resolving links, and http(s) URLs where it was started with
 * {@code --open-urls}. A figure started with neither refuses every request (403). Fiji's own dialog
 * and scripts in Fiji do not go through this.
 *
 * <p>The policy holds for every file and URL the reader touches, not only the one requested: as a
 * {@link ZarrAccess} ({@link #access()}) it is checked for each metadata file and chunk by its real
 * path, and for each URL and redirect. URLs are allowed by host or prefix ({@code
 * --open-urls=HOST[:PORT]|URL-PREFIX[,…]}); a bare {@code --open-urls} allows public hosts only
 * (not loopback, private or link-local addresses, which must be listed); link-local, multicast and
 * wildcard addresses are never fetched.
 *
 * @param roots directories whose contents may be opened (absolute); empty: no paths
 * @param urls whether http and https URLs may be opened
 * @param urlPrefixes where {@code urls}, the hosts ({@code "example.org"}, {@code
 *     "127.0.0.1:8000"}) and URL prefixes ({@code "https://example.org/data/"}) allowed; empty: any
 *     public host
 * @param urlOpenBytes the most body bytes one open of a URL may fetch, all its requests together
 *     (metadata, the coarsest level, the first look's sample, and the whole level a background
 *     preview is filled from, counted uncompressed at open; {@code --open-url-bytes}); the reads
 *     while the image is viewed are bounded per request only
 */
public record OpenPolicy(
    List<Path> roots, boolean urls, List<String> urlPrefixes, long urlOpenBytes) {

  /**
   * What one open of a URL may fetch unless told otherwise: 2 GiB (the system property {@code
   * leversc.openUrlBytes} changes it, e.g. for Fiji, whose settings have no field for it; a value
   * that is not a positive number of bytes is ignored).
   */
  public static final long DEFAULT_URL_OPEN_BYTES = defaultUrlOpenBytes();

  private static long defaultUrlOpenBytes() {
    long v = Long.getLong("leversc.openUrlBytes", 2L << 30);
    return v >= 1 ? v : 2L << 30;
  }

  /** Nothing may be opened by path or URL. */
  public static final OpenPolicy NONE = new OpenPolicy(List.of(), false);

  /** Paths under {@code roots}, and (where {@code urls}) http(s) URLs of any public host. */
  public OpenPolicy(List<Path> roots, boolean urls) {
    this(roots, urls, List.of());
  }

  /** As the full constructor, with {@link #DEFAULT_URL_OPEN_BYTES}. */
  public OpenPolicy(List<Path> roots, boolean urls, List<String> urlPrefixes) {
    this(roots, urls, urlPrefixes, DEFAULT_URL_OPEN_BYTES);
  }

  /** A scheme as URLs begin (two letters at least, so that C:\ stays a path). */
  private static final Pattern SCHEME = Pattern.compile("^[A-Za-z][A-Za-z0-9+.-]+:");

  public OpenPolicy {
    List<Path> abs = new ArrayList<>();
    for (Path r : roots) {
      abs.add(r.toAbsolutePath().normalize());
    }
    roots = List.copyOf(abs);
    List<String> prefixes = new ArrayList<>();
    for (String p : urlPrefixes) {
      prefixes.add(UrlRule.parse(p).toString());
    }
    urlPrefixes = List.copyOf(prefixes);
    if (!urls && !urlPrefixes.isEmpty()) {
      throw new IllegalArgumentException("URL prefixes given where no URLs may be opened");
    }
    if (urlOpenBytes < 1) {
      throw new IllegalArgumentException(
          "--open-url-bytes: the budget of one URL open must be ≥ 1 byte, got " + urlOpenBytes);
    }
  }

  /**
   * The entries of {@code --open-urls=HOST[:PORT]|URL-PREFIX[,…]}.
   *
   * @throws IllegalArgumentException naming an entry that is neither
   */
  public static List<String> parseUrlPrefixes(String commaSeparated) {
    List<String> out = new ArrayList<>();
    for (String part : commaSeparated.split(",", -1)) {
      String p = part.trim();
      if (p.isEmpty()) {
        throw new IllegalArgumentException(
            "--open-urls: an empty entry in \"" + commaSeparated + "\"");
      }
      try {
        out.add(UrlRule.parse(p).toString());
      } catch (IllegalArgumentException e) {
        throw new IllegalArgumentException("--open-urls: " + e.getMessage());
      }
    }
    return out;
  }

  /** This policy as the reader checks every file and URL it touches, with the default limits. */
  public ZarrAccess access() {
    return access(ZarrLimits.DEFAULT);
  }

  /**
   * This policy as the reader checks every file and URL it touches, with the given limits. URLs are
   * matched against the hosts and prefixes; the addresses a host resolves to are checked when a
   * connection is made, and the connection goes only to the addresses checked (a name that answers
   * differently the next time cannot lead it elsewhere).
   */
  public ZarrAccess access(ZarrLimits limits) {
    // Where a list is given, only what is listed passes the URL check, and listed hosts may be
    // loopback or private; a bare --open-urls allows public addresses only.
    boolean publicOnly = urlPrefixes.isEmpty();
    return ZarrAccess.of(
        limits,
        this::insideRealRoots,
        url -> ruleRefusal(url) == null,
        address -> UrlRule.addressRefusal(address, publicOnly));
  }

  /**
   * The roots of {@code --open-roots=DIR[,DIR…]}: each an existing directory.
   *
   * @throws IllegalArgumentException naming a root that is empty or not a directory
   */
  public static List<Path> parseRoots(String commaSeparated) {
    List<Path> out = new ArrayList<>();
    for (String part : commaSeparated.split(",", -1)) {
      String p = part.trim();
      if (p.isEmpty()) {
        throw new IllegalArgumentException(
            "--open-roots: an empty directory name in \"" + commaSeparated + "\"");
      }
      Path dir;
      try {
        dir = Path.of(p);
      } catch (InvalidPathException e) {
        throw new IllegalArgumentException("--open-roots: not a path: " + p);
      }
      if (!java.nio.file.Files.isDirectory(dir)) {
        throw new IllegalArgumentException("--open-roots: not a directory: " + p);
      }
      out.add(dir);
    }
    return out;
  }

  /** Whether anything at all may be opened. */
  public boolean allowsAny() {
    return urls || !roots.isEmpty();
  }

  /**
   * Checks a requested path or URL.
   *
   * @return what to open: the URL as given, or the path with every link resolved (so the files read
   *     are the ones checked)
   * @throws HttpError 403 where the policy refuses it, 404 where a path inside a root does not
   *     exist, 400 where it is neither an absolute path nor an http(s) URL
   */
  public String check(String requested) {
    if (requested.isEmpty()) {
      throw HttpError.badRequest("path is empty: send a directory or an http(s) URL");
    }
    if (SCHEME.matcher(requested).find()) {
      return checkUrl(requested);
    }
    if (roots.isEmpty()) {
      throw new HttpError(
          403,
          "this viewer opens no paths: start it with --open-roots=DIR[,DIR…] to allow the"
              + " directories under those (in Fiji: Plugins › Leversc Open Settings…)");
    }
    Path p;
    try {
      p = Path.of(requested);
    } catch (InvalidPathException e) {
      throw HttpError.badRequest("not a path: " + e.getMessage());
    }
    if (!p.isAbsolute()) {
      throw HttpError.badRequest(
          "path must be absolute (the viewer's working directory is not the client's): "
              + requested);
    }
    Path real;
    try {
      real = p.toRealPath();
    } catch (NoSuchFileException e) {
      // Say "not found" only inside a root, so the answer tells nothing about other places.
      if (insideLexically(p.normalize())) {
        throw new HttpError(404, "no such file or directory: " + requested);
      }
      throw outside(requested);
    } catch (IOException e) {
      // Outside the roots every failure reads as "outside", so the answer tells nothing about
      // what is there ("Not a directory", "Permission denied", a loop).
      if (!insideLexically(p.normalize())) {
        throw outside(requested);
      }
      if (e instanceof AccessDeniedException) {
        throw new HttpError(403, "the viewer may not read " + requested);
      }
      throw HttpError.badRequest("cannot resolve " + requested + ": " + e.getMessage());
    }
    if (insideRealRoots(real)) {
      return real.toString();
    }
    throw outside(requested);
  }

  private boolean insideRealRoots(Path real) {
    for (Path root : realRoots()) {
      if (real.startsWith(root)) {
        return true;
      }
    }
    return false;
  }

  private HttpError outside(String requested) {
    return new HttpError(
        403,
        requested + " is outside the directories this viewer may open (links resolved): " + roots);
  }

  private String checkUrl(String requested) {
    URI u;
    try {
      u = new URI(requested);
    } catch (URISyntaxException e) {
      throw HttpError.badRequest("not a URL: " + e.getMessage());
    }
    String scheme = u.getScheme().toLowerCase(Locale.ROOT);
    if (!scheme.equals("http") && !scheme.equals("https")) {
      throw HttpError.badRequest(
          "only http and https URLs can be opened (or an absolute local path), not "
              + scheme
              + ":");
    }
    if (u.getHost() == null) {
      throw HttpError.badRequest("the URL names no host: " + requested);
    }
    if (!urls) {
      throw new HttpError(
          403,
          "this viewer opens no URLs: start it with --open-urls to allow http(s) sources (in"
              + " Fiji: Plugins › Leversc Open Settings…)");
    }
    String refusal = urlRefusal(u);
    if (refusal != null) {
      throw new HttpError(403, requested + " " + refusal);
    }
    return requested;
  }

  /**
   * Why a URL may not be fetched, or null where it may: its rules, then the addresses its host
   * resolves to now (the early answer of a request; connections check again what they connect to).
   */
  private String urlRefusal(URI u) {
    String refusal = ruleRefusal(u);
    if (refusal != null) {
      return refusal;
    }
    return UrlRule.addressRefusal(UrlRule.Target.of(u).host(), urlPrefixes.isEmpty());
  }

  /** Why a URL is not one the hosts and prefixes allow, or null where it is. */
  private String ruleRefusal(URI u) {
    if (!urls) {
      return "is not allowed: this viewer opens no URLs";
    }
    UrlRule.Target t = UrlRule.Target.of(u);
    if (t == null) {
      return "is not an http(s) URL this viewer may open";
    }
    for (String p : urlPrefixes) {
      if (UrlRule.parse(p).matches(t)) {
        return null;
      }
    }
    if (!urlPrefixes.isEmpty()) {
      return "is not under the hosts and prefixes this viewer may open (--open-urls): "
          + urlPrefixes;
    }
    return null;
  }

  /** The roots as they are on disk now (a root removed since is skipped). */
  private List<Path> realRoots() {
    List<Path> out = new ArrayList<>();
    for (Path r : roots) {
      try {
        out.add(r.toRealPath());
      } catch (IOException e) {
        // gone: nothing under it can be opened
      }
    }
    return out;
  }

  private boolean insideLexically(Path p) {
    for (Path r : roots) {
      if (p.startsWith(r)) {
        return true;
      }
    }
    for (Path r : realRoots()) {
      if (p.startsWith(r)) {
        return true;
      }
    }
    return false;
  }
}
