"""`leverjs` without a display: the same API, rendered offscreen by the CPU renderer."""

import os
import pathlib
import subprocess

import numpy as np
import pytest
import requests
from leversc import leversc

from started_viewers import wait_for_viewer

ROOT = pathlib.Path(__file__).resolve().parents[2]
FIGURE = 62
PORT = 3000 + FIGURE


@pytest.fixture
def no_display_viewer():
    env = {k: v for k, v in os.environ.items() if k != "DISPLAY"}
    proc = subprocess.Popen(
        [str(ROOT / "scripts" / "leverjs"), f"--port={PORT}", "--title=no display",
         "--size=160x120"],
        env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        yield wait_for_viewer(f"http://localhost:{PORT}", proc)
    finally:
        proc.terminate()
        proc.wait(timeout=20)


def test_without_a_display_the_cpu_renderer_serves_and_says_so(no_display_viewer):
    assert no_display_viewer["renderer"] == "cpu"
    assert no_display_viewer["title"] == "no display"
    assert no_display_viewer["image"] is None
    lsc = leversc(im=np.random.default_rng(1).random((8, 16, 20)), figNumber=FIGURE)
    frame = lsc.captureImage()
    assert frame.shape[:2] == (120, 160)
    assert frame[..., :3].max() > 0
    info = requests.get(f"http://localhost:{PORT}/info").json()
    assert info["image"]["Dimensions"] == [20, 16, 8]


def test_asking_for_gl_without_a_display_fails_clearly():
    env = {k: v for k, v in os.environ.items() if k != "DISPLAY"}
    proc = subprocess.run(
        [str(ROOT / "scripts" / "leverjs"), f"--port={PORT + 1}", "--renderer=gl"],
        env=env, capture_output=True, text=True, timeout=60)
    assert proc.returncode != 0
    assert "cannot start the gl renderer" in proc.stderr
    assert "--renderer=cpu" in proc.stderr


def test_a_port_in_use_is_a_clear_error(no_display_viewer):
    proc = subprocess.run(
        [str(ROOT / "scripts" / "leverjs"), f"--port={PORT}", "--renderer=cpu"],
        capture_output=True, text=True, timeout=60)
    assert proc.returncode == 1
    assert f"port {PORT} is in use" in proc.stderr
