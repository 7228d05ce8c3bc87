package org.leversc.fiji.volume.zarr;

import java.net.InetAddress;
import java.net.UnknownHostException;

/** Looks a host name up: the addresses a connection to it may go to. */
@FunctionalInterface
public interface HostResolver {

  /** The system's resolver ({@link InetAddress#getAllByName}). */
  HostResolver SYSTEM = InetAddress::getAllByName;

  /**
   * The addresses of a host (a name or an address literal).
   *
   * @throws UnknownHostException where it has none
   */
  InetAddress[] resolve(String host) throws UnknownHostException;
}
