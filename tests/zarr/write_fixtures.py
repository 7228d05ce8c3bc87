"""Writes small OME-Zarr pyramids with zarr-python 2.x, one per codec, for the Java reader's tests.

Usage: python tests/zarr/write_fixtures.py OUTDIR

Every voxel holds value(kind, level, t, c, z, y, x) below (ZarrPythonFixturesTest computes the
same formula), except where a fixture leaves a chunk unwritten: there the fill value is expected.
OUTDIR/manifest.json lists each fixture: its directory, dtype, axes, level shapes, fill value
and the z (in level coordinates) from which level 0..n were left unwritten (null: all written).
"""

import json
import os
import sys

import numcodecs
import numpy as np
import zarr


def value(kind, level, t, c, z, y, x):
    """The voxel formula, in int64 before the cast (Java: ZarrPythonFixturesTest.expected)."""
    v = x * 7 + y * 131 + z * 1031 + c * 5003 + t * 17 + level * 9973
    if kind == "u1":
        return (v % 251).astype(np.uint8)
    if kind == "i1":
        return ((v % 251) - 125).astype(np.int8)
    if kind == "u2":
        return (v % 65521).astype(np.uint16)
    if kind == "i2":
        return ((v % 65521) - 32760).astype(np.int16)
    if kind == "f4":
        return ((v % 65521) * 0.25 - 1000.5).astype(np.float32)
    raise ValueError(kind)


FIXTURES = [
    # name, dtype (numpy string), axes, level-0 shape, chunks, compressor, separator, unwritten z
    ("blosc-lz4-shuffle", "<u2", "tczyx", (2, 2, 21, 35, 37), (1, 1, 8, 16, 16),
     numcodecs.Blosc(cname="lz4", clevel=5, shuffle=numcodecs.Blosc.SHUFFLE), ".", None),
    ("blosc-lz4hc-noshuffle", "|u1", "czyx", (2, 17, 33, 30), (1, 8, 16, 16),
     numcodecs.Blosc(cname="lz4hc", clevel=9, shuffle=numcodecs.Blosc.NOSHUFFLE), ".", None),
    ("blosc-zstd-bitshuffle", "<u2", "zyx", (19, 40, 23), (8, 16, 16),
     numcodecs.Blosc(cname="zstd", clevel=3, shuffle=numcodecs.Blosc.BITSHUFFLE), "/", None),
    ("blosc-zlib-shuffle", "<i2", "czyx", (1, 12, 20, 20), (1, 8, 16, 16),
     numcodecs.Blosc(cname="zlib", clevel=4, shuffle=numcodecs.Blosc.SHUFFLE), ".", None),
    ("blosc-blosclz-shuffle", "<f4", "zyx", (10, 33, 31), (8, 16, 16),
     numcodecs.Blosc(cname="blosclz", clevel=5, shuffle=numcodecs.Blosc.SHUFFLE), ".", None),
    # Chunks over 64 KiB: several blocks, the last a leftover (not split; for bit shuffle, its
    # element count not a multiple of 8).
    ("blosc-lz4-bitshuffle-blocks", "<f4", "zyx", (37, 41, 43), (37, 41, 43),
     numcodecs.Blosc(cname="lz4", clevel=5, shuffle=numcodecs.Blosc.BITSHUFFLE, blocksize=3000),
     ".", None),
    ("blosc-lz4-shuffle-blocks", "<u2", "zyx", (40, 40, 40), (40, 40, 40),
     numcodecs.Blosc(cname="lz4", clevel=5, shuffle=numcodecs.Blosc.SHUFFLE, blocksize=3000),
     ".", None),
    ("blosc-zstd-shuffle-blocks", "<i2", "zyx", (30, 50, 47), (30, 50, 47),
     numcodecs.Blosc(cname="zstd", clevel=3, shuffle=numcodecs.Blosc.SHUFFLE), ".", None),
    ("blosc-memcpy", "<u2", "zyx", (9, 18, 17), (8, 16, 16),
     numcodecs.Blosc(cname="lz4", clevel=0, shuffle=numcodecs.Blosc.SHUFFLE), ".", None),
    ("zlib-bigendian", ">u2", "czyx", (2, 11, 19, 21), (1, 8, 16, 16),
     numcodecs.Zlib(level=6), ".", None),
    ("gzip", "<i2", "zyx", (9, 17, 20), (8, 16, 16), numcodecs.GZip(level=5), "/", None),
    ("zstd", "<f4", "tczyx", (2, 1, 9, 17, 18), (1, 1, 8, 16, 16), numcodecs.Zstd(level=3), ".",
     None),
    ("zstd-bigendian-float", ">f4", "zyx", (9, 20, 17), (8, 16, 16), numcodecs.Zstd(level=1), ".",
     None),
    ("none-missing-chunks", "<u2", "zyx", (20, 20, 20), (8, 16, 16), None, ".", 16),
    ("int8-none", "|i1", "yx", (40, 37), (16, 16), None, ".", None),
]

