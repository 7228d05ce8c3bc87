"""The project's Python client against the real viewer, started headless by the client."""

import json

import numpy as np
import pytest

from leversc_fiji import Viewer, ViewerError, normalize_channels, read_tiff
from voxel_pick import pick_voxel


def blobs(c=2, z=12, y=20, x=24, seed=0):
    rng = np.random.default_rng(seed)
    zz, yy, xx = np.meshgrid(np.arange(z), np.arange(y), np.arange(x), indexing="ij")
    out = []
    for i in range(c):
        cz, cy, cx = rng.uniform(0.3, 0.7, 3) * (z, y, x)
        out.append(np.exp(-((zz - cz) ** 2 + (yy - cy) ** 2 + (xx - cx) ** 2) / 20.0))
    return np.stack(out).astype(np.float32)


def value_at(viewer, x, y, z):
    """Channel values at a voxel (0…255), read back through pick."""
    return [round(v * 255) for v in pick_voxel(viewer, x, y, z)["values"]]


class TestNormalization:
    def test_uint8_passes_through(self):
        a = np.arange(24, dtype=np.uint8).reshape(2, 3, 4)
        assert np.array_equal(normalize_channels(a)[0], a)

    def test_each_channel_maps_its_own_range(self):
        a = np.stack([np.linspace(100, 200, 8), np.linspace(-1, 1, 8)]).reshape(2, 2, 2, 2)
        n = normalize_channels(a.astype(np.float32))
        assert n[0].min() == 0 and n[0].max() == 255
        assert n[1].min() == 0 and n[1].max() == 255

    def test_bool_is_0_or_255_and_nan_counts_as_minimum(self):
        assert set(np.unique(normalize_channels(np.eye(3, dtype=bool)[None]))) == {0, 255}
        f = np.array([[[np.nan, 0.0, 1.0]]], dtype=np.float32)
        assert normalize_channels(f).ravel().tolist() == [0, 0, 255]

    def test_bad_shapes_and_dtypes_are_refused(self):
        with pytest.raises(ValueError, match="shape"):
            normalize_channels(np.zeros((3, 4)))
        with pytest.raises(ValueError, match="empty"):
            normalize_channels(np.zeros((0, 4, 4)))
        with pytest.raises(TypeError):
            normalize_channels(np.zeros((2, 2, 2), dtype=complex))


class TestShow:
    def test_a_3d_uint16_image_arrives_normalized(self, viewer):
        a = (np.arange(6 * 8 * 10).reshape(6, 8, 10) * 7).astype(np.uint16)
        img = viewer.show(a, voxel_size=(0.5, 0.5, 2), names=["ramp"])
        assert img["Dimensions"] == [10, 8, 6]
        assert img["PixelPhysicalSize"] == [0.5, 0.5, 2.0]
        expected = normalize_channels(a)[0]
        assert value_at(viewer, 3, 4, 2) == [expected[2, 4, 3]]

    @pytest.mark.parametrize("dtype", [np.uint8, np.uint16, np.float32, np.int32, bool])
    def test_every_dtype_and_several_parts(self, viewer, dtype):
        a = blobs(c=6) * 1000
        a = a > 300 if dtype is bool else a.astype(dtype)
        img = viewer.show(a, names=[f"c{i}" for i in range(6)])
        assert img["NumberOfChannels"] == 6  # sent as two lbin parts, 4 + 2
        assert img["ChannelNames"] == [f"c{i}" for i in range(6)]
        expected = normalize_channels(a)
        got = value_at(viewer, 11, 9, 5)
        # Sent at 16 bits (8 for uint8 and bool): within one 8-bit level of the 8-bit reference.
        assert np.all(np.abs(np.array(got) - expected[:, 5, 9, 11].astype(int)) <= 1)

    def test_mismatched_names_and_sizes_are_refused_locally(self, viewer):
        with pytest.raises(ValueError, match="names"):
            viewer.show(blobs(c=2), names=["one"])
        with pytest.raises(ValueError, match="voxel_size"):
            viewer.show(blobs(c=1), voxel_size=(1, 0, 1))


