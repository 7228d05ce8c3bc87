"""The published LEVERSC Python client (leversc 22.1.261), unchanged, against our viewer."""

import os
import pathlib

import numpy as np
import pytest
import requests
from leversc import leversc

from started_viewers import wait_for_viewer


def spheroid(shape=(24, 48, 64)):
    """Two channels (c, z, y, x): a bright ball and a shell around it, deterministic."""
    z, y, x = np.meshgrid(*[np.linspace(-1, 1, n) for n in shape], indexing="ij")
    r = np.sqrt(x**2 + y**2 + z**2)
    core = np.clip(1 - r / 0.6, 0, None)
    shell = np.exp(-(((r - 0.75) / 0.08) ** 2))
    return np.stack([core, shell]).astype(np.float32)


def started_by_us(pid):
    """Whether process pid is a child of this one (the client's Popen of `leverjs`)."""
    stat = pathlib.Path(f"/proc/{pid}/stat").read_text()
    return int(stat.rpartition(")")[2].split()[1]) == os.getpid()


@pytest.fixture(scope="module")
def lsc(figure, url):
    # No viewer answers yet: the client must find our `leverjs` on PATH and start it.
    im = spheroid()
    client = leversc(im=im, imD={"ChannelNames": ["core", "shell"],
                                 "PixelPhysicalSize": [0.5, 0.5, 1.0]}, figNumber=figure)
    # The client gives the viewer it started about 5 s to answer, then returns without
    # sending the image ("Unable to contact Leversc app"). A loaded machine can take longer
    # to start a JVM: then wait for that viewer, as a user would, and show the image again.
    info = wait_for_viewer(url(""))
    assert started_by_us(info["pid"]), "the figure's viewer is not the one the client started"
    if info["image"] is None:
        client.show(im)
    return client


def test_the_client_starts_our_viewer_and_shows_its_image(lsc, url, figure):
    info = requests.get(url("/info")).json()
    assert info["name"] == "Leversc Viewer for Fiji"
    assert info["figure"] == figure
    assert info["title"] == f"figure {figure}"
    img = info["image"]
    assert img["Dimensions"] == [64, 48, 24]
    assert img["NumberOfChannels"] == 2
    assert img["ChannelNames"] == ["core", "shell"]
    assert img["PixelPhysicalSize"] == [0.5, 0.5, 1.0]


def test_uploaded_voxels_arrive_where_the_client_put_them(lsc, url):
    im = spheroid()
    # The client scales each channel to uint8 by 255·v/max, truncating.
    expected = (255.0 * im / im.max(axis=(1, 2, 3), keepdims=True)).astype(np.uint8)
    requests.post(url("/viewParams"), json={"planeCenter": [40, 20, 9], "zoom": 0.5})
    pick = requests.get(url("/pick"), params={"x": 399.5, "y": 299.5}).json()
    x, y, z = pick["voxel"]
    assert pick["inside"]
    assert [round(v * 255) for v in pick["values"]] == list(expected[:, z, y, x])
    requests.post(url("/viewParams"), json={"planeCenter": [31.5, 23.5, 11.5], "zoom": 0})


def test_view_render_and_ui_params_through_the_property_wrappers(lsc, url):
    vp = lsc.viewParams
    vp["zoom"] = 0.4  # the wrapper posts the whole object back
    assert requests.get(url("/viewParams")).json()["zoom"] == 0.4
    assert lsc.viewParams["zoom"] == 0.4

    rp = lsc.renderParams
    first_look = rp[0]["alpha"]  # chosen from the data at upload (the first look)
    rp[1]["alpha"] = 0.25  # a nested change bubbles up to one POST of the list
    got = requests.get(url("/renderParams")).json()
    assert got[1]["alpha"] == 0.25
    assert got[0]["alpha"] == first_look

    # The client's own setMovieUI pattern: read, change, write back.
    ui = lsc.uiParams
    ui["webToolbar"] = "none"
    ui["clockButton"] = "none"
    ui["sidebar"] = "none"
    lsc.uiParams = ui
    got = requests.get(url("/uiParams")).json()
    assert got["sidebar"] == got["webToolbar"] == got["clockButton"] == "none"
    assert got["planeGrid"] != "none"
    vp["zoom"] = 0


def test_draw_complete_and_capture_image(lsc):
    assert lsc.drawComplete() in (True, False)
    frame = lsc.captureImage()  # waits for drawComplete, then reads /screenCap
    assert lsc.drawComplete() is True
    assert frame.shape[:2] == (600, 800)
    assert frame[..., :3].max() > 0, "the image is visible"


def _rotation_y(degrees):
    a = np.radians(degrees)
    r = np.eye(4)
    r[0, 0], r[0, 2], r[2, 0], r[2, 2] = np.cos(a), np.sin(a), -np.sin(a), np.cos(a)
    return r


def test_the_papers_movie_sequence_gives_distinct_frames(lsc, url):
    """Zoom, rotate 180° by delta matrices, sweep a behind-plane clip, rotate back, slice sweep."""
    ui = lsc.uiParams
    ui["planeGrid"] = "none"
    lsc.uiParams = ui
    frames = []

    def capture():
        frames.append(lsc.captureImage()[..., :3].astype(np.int16))

    vp = lsc.viewParams.unwrap()
    for zoom in np.linspace(0, 0.4, 4):
        vp["zoom"] = float(zoom)
        lsc.viewParams = vp
        capture()
    def rotate(degrees, steps):
        # As the paper's script does: multiply the current worldRot by a delta, step by step.
        delta = _rotation_y(degrees)
        for _ in range(steps):
            r = np.array(vp["worldRot"]).reshape(4, 4, order="F")
            vp["worldRot"] = (delta @ r).flatten(order="F").tolist()
            lsc.viewParams = vp
            capture()

    rotate(45, 4)
    vp["clipMode"] = 1
    # After 180° about y the first slices are at the back: sweep from near there (where the
    # shell's back cap still shows) to just behind the centre.
    for z in np.linspace(5, 11, 4):
        vp["planeCenter"] = [31.5, 23.5, float(z)]
        lsc.viewParams = vp
        capture()
    rotate(-45, 4)
    vp["clipMode"] = 2
    for z in np.linspace(20, 4, 4):
        vp["planeCenter"] = [31.5, 23.5, float(z)]
        lsc.viewParams = vp
        capture()

    assert np.allclose(np.array(vp["worldRot"]).reshape(4, 4), np.eye(4), atol=1e-9)
    for i, f in enumerate(frames):
        assert f.max() > 0, f"frame {i} is empty"
    changed = [np.abs(a - b).max() > 0 for a, b in zip(frames, frames[1:])]
    assert all(changed), f"consecutive frames that are identical: {changed}"
