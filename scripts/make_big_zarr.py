"""Writes a large, sparse, two-channel uint16 OME-Zarr pyramid for the big-data benchmark.

The image is an analytic scene of scattered round cells (channel 0: nuclei, channel 1: a shell
around each), so every level is computed directly from the formula at its voxel centres and only
the chunks that some cell touches are written; everything else is the fill value 0. Written with
zarr-python 2 and Blosc (lz4, byte shuffle), OME-NGFF 0.4 metadata with `omero` windows.

    python scripts/make_big_zarr.py OUT.ome.zarr [--size X Y Z] [--cells N] [--seed S]

The default size is 4096 x 4096 x 2048 (2 x 2048 x 4096 x 4096 voxels, 128 GiB at level 0).
"""

import argparse
import json
import os
import sys
import time

import numpy as np
import zarr
from numcodecs import Blosc

CHUNK = 64


def levels_for(size):
    """Level shapes (z, y, x), halving until the largest side is at most 64."""
    x, y, z = size
    out = [(z, y, x)]
    while max(out[-1]) > 64:
        z, y, x = out[-1]
        out.append(((z + 1) // 2, (y + 1) // 2, (x + 1) // 2))
    return out


def cells(size, n, seed):
    """Cell centres (level-0 voxels, x y z) and radii."""
    rng = np.random.default_rng(seed)
    x, y, z = size
    centres = rng.uniform([0.05 * x, 0.05 * y, 0.05 * z], [0.95 * x, 0.95 * y, 0.95 * z], (n, 3))
    radii = rng.uniform(0.0075, 0.022, n) * max(size)
    return centres, radii


def render_block(lo, shape, factor, centres, radii):
    """Both channels of a level's block: z, y, x voxel ranges from lo with the level's factor."""
    zz, yy, xx = (
        (np.arange(lo[i], lo[i] + shape[i], dtype=np.float32) + 0.5) * factor - 0.5 for i in range(3)
    )
    out = np.zeros((2,) + tuple(shape), np.float32)
    for (cx, cy, cz), r in zip(centres, radii):
        dz = (zz - cz)[:, None, None]
        dy = (yy - cy)[None, :, None]
        dx = (xx - cx)[None, None, :]
        d = np.sqrt(dx * dx + dy * dy + dz * dz) / r
        out[0] = np.maximum(out[0], 3000 * np.clip(1 - d * d, 0, 1))
        out[1] = np.maximum(out[1], 2000 * np.exp(-(((d - 1.15) / 0.08) ** 2)))
    return out


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("out")
    p.add_argument("--size", type=int, nargs=3, default=[4096, 4096, 2048], metavar=("X", "Y", "Z"))
    p.add_argument("--cells", type=int, default=60)
    p.add_argument("--seed", type=int, default=1)
    a = p.parse_args()
    start = time.time()
    shapes = levels_for(a.size)
    centres, radii = cells(a.size, a.cells, a.seed)
    root = zarr.open_group(zarr.DirectoryStore(a.out, dimension_separator="/"), mode="w")
    compressor = Blosc(cname="lz4", clevel=5, shuffle=Blosc.SHUFFLE)
    written = 0
    datasets = []
    for level, (z, y, x) in enumerate(shapes):
        factor = 2.0**level
        arr = root.create_dataset(
            str(level),
            shape=(2, z, y, x),
            chunks=(1, CHUNK, CHUNK, CHUNK),
            dtype="<u2",
            compressor=compressor,
            fill_value=0,
            dimension_separator="/",
            write_empty_chunks=False,
        )
        # Chunks some cell touches: each cell's bounding box (plus its shell) in chunk units.
        todo = set()
        for (cx, cy, cz), r in zip(centres, radii):
            reach = 1.5 * r
            lo = [max(0, int(((c - reach) + 0.5) / factor - 0.5) // CHUNK) for c in (cz, cy, cx)]
            hi = [
                min((s - 1) // CHUNK, int(((c + reach) + 0.5) / factor + 0.5) // CHUNK)
                for c, s in zip((cz, cy, cx), (z, y, x))
            ]
            for bz in range(lo[0], hi[0] + 1):
                for by in range(lo[1], hi[1] + 1):
                    for bx in range(lo[2], hi[2] + 1):
                        todo.add((bz, by, bx))
        for bz, by, bx in sorted(todo):
            lo = (bz * CHUNK, by * CHUNK, bx * CHUNK)
            shape = tuple(min(CHUNK, s - o) for s, o in zip((z, y, x), lo))
            # Only the cells near this chunk matter.
            centre = (np.array(lo[::-1]) + np.array(shape[::-1]) / 2) * factor
            half = np.array(shape[::-1]) / 2 * factor
            near = np.all(np.abs(centres - centre) <= half + 1.5 * radii[:, None], axis=1)
            block = render_block(lo, shape, factor, centres[near], radii[near])
            values = np.rint(block).astype("<u2")
            sl = tuple(slice(o, o + s) for o, s in zip(lo, shape))
            arr[(slice(None),) + sl] = values
            written += 2
        datasets.append(
            {
                "path": str(level),
                "coordinateTransformations": [
                    {"type": "scale", "scale": [1.0, factor * 0.5, factor * 0.25, factor * 0.25]}
                ],
            }
        )
        print(f"level {level}: {x}x{y}x{z}, {len(todo)} chunks per channel", file=sys.stderr)
    root.attrs["multiscales"] = [
        {
            "version": "0.4",
            "name": os.path.basename(a.out.rstrip("/")),
            "axes": [
                {"name": "c", "type": "channel"},
                {"name": "z", "type": "space", "unit": "micrometer"},
                {"name": "y", "type": "space", "unit": "micrometer"},
                {"name": "x", "type": "space", "unit": "micrometer"},
            ],
            "datasets": datasets,
        }
    ]
    root.attrs["omero"] = {
        "channels": [
            {
                "label": "nuclei",
                "color": "00FF00",
                "window": {"min": 0, "max": 3000, "start": 100, "end": 3000},
            },
            {
                "label": "membranes",
                "color": "FF00FF",
                "window": {"min": 0, "max": 2000, "start": 100, "end": 2000},
            },
        ]
    }
    print(json.dumps({"chunks": written, "seconds": round(time.time() - start, 1)}))


if __name__ == "__main__":
    main()
