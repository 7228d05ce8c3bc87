"""The client's 16-bit, time-lapse and raw-value paths against the real viewer (SPEC §2, §9)."""

import numpy as np
import pytest

from leversc_fiji import ViewerError
from voxel_pick import pick_voxel


VOXELS = [(0, 0, 0), (3, 4, 2), (9, 7, 5), (5, 1, 3)]


class LazyArray:
    """A numpy-backed stand-in for a zarr or dask array: indexes like one and counts what it
    materializes, so a test can see that the client never reads the whole series."""

    def __init__(self, data):
        self.data = data
        self.shape = data.shape
        self.dtype = data.dtype
        self.reads = []

    def __getitem__(self, index):
        piece = self.data[index]
        self.reads.append(piece.size)
        return piece

    def __array__(self, dtype=None):
        raise AssertionError("the whole lazy array was materialized")


def series(t=3, c=2, z=6, y=8, x=10, dtype=np.uint16, lo=100, hi=40000, seed=0):
    rng = np.random.default_rng(seed)
    return rng.integers(lo, hi + 1, size=(t, c, z, y, x)).astype(dtype)


class TestTimeLapse:
    def test_a_5d_uint16_series_keeps_its_raw_values_at_every_time_point(self, viewer):
        a = series()
        a[1, 0, 2, 4, 3] = 65535  # a hot pixel
        img = viewer.show(a, voxel_size=(0.5, 0.5, 1), names=["a", "b"], levels=None)
        assert img["NumberOfFrames"] == 3 and img["StoredBits"] == 16
        assert img["ExactValues"] == [True, True]
        for t in range(3):
            viewer.time = t
            assert viewer.time == t
            for (x, y, z) in VOXELS:
                p = pick_voxel(viewer, x, y, z)
                assert p["time"] == t
                assert p["raw"] == a[t, :, z, y, x].tolist()
        with pytest.raises(ViewerError, match="time"):
            viewer.time = 3

    def test_int16_is_exact_and_float_within_one_16_bit_level(self, viewer):
        s = series(t=2, c=1, lo=-3000, hi=3000, dtype=np.int16, seed=1)
        viewer.show(s, levels=None)
        viewer.time = 1
        for (x, y, z) in VOXELS:
            assert pick_voxel(viewer, x, y, z)["raw"] == [float(s[1, 0, z, y, x])]
        f = np.random.default_rng(2).normal(0, 3, size=(2, 6, 8, 10)).astype(np.float32)
        viewer.show(f, axes="czyx")
        level = (f.max(axis=(1, 2, 3)) - f.min(axis=(1, 2, 3))) / 65535
        for (x, y, z) in VOXELS:
            raw = pick_voxel(viewer, x, y, z)["raw"]
            assert np.all(np.abs(np.array(raw) - f[:, z, y, x]) <= level)

    def test_named_axes_and_ambiguous_shapes(self, viewer):
        a = series(t=20, c=1, seed=3)[:, 0]  # (t, z, y, x)
        with pytest.raises(ValueError, match='ambiguous.*axes="tzyx"'):
            viewer.show(a)
        img = viewer.show(a, axes="tzyx", levels=None)
        assert img["NumberOfFrames"] == 20 and img["NumberOfChannels"] == 1
        viewer.time = 17
        assert pick_voxel(viewer, 3, 4, 2)["raw"] == [float(a[17, 2, 4, 3])]
        zyxc = np.moveaxis(series(t=1, c=3, seed=4)[0], 0, -1)  # (z, y, x, c)
        img = viewer.show(zyxc, axes="zyxc", levels=None)
        assert img["NumberOfChannels"] == 3 and img["Dimensions"] == [10, 8, 6]
        assert pick_voxel(viewer, 9, 7, 5)["raw"] == zyxc[5, 7, 9].tolist()
        for bad, msg in [(np.zeros((4, 5)), "2-D image"), (np.zeros((2,) * 6), "got shape")]:
            with pytest.raises(ValueError, match=msg):
                viewer.show(bad)
        with pytest.raises(ValueError, match="name 4 dimensions"):
            viewer.show(np.zeros((3, 4, 5)), axes="tzyx")
        with pytest.raises(ValueError, match="twice"):
            viewer.show(np.zeros((3, 4, 5)), axes="zzx")

    def test_lazy_arrays_are_streamed_one_time_point_at_a_time(self, viewer):
        data = series(t=5, c=2, seed=5)
        lazy = LazyArray(data)
        img = viewer.show(lazy, levels=None)
        assert img["NumberOfFrames"] == 5
        point = data[0].size
        assert lazy.reads == [point] * 5, "each read is one time point, each point read once"
        for t in (0, 4):
            viewer.time = t
            assert pick_voxel(viewer, 3, 4, 2)["raw"] == data[t, :, 2, 4, 3].tolist()
        floats = LazyArray(data.astype(np.float32) / 7)
        viewer.show(floats, levels=None)
        # One pass for the range, one to send: never more than a time point at a time.
        assert floats.reads == [point] * 10
        viewer.time = 2
        raw = pick_voxel(viewer, 3, 4, 2)["raw"]
        assert np.allclose(raw, data[2, :, 2, 4, 3] / 7, atol=40000 / 7 / 65535)
        still = LazyArray(data[0, 0])  # (z, y, x): one read of the whole, as an index
        viewer.show(still, levels=None)
        assert still.reads == [data[0, 0].size]


class TestLevels:
    def test_show_leaves_the_levels_to_the_first_look_or_sets_the_ones_given(self, viewer):
        rng = np.random.default_rng(6)
        a = rng.normal(400, 20, size=(8, 16, 16))
        a[2:6, 4:12, 4:12] += 1500  # a bright block on a noisy background
        a = np.clip(a, 0, None).astype(np.uint16)
        a[0, 0, :3] = 65535  # three hot pixels
        img = viewer.show(a)
        lo, hi = img["ValueRange"][0]
        ch = viewer.render[0]
        dark_raw = lo + ch["dark"] * (hi - lo)
        bright_raw = lo + ch["bright"] * (hi - lo)
        assert 400 + 2 * 20 < dark_raw < 1500, "dark above the background noise"
        assert 1700 < bright_raw < 2200, "bright near the block's top, not the hot pixels"
        assert 0 < ch["alpha"] < 1
        viewer.show(a, levels=(500, 1000))
        ch = viewer.render[0]
        assert lo + ch["dark"] * (hi - lo) == pytest.approx(500)
        assert lo + ch["bright"] * (hi - lo) == pytest.approx(1000)
