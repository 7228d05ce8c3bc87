/**
 * OME-Zarr and plain Zarr arrays (v2, and v3 sharded or not) read a box at a time (SPEC §2a):
 * stores (a local directory, an http(s) URL), the array metadata ({@code ZarrArrayMetadata}, v2 and
 * v3 in one record), chunk codecs (Blosc, zlib, gzip, zstd; v3 codec lists and shards), the
 * OME-NGFF {@code multiscales}, {@code omero} and {@code labels} metadata ({@code OmeNgff} parses
 * it into an {@code OmeNgffImage}), and {@link org.leversc.fiji.volume.zarr.OmeZarrSource}, the
 * {@code MultiResolutionSource} built on them. No GL, no Swing, no figure code here.
 */
package org.leversc.fiji.volume.zarr;
