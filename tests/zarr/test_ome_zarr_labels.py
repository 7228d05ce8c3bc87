"""An OME-Zarr image with a `labels` group as the ome-zarr package writes it, opened through the
viewer (`POST /open`): the label image becomes a label channel, and `/pick` reads its ids."""

import os
import pathlib
import subprocess
import time

import numpy as np
import pytest
import requests
import zarr
from ome_zarr.io import parse_url
from ome_zarr.scale import Scaler
from ome_zarr.writer import write_image, write_labels

ROOT = pathlib.Path(__file__).resolve().parents[2]
SHAPE = (16, 40, 48)  # z, y, x


def label_ids():
    """Blocks of 8×8×4 voxels, each its own id (up to a few thousand), and a background of 0."""
    z, y, x = np.indices(SHAPE)
    ids = 1 + x // 8 + 10 * (y // 8) + 100 * (z // 4)
    ids = ids * 7 % 4093
    ids[:, :, :4] = 0
    return ids.astype(np.uint16)


def write(root):
    rng = np.random.default_rng(5)
    image = rng.integers(0, 4000, size=(2,) + SHAPE, dtype=np.uint16)
    store = parse_url(str(root), mode="w").store
    group = zarr.group(store=store)
    write_image(image, group, axes="czyx", scaler=Scaler(max_layer=2))
    write_labels(label_ids(), group, name="nuclei", axes="zyx", scaler=Scaler(max_layer=2))


# Its own figure, as every file has (DEVELOPERS.md): a port the system picked as free and closed
# again could be anyone's (an outgoing connection's) by the time the JVM binds it.
PORT = 3068


@pytest.fixture
def viewer(tmp_path):
    port = PORT
    try:
        requests.get(f"http://127.0.0.1:{port}/info", timeout=5)
        pytest.fail(f"something already answers on port {port}; stop it first")
    except requests.exceptions.ConnectionError:
        pass  # free, as it should be
    env = {k: v for k, v in os.environ.items() if k != "DISPLAY"}
    proc = subprocess.Popen(
        [str(ROOT / "scripts" / "leverjs"), f"--port={port}", "--renderer=cpu", "--size=64x48",
         f"--open-roots={tmp_path}"],
        env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    url = f"http://127.0.0.1:{port}"
    try:
        deadline = time.time() + 90  # a JVM start on a loaded machine
        while True:
            if proc.poll() is not None:
                raise AssertionError(f"leverjs exited with {proc.returncode}: {proc.stderr.read()}")
            try:
                requests.get(url + "/info", timeout=2)
                break
            except (requests.exceptions.ConnectionError, requests.exceptions.Timeout):
                assert time.time() < deadline, "leverjs did not answer"
                time.sleep(0.1)  # not up yet
        yield url
    finally:
        proc.terminate()
        proc.wait(timeout=20)


def test_a_labels_group_written_by_ome_zarr_opens_as_a_label_channel_with_its_ids(
        tmp_path, viewer):
    root = tmp_path / "cells.ome.zarr"
    write(root)
    assert (root / "labels" / "nuclei" / ".zattrs").exists()
    r = requests.post(viewer + "/open", json={"path": str(root)}, timeout=180)
    assert r.status_code == 200, r.text
    channels = requests.get(viewer + "/renderParams", timeout=30).json()
    assert len(channels) == 3, "two intensity channels and the nuclei"
    assert [bool(c.get("labels")) for c in channels] == [False, False, True]

    ids = label_ids()
    seen = set()
    for py in range(4, 48, 6):
        for px in range(4, 64, 6):
            p = requests.get(viewer + f"/pick?x={px}&y={py}", timeout=30).json()
            if not p["inside"]:
                continue
            x, y, z = p["voxel"]
            assert p["raw"][2] == ids[z, y, x], (px, py, p)
            seen.add(p["raw"][2])
    assert len(seen - {0}) >= 4, f"the picks met several labelled regions: {sorted(seen)}"
