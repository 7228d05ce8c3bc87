#!/usr/bin/env python3
"""The LEVERSC paper's movie on the built-in sample, with the project's Python client.

Zoom in (1 s), turn 180° about y, sweep a behind-plane clip from the back to just behind the
centre, turn back by repeated delta rotations, then sweep the slice towards the camera.

    python3 scripts/paper_movie.py --out=movie.mp4 [--fps=10] [--size=640x480] [--figure=9]

The output is MP4 (.mp4) or an RGB TIFF stack (.tif). A viewer showing the sample is started
(``leverjs --sample``) where none answers for that figure.
"""

import argparse
import os
import pathlib

import numpy as np

from leversc_fiji import Viewer

ROOT = pathlib.Path(__file__).resolve().parents[1]


def rotation_y(degrees):
    a = np.radians(degrees)
    r = np.eye(4)
    r[0, 0], r[0, 2], r[2, 0], r[2, 2] = np.cos(a), np.sin(a), -np.sin(a), np.cos(a)
    return r


def make_movie(viewer, movie, fps):
    dims = viewer.info["image"]["Dimensions"]
    cx, cy, cz = [(d - 1) / 2 for d in dims]
    viewer.set_ui(sidebar="none", webToolbar="none", clockButton="none", planeGrid="none")
    viewer.set_view(worldRot=np.eye(4).ravel().tolist(), zoom=0, pan=[0, 0], clipMode=0,
                    planeCenter=[cx, cy, cz])
    for zoom in np.linspace(0, 0.4, fps):  # 1 s
        viewer.set_view(zoom=float(zoom))
        movie.capture()

    def turn(total_degrees, steps):
        delta = rotation_y(total_degrees / steps)
        for _ in range(steps):
            r = np.array(viewer.view["worldRot"]).reshape(4, 4, order="F")
            viewer.set_view(worldRot=(delta @ r).ravel(order="F").tolist())
            movie.capture()

    turn(180, 2 * fps)
    # Turned about y, the first slices are at the back: sweep from there to behind the centre.
    viewer.set_view(clipMode=1)
    for z in np.linspace(0, cz - 2, fps):
        viewer.set_view(planeCenter=[cx, cy, float(z)])
        movie.capture()
    turn(-180, 2 * fps)
    # Facing the stack again: the slice moves from the back (last slice) towards the camera.
    viewer.set_view(clipMode=2)
    for z in np.linspace(dims[2] - 1, 0, 2 * fps):
        viewer.set_view(planeCenter=[cx, cy, float(z)])
        movie.capture()


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default="movie.mp4")
    ap.add_argument("--fps", type=int, default=10)
    ap.add_argument("--size", default="640x480")
    ap.add_argument("--figure", type=int, default=9)
    a = ap.parse_args()
    width, height = (int(v) for v in a.size.split("x"))
    os.environ.setdefault("LEVERSC_LEVERJS", str(ROOT / "scripts" / "leverjs"))
    with Viewer(figure=a.figure, start_args=["--sample"]) as viewer:
        with viewer.movie(a.out, fps=a.fps, width=width, height=height) as movie:
            make_movie(viewer, movie, a.fps)
        print(f"wrote {a.out}: {len(movie.frames)} frames of {width}×{height}")


if __name__ == "__main__":
    main()