LEVELS = 2


def level_shape(axes, shape, level):
    return tuple(
        s if a in "tc" else max(1, -(-s // (2 ** level))) for a, s in zip(axes, shape))


def write_array(group, path, dtype, axes, shape, chunks, compressor, sep, kind, level, zfrom,
                fill):
    arr = group.create_dataset(
        path, shape=shape, chunks=chunks, dtype=dtype, compressor=compressor,
        dimension_separator=sep, fill_value=fill, overwrite=True)
    grids = np.meshgrid(*[np.arange(s, dtype=np.int64) for s in shape], indexing="ij")
    coords = {a: g for a, g in zip(axes, grids)}
    zero = np.zeros(shape, dtype=np.int64)
    data = value(kind, level, coords.get("t", zero), coords.get("c", zero),
                 coords.get("z", zero), coords["y"], coords["x"]).astype(dtype)
    if zfrom is None:
        arr[...] = data
    else:
        zi = axes.index("z")
        index = [slice(None)] * len(shape)
        index[zi] = slice(0, zfrom)
        arr[tuple(index)] = data[tuple(index)]
    return arr


def main(out):
    os.makedirs(out, exist_ok=True)
    manifest = []
    for name, dtype, axes, shape, chunks, compressor, sep, unwritten in FIXTURES:
        kind = np.dtype(dtype).str[1:]
        fill = 7 if unwritten is not None else 0
        root = zarr.open_group(os.path.join(out, name), mode="w")
        levels = []
        datasets = []
        for level in range(LEVELS):
            lshape = level_shape(axes, shape, level)
            zfrom = None
            if unwritten is not None:
                zfrom = unwritten // (2 ** level)
                if zfrom >= lshape[axes.index("z")]:
                    zfrom = None
            write_array(root, str(level), dtype, axes, lshape, chunks, compressor, sep, kind,
                        level, zfrom, fill)
            scale = [1.0 if a in "tc" else (0.5 if a == "x" else 1.0) * (2 ** level)
                     if a != "z" else 2.0 * (2 ** level) for a in axes]
            datasets.append({"path": str(level), "coordinateTransformations": [
                {"type": "scale", "scale": scale}]})
            levels.append({"shape": list(lshape), "unwrittenFromZ": zfrom, "scale": scale})
        types = {"t": "time", "c": "channel", "z": "space", "y": "space", "x": "space"}
        root.attrs["multiscales"] = [{
            "version": "0.4",
            "name": name,
            "axes": [dict({"name": a, "type": types[a]},
                          **({"unit": "micrometer"} if a in "zyx" else {})) for a in axes],
            "datasets": datasets,
        }]
        channels = shape[axes.index("c")] if "c" in axes else 1
        root.attrs["omero"] = {"channels": [
            {"label": f"ch{c}", "color": ["FF0000", "00FF00", "0000FF"][c % 3],
             "window": {"min": 0, "max": 1000 + c, "start": 10 + c, "end": 500 + c}}
            for c in range(channels)]}
        manifest.append({"name": name, "dtype": dtype, "kind": kind, "axes": axes,
                         "fill": fill, "levels": levels})
    # A plain array, no OME metadata: one level.
    plain = zarr.open_array(os.path.join(out, "plain-array"), mode="w", shape=(5, 20, 18),
                            chunks=(4, 8, 8), dtype="<u2",
                            compressor=numcodecs.Blosc(cname="lz4", shuffle=1))
    grids = np.meshgrid(*[np.arange(s, dtype=np.int64) for s in plain.shape], indexing="ij")
    zero = np.zeros(plain.shape, dtype=np.int64)
    plain[...] = value("u2", 0, zero, zero, grids[0], grids[1], grids[2])
    manifest.append({"name": "plain-array", "dtype": "<u2", "kind": "u2", "axes": "zyx", "fill": 0,
                     "plain": True,
                     "levels": [{"shape": [5, 20, 18], "unwrittenFromZ": None,
                                 "scale": [1.0, 1.0, 1.0]}]})
    with open(os.path.join(out, "manifest.json"), "w") as f:
        json.dump({"zarr": zarr.__version__, "numcodecs": numcodecs.__version__,
                   "fixtures": manifest}, f, indent=1)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: write_fixtures.py OUTDIR")
    main(sys.argv[1])