class TestParameters:
    @pytest.fixture(autouse=True)
    def image(self, viewer):
        viewer.show(blobs(c=2), names=["a", "b"])

    def test_partial_and_whole_updates(self, viewer):
        viewer.view = {"zoom": 0.3}
        assert viewer.view["zoom"] == 0.3
        whole = viewer.view
        whole["bgColor"] = [0.1, 0.2, 0.3]
        viewer.view = whole
        assert viewer.view["bgColor"] == [0.1, 0.2, 0.3] and viewer.view["zoom"] == 0.3
        first = viewer.render[0]["alpha"]  # the first look's (SPEC §2)
        viewer.set_channel(1, alpha=0.4, color_=[1, 1, 0])
        assert viewer.render[1]["alpha"] == 0.4 and viewer.render[0]["alpha"] == first
        viewer.render = {"dark": 0.2}
        assert viewer.render[0]["dark"] == 0.2
        viewer.set_ui(sidebar="none")
        assert viewer.ui["sidebar"] == "none"

    def test_errors_carry_the_viewers_message(self, viewer):
        with pytest.raises(ViewerError, match="viewParams.zoom") as e:
            viewer.set_view(zoom=5)
        assert e.value.status == 400
        with pytest.raises(ViewerError, match=r"renderParams\[0\].alpha"):
            viewer.render = [{"alpha": -1}]
        with pytest.raises(ValueError, match="channel 5"):
            viewer.set_channel(5, alpha=0.1)
        assert viewer.view["zoom"] != 5

    def test_capture_and_pick(self, viewer):
        viewer.set_view(zoom=0.4, clipMode=0)
        viewer.wait_for_draw()
        frame = viewer.capture()
        assert frame.shape == (600, 800, 3) and frame.dtype == np.uint8
        assert frame.max() > 0
        small = viewer.capture(64, 48)
        assert small.shape == (48, 64, 3)
        with pytest.raises(ViewerError, match="width"):
            viewer.capture(0, 10)
        p = viewer.pick(400, 300)
        assert p["inside"] and len(p["values"]) == 2

    def test_render_mode_switches_to_a_projection_and_back(self, viewer):
        viewer.set_view(zoom=0.3, clipMode=0, renderMode="composite")
        assert viewer.render_mode == "composite"
        viewer.set_channel(0, alpha=0.6)
        viewer.set_channel(1, alpha=0.6)
        composite = viewer.capture(64, 48)
        viewer.render_mode = "mip"
        assert viewer.view["renderMode"] == "mip"
        mip = viewer.capture(64, 48)
        assert np.abs(mip.astype(int) - composite.astype(int)).mean() > 1
        with pytest.raises(ViewerError, match="viewParams.renderMode") as e:
            viewer.render_mode = "maximum"
        assert e.value.status == 400 and viewer.render_mode == "mip"
        viewer.set_view(renderMode="composite")
        assert np.array_equal(viewer.capture(64, 48), composite)

    def test_a_saved_snapshot_reproduces_the_frame_in_a_fresh_figure(self, viewer, tmp_path):
        image = blobs(c=2, seed=3)
        viewer.show(image, names=["a", "b"])
        viewer.set_view(zoom=0.35, clipMode=1, bgColor=[0.1, 0, 0.2], renderMode="mip",
                        worldRot=[0.8, 0, -0.6, 0, 0, 1, 0, 0, 0.6, 0, 0.8, 0, 0, 0, 0, 1])
        viewer.set_channel(0, alpha=0.3, medium=0.7)
        expected = viewer.capture(96, 72)
        path = tmp_path / "view.json"
        viewer.save_params(path)
        assert set(json.loads(path.read_text())) == {"viewParams", "renderParams", "uiParams"}
        with Viewer(figure=72) as fresh:
            fresh.show(image, names=["a", "b"])
            fresh.load_params(path)
            assert fresh.render_mode == "mip"
            assert np.array_equal(fresh.capture(96, 72), expected)
        viewer.render_mode = "composite"


class TestMovies:
    @pytest.fixture(autouse=True)
    def image(self, viewer):
        viewer.show(blobs(c=2, seed=5), axes="czyx")

    def turn(self, viewer, movie, steps):
        for k in range(steps):
            a = np.radians(10 * k)
            r = np.eye(4)
            r[0, 0], r[0, 2], r[2, 0], r[2, 2] = np.cos(a), np.sin(a), -np.sin(a), np.cos(a)
            viewer.set_view(worldRot=r.ravel(order="F").tolist())
            movie.capture()

    def test_mp4_has_every_frame_at_the_right_size(self, viewer, tmp_path):
        import imageio.v2 as imageio
        path = str(tmp_path / "turn.mp4")
        with viewer.movie(path, fps=5, width=64, height=48) as m:
            self.turn(viewer, m, 7)
        reader = imageio.get_reader(path)
        frames = [f for f in reader]
        assert len(frames) == 7
        assert frames[0].shape[:2] == (48, 64)

    def test_tiff_stacks_round_trip_exactly(self, viewer, tmp_path):
        path = str(tmp_path / "turn.tif")
        with viewer.movie(path, width=40, height=30) as m:
            self.turn(viewer, m, 4)
        frames = read_tiff(path)
        assert len(frames) == 4
        assert all(np.array_equal(a, b) for a, b in zip(frames, m.frames))
        assert not np.array_equal(frames[0], frames[3])

    def test_unknown_movie_formats_are_refused(self, viewer):
        with pytest.raises(ValueError, match=".avi"):
            viewer.movie("x.avi")
