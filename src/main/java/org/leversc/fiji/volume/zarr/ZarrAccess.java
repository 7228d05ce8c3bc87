package org.leversc.fiji.volume.zarr;

import java.net.InetAddress;
import java.net.URI;
import java.nio.file.Path;
import java.util.function.Function;
import java.util.function.Predicate;

/**
 * What a store may reach and how much it may read: every file it opens is checked by its real path
 * (links resolved) just before it is opened, every URL it fetches (each redirect too) before it is
 * asked for. A refusal is an IOException that says only that the place is not one the reader may
 * read, the same whether or not anything is there.
 */
public interface ZarrAccess {

  /** Any file and any URL, with {@link ZarrLimits#DEFAULT} (Fiji's own dialog and scripts). */
  ZarrAccess ANY = unrestricted(ZarrLimits.DEFAULT);

  /** Any file and any URL, with the given limits. */
  static ZarrAccess unrestricted(ZarrLimits limits) {
    return of(limits, path -> true, url -> true);
  }

  /**
   * An access with the given limits that allows the files and URLs the predicates accept.
   *
   * @param files tested with a file's real path (absolute, every link resolved)
   * @param urls tested with an absolute http or https URL
   */
  static ZarrAccess of(ZarrLimits limits, Predicate<Path> files, Predicate<URI> urls) {
    return of(limits, files, urls, address -> null);
  }

  /**
   * As {@link #of(ZarrLimits, Predicate, Predicate)}, connecting only to the addresses {@code
   * addresses} allows.
   *
   * @param addresses why a connection may not go to an address, or null where it may
   */
  static ZarrAccess of(
      ZarrLimits limits,
      Predicate<Path> files,
      Predicate<URI> urls,
      Function<InetAddress, String> addresses) {
    return new ZarrAccess() {
      @Override
      public String addressRefusal(InetAddress address) {
        return addresses.apply(address);
      }

      @Override
      public ZarrLimits limits() {
        return limits;
      }

      @Override
      public boolean allowsFile(Path realPath) {
        return files.test(realPath);
      }

      @Override
      public boolean allowsUrl(URI url) {
        return urls.test(url);
      }
    };
  }

  /** How much a store may read. */
  ZarrLimits limits();

  /** Whether a file may be read, by its real path (absolute, every link resolved). */
  boolean allowsFile(Path realPath);

  /** Whether a URL may be fetched (an absolute http or https URL). */
  boolean allowsUrl(URI url);

  /**
   * Why a connection may not go to an address, or null where it may. A store resolves a host once
   * per connection, checks every address the answer holds, and connects only to those: a name that
   * answers differently to a second lookup cannot lead the connection anywhere unchecked. Any
   * address by default.
   */
  default String addressRefusal(InetAddress address) {
    return null;
  }

  /**
   * What all the fetches of one open may take together ({@link FetchBudget#NONE} by default: no
   * bound but each request's).
   */
  default FetchBudget budget() {
    return FetchBudget.NONE;
  }

  /** How hosts are looked up ({@link HostResolver#SYSTEM} by default; tests give another). */
  default HostResolver resolver() {
    return HostResolver.SYSTEM;
  }

  /** This access, its stores fetching under {@code budget}. */
  default ZarrAccess withBudget(FetchBudget budget) {
    return new Configured(this, budget, resolver());
  }

  /** This access, its stores looking hosts up with {@code resolver}. */
  default ZarrAccess withResolver(HostResolver resolver) {
    return new Configured(this, budget(), resolver);
  }

  /** An access with another budget or resolver, allowing what {@code base} allows. */
  record Configured(ZarrAccess base, FetchBudget budget, HostResolver resolver)
      implements ZarrAccess {

    @Override
    public ZarrLimits limits() {
      return base.limits();
    }

    @Override
    public boolean allowsFile(Path realPath) {
      return base.allowsFile(realPath);
    }

    @Override
    public boolean allowsUrl(URI url) {
      return base.allowsUrl(url);
    }

    @Override
    public String addressRefusal(InetAddress address) {
      return base.addressRefusal(address);
    }
  }
}
