/**
 * OME-Zarr and plain Zarr arrays (v2, and v3 sharded or not) read a box at a time (SPEC §2a):
 * stores (a local directory, an http(s) URL), the array metadata and chunk codecs (Blosc, zlib,
 * gzip, zstd), the OME-NGFF 0.4 {@code multiscales} and {@code omero} metadata, and {@link
 * org.leversc.fiji.volume.zarr.OmeZarrSource}, the {@code MultiResolutionSource} built on them. No
 * GL, no Swing, no figure code here.
 */
package org.leversc.fiji.volume.zarr;
