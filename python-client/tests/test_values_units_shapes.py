"""The image's own values, units and axis conventions through the client (SPEC §2, §6, §9):
/pick's raw over HTTP is the array's value because show sends RawScale; unit= and scale=;
ambiguous 4-D, 2-D and RGB arrays are refused with what to do; NaN voxels are reported."""

import numpy as np
import pytest
import requests

from voxel_pick import pick_voxel

VOXELS = [(0, 0, 0), (3, 4, 2), (9, 7, 5), (5, 1, 3)]


def http_pick_raw(viewer, x, y, z):
    """/pick's raw straight from the HTTP answer, after pointing the view at the voxel."""
    pick_voxel(viewer, x, y, z)
    r = requests.get(viewer.url + "/pick", params={"x": 399.5, "y": 299.5}, timeout=10)
    r.raise_for_status()
    return r.json()["raw"]


@pytest.mark.parametrize("dtype", [np.int16, np.float32, np.float64])
def test_pick_raw_over_http_is_the_arrays_value(viewer, dtype):
    rng = np.random.default_rng(11)
    if dtype == np.int16:
        a = rng.integers(-3000, 3000, size=(6, 8, 10)).astype(np.int16)
        a[0, 0, 0] = -100
        step = 0
    else:
        a = (rng.normal(213, 50, size=(6, 8, 10))).astype(dtype)
        a[0, 0, 0] = -100.25
        step = float(a.max() - a.min()) / 65535
    img = viewer.show(a)
    lo, hi = img["ValueRange"][0]
    assert abs(lo - float(a.min())) <= step and abs(hi - float(a.max())) <= step
    for (x, y, z) in VOXELS:
        raw = http_pick_raw(viewer, x, y, z)
        assert abs(raw[0] - float(a[z, y, x])) <= step, (x, y, z, raw, a[z, y, x])
    assert http_pick_raw(viewer, 0, 0, 0)[0] == pytest.approx(float(a[0, 0, 0]), abs=step)


def test_int32_and_uint16_keep_their_values(viewer):
    a = (np.arange(6 * 8 * 10).reshape(6, 8, 10) * 3 - 50000).astype(np.int32)
    viewer.show(a)
    for (x, y, z) in VOXELS:
        assert http_pick_raw(viewer, x, y, z) == [float(a[z, y, x])]
    u = (np.arange(6 * 8 * 10).reshape(6, 8, 10) * 97).astype(np.uint16)
    img = viewer.show(u)
    assert img["ExactValues"] == [True]
    assert http_pick_raw(viewer, 9, 7, 5) == [float(u[5, 7, 9])]


def test_unit_and_napari_scale(viewer):
    a = np.zeros((6, 8, 10), np.uint8)
    img = viewer.show(a, scale=(2.0, 0.5, 0.25), unit="millimeter")
    assert img["PixelPhysicalSize"] == [0.25, 0.5, 2.0], "scale is (z, y, x)"
    assert img["PhysicalUnit"] == "mm"
    assert viewer.info["image"]["PhysicalUnit"] == "mm"
    img = viewer.show(a, voxel_size=(0.25, 0.5, 2.0), unit="um")
    assert img["PixelPhysicalSize"] == [0.25, 0.5, 2.0] and img["PhysicalUnit"] == "µm"
    assert viewer.show(a)["PhysicalUnit"] == "µm"
    assert viewer.show(a, unit="voxels")["PhysicalUnit"] == "voxels"
    with pytest.raises(ValueError, match="not both"):
        viewer.show(a, scale=(1, 1, 1), voxel_size=(1, 1, 1))


def test_ambiguous_4d_shapes_are_refused_naming_axes(viewer):
    before = viewer.info["image"]
    a = np.zeros((2, 6, 8, 10), np.uint16)  # two time points or two channels?
    with pytest.raises(ValueError, match=r'time points or channels.*axes="tzyx".*axes="czyx"'):
        viewer.show(a)
    assert viewer.info["image"] == before, "a refusal leaves the image shown"
    assert viewer.show(a, axes="tzyx")["NumberOfFrames"] == 2
    assert viewer.show(a, axes="czyx")["NumberOfChannels"] == 2
    assert viewer.show(a, names=["a", "b"])["NumberOfChannels"] == 2, "names say channels"
    assert viewer.show(a[:1])["NumberOfChannels"] == 1, "a first axis of 1 is no question"


def test_2d_and_rgb_arrays_are_refused_with_what_to_do(viewer):
    with pytest.raises(ValueError, match=r"2-D image.*image\[np.newaxis\]"):
        viewer.show(np.zeros((8, 10), np.float32))
    with pytest.raises(ValueError, match=r'RGB colour.*axes="yxc"'):
        viewer.show(np.zeros((8, 10, 3), np.uint8))
    with pytest.raises(ValueError, match=r'RGBA colour.*axes="zyxc"'):
        viewer.show(np.zeros((5, 8, 10, 4), np.uint8))
    img = viewer.show(np.zeros((5, 8, 10, 3), np.uint8), axes="zyxc")
    assert img["NumberOfChannels"] == 3 and img["Dimensions"] == [10, 8, 5]


def test_nan_voxels_are_reported_and_shown_as_empty(viewer):
    a = np.linspace(1, 2, 6 * 8 * 10, dtype=np.float32).reshape(6, 8, 10)
    a[3, 4, 2] = np.nan
    a[0, 0, 0] = np.nan
    with pytest.warns(UserWarning, match="NaN voxels.*2"):
        img = viewer.show(a)
    assert img["NaNVoxels"] == [2]
    p = pick_voxel(viewer, 2, 4, 3)
    assert p["values"] == [0.0], "stored as the minimum: below every dark level, transparent"
    ch = viewer.render[0]
    assert ch["dark"] >= 0.0 and p["values"][0] <= ch["dark"]
