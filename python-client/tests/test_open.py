"""Opening multiresolution images by path or URL (POST /open, SPEC §2a) and viewParams.level.

The refusals run against any viewer. The happy paths need the viewer to read OME-Zarr and its
figures to show multiresolution images; until both are in, they are expected failures that say
which is missing (and only for those two answers: anything else fails).
"""

import functools
import http.server
import threading

import numpy as np
import pytest

from leversc_fiji import Viewer, ViewerError

SHAPE = (20, 36, 40)  # z, y, x of level 0
LEVELS = 3


def write_pyramid(path):
    """A 3-level OME-Zarr 0.4 (z, y, x) uint16 pyramid written by zarr-python; returns level 0."""
    zarr = pytest.importorskip("zarr")
    numcodecs = pytest.importorskip("numcodecs")
    z, y, x = np.meshgrid(*(np.arange(n) for n in SHAPE), indexing="ij")
    data = (x * 7 + y * 131 + z * 1031).astype(np.uint16)
    root = zarr.open_group(str(path), mode="w")
    datasets = []
    for level in range(LEVELS):
        f = 2 ** level
        root.create_dataset(str(level), data=np.ascontiguousarray(data[::f, ::f, ::f]),
                            chunks=(8, 16, 16),
                            compressor=numcodecs.Blosc(cname="lz4", clevel=5))
        datasets.append({"path": str(level), "coordinateTransformations": [
            {"type": "scale", "scale": [2.0 * f, 0.5 * f, 0.5 * f]}]})
    root.attrs["multiscales"] = [{
        "version": "0.4", "name": "ramp",
        "axes": [{"name": a, "type": "space", "unit": "micrometer"} for a in "zyx"],
        "datasets": datasets}]
    return data


def open_or_xfail(v, where):
    """v.open(where), or an expected failure where the viewer lacks the reader or the wiring."""
    try:
        return v.open(where)
    except ViewerError as e:
        if e.status == 501 or (e.status == 422 and "no multiresolution reader" in e.message):
            pytest.xfail(f"needs the OME-Zarr reader and the figure's wiring: {e.message}")
        raise


