"""The MATLAB/Octave client (matlab-client/) and scripts/paper_movie.m, run in GNU Octave.

Each Octave suite prints one line per case and closes with 'N passed, N failed'; the viewer
suites start their own headless viewers with the client (leverjs from scripts/ on PATH).
"""

import os
import pathlib
import re
import shutil
import subprocess

import numpy as np
import pytest
import requests

ROOT = pathlib.Path(__file__).resolve().parents[2]
VIEWER_FIGURE, TOKEN_FIGURE, MOVIE_FIGURE = 81, 82, 83
MOVIE_FRAMES = 10 + 50 + 20 + 50 + 20  # zoom, turn, behind-plane sweep, turn back, slice


def answers(figure):
    try:
        requests.get(f"http://localhost:{3000 + figure}/info", timeout=1)
        return True
    except requests.exceptions.Timeout:
        return True  # something listens there, slow to answer on a loaded machine
    except requests.exceptions.ConnectionError:
        return False


@pytest.fixture(scope="module")
def octave():
    exe = shutil.which("octave")
    if exe is None:
        pytest.fail("octave is not installed: run scripts/setup-octave")
    env = dict(os.environ, PATH=str(ROOT / "scripts") + os.pathsep + os.environ["PATH"])
    env.pop("LEVERSC_TOKEN", None)
    env.pop("LEVERSC_LEVERJS", None)

    def run(code, timeout=300):
        p = subprocess.run([exe, "--no-gui", "--no-init-file", "--quiet", "--eval", code],
                           cwd=ROOT, env=env, capture_output=True, text=True, timeout=timeout)
        return p.returncode, p.stdout, p.stderr

    return run


def refuse_taken(*figures):
    # Each test checks only its own figures: conftest.py runs this file's tests as groups of
    # their own, so another worker may be running this file's other tests on the other figures.
    for figure in figures:
        if answers(figure):
            pytest.fail(f"something already answers on port {3000 + figure}; stop it first")


def run_suite(octave, call, expected_cases):
    code, out, err = octave(f"addpath('matlab-client/tests'); exit({call} > 0)")
    summary = re.findall(r"^(\d+) passed, (\d+) failed$", out, re.M)
    assert summary, f"no summary line:\n{out}\n{err}"
    passed, failed = map(int, summary[-1])
    assert failed == 0 and code == 0, f"{failed} failed (exit {code}):\n{out}\n{err}"
    assert passed == expected_cases, f"{passed} cases ran, {expected_cases} expected:\n{out}"


def test_the_upload_encoding_matches_the_spec_and_the_original_client(octave):
    run_suite(octave, "leversc_offline_tests('src/test/resources/lbin')", 10)


def test_the_client_drives_a_real_viewer(octave):
    refuse_taken(VIEWER_FIGURE, TOKEN_FIGURE)
    try:
        run_suite(octave, f"leversc_viewer_tests({VIEWER_FIGURE}, {TOKEN_FIGURE})", 12)
    finally:
        for figure in (VIEWER_FIGURE, TOKEN_FIGURE):
            assert not answers(figure), f"the suite left a viewer on figure {figure}"


def test_the_paper_movie_twice_gives_the_same_frames(octave, tmp_path):
    import imageio.v2 as imageio

    refuse_taken(MOVIE_FIGURE)
    runs = []
    for k in range(2):
        out = tmp_path / f"movie{k}"
        code, text, err = octave(
            f"addpath('scripts'); paper_movie('{out}', {MOVIE_FIGURE}, [96 72]);")
        assert code == 0, f"paper_movie failed ({code}):\n{text}\n{err}"
        assert f"wrote {MOVIE_FRAMES} frames of 96x72" in text
        assert not answers(MOVIE_FIGURE), "paper_movie left its viewer running"
        files = sorted(out.glob("frame_*.png"))
        assert len(files) == MOVIE_FRAMES
        runs.append([imageio.imread(f) for f in files])
    assert all(f.shape == (72, 96, 3) and f.dtype == np.uint8 for f in runs[0])
    assert all(np.array_equal(a, b) for a, b in zip(*runs)), "same script, same frames"
    distinct = [not np.array_equal(a, b) for a, b in zip(runs[0], runs[0][1:])]
    assert sum(distinct) >= MOVIE_FRAMES - 10, "the movie moves"
    assert all(f.any() for f in runs[0][:130]), "the volume is in view until the slice sweep"
