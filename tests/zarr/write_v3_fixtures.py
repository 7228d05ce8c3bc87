"""Writes small Zarr v3 / OME-NGFF 0.5 pyramids with zarr-python 3.x for the Java reader's tests.

Usage (zarr-python 3 is not in tests/requirements.txt, which pins 2.x for the v2 fixtures):
    python3 -m venv zarr3-venv && zarr3-venv/bin/pip install zarr==3.1.6
    zarr3-venv/bin/python tests/zarr/write_v3_fixtures.py src/test/resources/zarr-v3

The output is committed (src/test/resources/zarr-v3, a few KB): ZarrV3FixturesTest reads it.
Values follow write_fixtures.value; manifest.json has the same form as write_fixtures'.
"""

import json
import os
import shutil
import sys

import numpy as np
import zarr
from zarr.codecs import (BloscCodec, BytesCodec, Crc32cCodec, GzipCodec, ShardingCodec,
                         ZstdCodec)

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from write_fixtures import value  # noqa: E402

FIXTURES = [
    # name, dtype, axes, level-0 shape, chunks, shards, array options, unwritten z
    ("v3-blosc-lz4-shuffle", "uint16", "czyx", (2, 5, 10, 9), (1, 4, 8, 8), None,
     dict(compressors=[BloscCodec(cname="lz4", clevel=5, shuffle="shuffle")]), None),
    ("v3-blosc-zstd-bitshuffle-crc", "int16", "zyx", (5, 9, 10), (4, 8, 8), None,
     dict(compressors=[BloscCodec(cname="zstd", clevel=3, shuffle="bitshuffle"),
                       Crc32cCodec()]), None),
    ("v3-zstd-float", "float32", "tczyx", (2, 1, 5, 9, 10), (1, 1, 4, 8, 8), None,
     dict(compressors=[ZstdCodec(level=3)]), None),
    ("v3-gzip-bigendian", "uint16", "zyx", (5, 9, 10), (4, 8, 8), None,
     dict(serializer=BytesCodec(endian="big"), compressors=[GzipCodec(level=5)]), None),
    ("v3-v2-keys", "uint8", "zyx", (5, 9, 10), (4, 8, 8), None,
     dict(compressors=[BloscCodec(cname="lz4hc", shuffle="noshuffle")],
          chunk_key_encoding={"name": "v2", "separator": "."}), None),
    ("v3-sharded-blosc", "uint16", "zyx", (10, 20, 19), (4, 8, 8), (8, 16, 16),
     dict(compressors=[BloscCodec(cname="lz4", shuffle="shuffle")]), 6),
    ("v3-sharded-index-start", "float32", "czyx", (2, 5, 10, 9), (1, 2, 4, 4), None,
     dict(serializer=ShardingCodec(chunk_shape=(1, 2, 4, 4),
                                   codecs=[BytesCodec(), ZstdCodec(level=1)],
                                   index_location="start"),
          compressors=None, chunks=(1, 4, 8, 8)), None),
    ("v3-none-missing", "uint16", "zyx", (10, 10, 10), (4, 8, 8), None,
     dict(compressors=None), 8),
]

LEVELS = 2


def main(out):
    if os.path.exists(out):
        shutil.rmtree(out)
    os.makedirs(out)
    manifest = []
    for name, dtype, axes, shape, chunks, shards, options, unwritten in FIXTURES:
        kind = np.dtype(dtype).str[1:]
        fill = 7 if unwritten is not None else 0
        root = zarr.open_group(os.path.join(out, name), mode="w", zarr_format=3)
        datasets, levels = [], []
        for level in range(LEVELS):
            lshape = tuple(s if a in "tc" else max(1, -(-s // (2 ** level)))
                           for a, s in zip(axes, shape))
            opts = dict(options)
            arr_chunks = opts.pop("chunks", chunks)
            arr = root.create_array(str(level), shape=lshape, chunks=arr_chunks, shards=shards,
                                    dtype=dtype, fill_value=fill, **opts)
            grids = np.meshgrid(*[np.arange(s, dtype=np.int64) for s in lshape], indexing="ij")
            coords = dict(zip(axes, grids))
            zero = np.zeros(lshape, dtype=np.int64)
            data = value(kind, level, coords.get("t", zero), coords.get("c", zero),
                         coords.get("z", zero), coords["y"], coords["x"]).astype(dtype)
            zfrom = None
            if unwritten is not None:
                zfrom = unwritten // (2 ** level)
                if zfrom >= lshape[axes.index("z")]:
                    zfrom = None
            if zfrom is None:
                arr[...] = data
            else:
                index = [slice(None)] * len(lshape)
                index[axes.index("z")] = slice(0, zfrom)
                arr[tuple(index)] = data[tuple(index)]
            scale = [1.0 if a in "tc" else (2.0 if a == "z" else 1.0) * 2 ** level for a in axes]
            datasets.append({"path": str(level), "coordinateTransformations": [
                {"type": "scale", "scale": scale}]})
            levels.append({"shape": list(lshape), "unwrittenFromZ": zfrom, "scale": scale})
        types = {"t": "time", "c": "channel", "z": "space", "y": "space", "x": "space"}
        channels = shape[axes.index("c")] if "c" in axes else 1
        root.attrs["ome"] = {
            "version": "0.5",
            "multiscales": [{"name": name, "axes": [{"name": a, "type": types[a]} for a in axes],
                             "datasets": datasets}],
            "omero": {"channels": [
                {"label": f"ch{c}", "color": ["FF0000", "00FF00", "0000FF"][c % 3],
                 "window": {"min": 0, "max": 1000 + c, "start": 10 + c, "end": 500 + c}}
                for c in range(channels)]},
        }
        manifest.append({"name": name, "dtype": dtype, "kind": kind, "axes": axes,
                         "fill": fill, "levels": levels})
    with open(os.path.join(out, "manifest.json"), "w") as f:
        json.dump({"zarr": zarr.__version__, "fixtures": manifest}, f, indent=1)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: write_v3_fixtures.py OUTDIR")
    main(sys.argv[1])
