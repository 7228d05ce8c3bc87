"""Keyframe movies as the window saves them, rendered from Python with the window's
interpolation."""

import json
import math

import numpy as np
import pytest

from leversc_fiji import frame_count, keyframe_params, load_keyframes, read_tiff
from test_client import blobs


def rot_y(deg):
    a = math.radians(deg)
    m = np.eye(4)
    m[0, 0], m[0, 2], m[2, 0], m[2, 2] = math.cos(a), math.sin(a), -math.sin(a), math.cos(a)
    return m.ravel(order="F").tolist()


def angle_y(world_rot):
    r = np.asarray(world_rot).reshape(4, 4, order="F")
    return math.degrees(math.atan2(-r[2, 0], r[0, 0]))


def movie(fps=10):
    view = {"zoom": 0.0, "pan": [0.0, 0.0], "clipMode": 0}
    return {"fps": fps, "keyframes": [
        {"seconds": 2, "viewParams": dict(view, worldRot=rot_y(0)),
         "renderParams": [{"dark": 0.0, "bright": 1.0}]},
        {"seconds": 1, "viewParams": dict(view, worldRot=rot_y(90), zoom=0.4, clipMode=2),
         "renderParams": [{"dark": 0.2, "bright": 1.0}]},
        {"seconds": 1, "viewParams": dict(view, worldRot=rot_y(90), zoom=0.4, clipMode=2),
         "renderParams": [{"dark": 0.2, "bright": 1.0}]}]}


def test_frames_interpolate_as_the_window_does():
    m = load_keyframes(movie())
    assert frame_count(m) == 31
    view, render = keyframe_params(m, 5)  # 0.5 s: a quarter of the first transition
    assert angle_y(view["worldRot"]) == pytest.approx(22.5)
    assert view["zoom"] == pytest.approx(0.1)
    assert view["clipMode"] == 0, "discrete fields switch at the next keyframe"
    assert render[0]["dark"] == pytest.approx(0.05)
    assert angle_y(keyframe_params(m, 20)[0]["worldRot"]) == pytest.approx(90)
    assert keyframe_params(m, 30)[0] == m["keyframes"][2]["viewParams"]
    with pytest.raises(IndexError):
        keyframe_params(m, 31)


def test_bad_movies_are_refused_naming_the_field():
    with pytest.raises(ValueError, match="fps"):
        load_keyframes({"fps": 0, "keyframes": [{"seconds": 1}]})
    with pytest.raises(ValueError, match=r"keyframes\[0\].seconds"):
        load_keyframes(json.dumps({"fps": 5, "keyframes": [{"seconds": -1}]}))


def test_a_saved_keyframe_movie_renders_from_its_first_to_its_last_keyframe(viewer, tmp_path):
    viewer.show(blobs(c=2, seed=7), axes="czyx")
    m = movie(fps=4)
    m["keyframes"] = m["keyframes"][:2]
    m["keyframes"][0]["seconds"] = 1
    path = tmp_path / "keys.json"
    path.write_text(json.dumps(m))
    before = viewer.view
    tif = viewer.render_keyframes(str(path), str(tmp_path / "keys.tif"), width=48, height=36)
    frames = read_tiff(tif)
    assert len(frames) == 5
    assert viewer.view == before, "the view is restored"
    for index, key in ((0, 0), (4, 1)):
        viewer.view = m["keyframes"][key]["viewParams"]
        viewer.render = m["keyframes"][key]["renderParams"]
        assert np.array_equal(frames[index], viewer.capture(48, 36)), f"keyframe {key}"
    assert not np.array_equal(frames[0], frames[2])