def expected_levels():
    return [[-(-SHAPE[2] // 2 ** k), -(-SHAPE[1] // 2 ** k), -(-SHAPE[0] // 2 ** k)]
            for k in range(LEVELS)]


class TestRefusals:
    def test_without_roots_paths_and_urls_are_refused_and_the_image_stays(self, viewer,
                                                                         tmp_path):
        viewer.show(np.arange(4 * 5 * 6, dtype=np.uint8).reshape(4, 5, 6))
        before = viewer.info["image"]
        with pytest.raises(ViewerError) as e:
            viewer.open(tmp_path / "img.zarr")
        assert e.value.status == 403 and "--open-roots" in e.value.message
        with pytest.raises(ViewerError) as e:
            viewer.open("http://127.0.0.1:9/img.zarr")
        assert e.value.status == 403 and "--open-urls" in e.value.message
        with pytest.raises(ViewerError) as e:
            viewer.open("ftp://127.0.0.1/img.zarr")
        assert e.value.status == 400
        assert viewer.info["image"] == before

    def test_an_in_core_image_has_one_level(self, viewer):
        img = viewer.show(np.zeros((3, 4, 5), np.uint8))
        assert img["ResolutionLevels"] == [[5, 4, 3]]
        assert viewer.level == "auto"
        viewer.level = 0
        assert viewer.level == 0 and viewer.view["level"] == 0
        viewer.set_view(zoom=0.1)
        assert viewer.level == 0, "a post without level keeps it"
        for bad in (1, -1, 0.5, "finest"):
            with pytest.raises(ViewerError) as e:
                viewer.level = bad
            assert e.value.status == 400 and "viewParams.level" in e.value.message
        viewer.level = "auto"
        viewer.capture()
        assert viewer.last_capture_complete is True


@pytest.fixture(scope="class")
def open_root(tmp_path_factory):
    """The folder figure 74 may open from; each test works in a folder of its own in it."""
    return tmp_path_factory.mktemp("open-root")


@pytest.fixture(scope="class")
def rooted(open_root):
    """Figure 74, allowed to open what lies under open_root: one viewer for the class, as a
    viewer's start costs more than the tests it serves (each test sets the level it checks)."""
    v = Viewer(figure=74, start_args=[f"--open-roots={open_root}"])
    assert v.process is not None, "figure 74 was already served: stop that viewer first"
    yield v
    v.close()


class TestOpen:
    @pytest.fixture
    def tmp_path(self, open_root, request):
        """This test's own folder under the viewer's root (in place of pytest's, in this class)."""
        here = open_root / request.node.name[:60]
        here.mkdir()
        return here

    def test_outside_the_roots_is_refused_links_resolved(self, rooted, tmp_path_factory,
                                                         tmp_path, open_root):
        elsewhere = tmp_path_factory.mktemp("elsewhere") / "img.zarr"
        elsewhere.mkdir()
        (tmp_path / "link.zarr").symlink_to(elsewhere)
        for where in (elsewhere, tmp_path / "link.zarr", open_root / ".." / elsewhere.name):
            with pytest.raises(ViewerError) as e:
                rooted.open(where)
            assert e.value.status == 403, where
        with pytest.raises(ViewerError) as e:
            rooted.open(tmp_path / "missing.zarr")
        assert e.value.status == 404

    def test_a_zarr_python_pyramid_opens_with_its_levels(self, rooted, tmp_path):
        data = write_pyramid(tmp_path / "ramp.zarr")
        img = open_or_xfail(rooted, tmp_path / "ramp.zarr")
        assert img["Dimensions"] == [SHAPE[2], SHAPE[1], SHAPE[0]]
        assert img["ResolutionLevels"] == expected_levels()
        assert img["PixelPhysicalSize"] == [0.5, 0.5, 2.0]
        assert rooted.info["image"] == img
        rooted.level = LEVELS - 1
        assert rooted.level == LEVELS - 1
        with pytest.raises(ViewerError) as e:
            rooted.level = LEVELS
        assert e.value.status == 400 and "viewParams.level" in e.value.message
        rooted.level = "auto"
        rooted.capture()
        assert rooted.last_capture_complete is True
        p = rooted.pick(400, 300)  # raw values come from level 0 whatever level is drawn
        if p["voxel"] is not None and p["inside"]:
            x, y, z = p["voxel"]
            assert p["raw"] == [int(data[z, y, x])]

    def test_a_corrupt_chunk_is_named_in_info_and_the_rest_renders(self, rooted, tmp_path):
        write_pyramid(tmp_path / "ramp.zarr")
        (tmp_path / "ramp.zarr" / "0" / "0.0.0").write_bytes(b"not a blosc chunk")
        (tmp_path / "ramp.zarr" / "0" / "1.0.0").unlink()  # missing: the fill value, no error
        open_or_xfail(rooted, tmp_path / "ramp.zarr")
        rooted.level = 0
        rooted.capture()
        assert rooted.last_capture_complete is True  # drawn from a coarser level there
        image = rooted.info["image"]
        assert image["OutOfCore"] is True
        assert "0.0.0" in image["Errors"] and "1.0.0" not in image["Errors"], image["Errors"]

    def test_an_unreadable_directory_is_refused_and_the_image_stays(self, rooted, tmp_path):
        rooted.show(np.ones((3, 4, 5), np.uint8))
        before = rooted.info["image"]
        (tmp_path / "plain").mkdir()
        with pytest.raises(ViewerError) as e:
            rooted.open(tmp_path / "plain")
        assert e.value.status == 422
        assert rooted.info["image"] == before


def test_an_http_source_served_on_loopback_opens(tmp_path):
    write_pyramid(tmp_path / "ramp.zarr")
    handler = functools.partial(http.server.SimpleHTTPRequestHandler, directory=str(tmp_path))

    class Quiet(handler.func):
        def log_message(self, *args):
            pass

    server = http.server.ThreadingHTTPServer(
        ("127.0.0.1", 0), functools.partial(Quiet, directory=str(tmp_path)))
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    v = Viewer(figure=75, start_args=["--open-urls=127.0.0.1"])  # loopback only if listed
    try:
        assert v.process is not None, "figure 75 was already served: stop that viewer first"
        img = open_or_xfail(v, f"http://127.0.0.1:{server.server_address[1]}/ramp.zarr")
        assert img["ResolutionLevels"] == expected_levels()
    finally:
        v.close()
        server.shutdown()
        server.server_close()
