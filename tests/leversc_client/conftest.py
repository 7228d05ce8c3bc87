"""Fixtures: the published LEVERSC client driving our viewer, started the way the client does."""

import os
import pathlib
import signal
import time

import pytest
import requests

ROOT = pathlib.Path(__file__).resolve().parents[2]
FIGURE = 61  # port 3061, away from the figures a user may have open
PORT = 3000 + FIGURE


def _info():
    """The viewer's /info; {} where something holds the port too busy to answer; None: free."""
    try:
        return requests.get(f"http://localhost:{PORT}/info", timeout=5).json()
    except requests.exceptions.Timeout:
        return {}
    except requests.exceptions.ConnectionError:
        return None


def _stop_viewer():
    info = _info()
    if not info:
        return  # none, or none that says its pid
    os.kill(info["pid"], signal.SIGTERM)
    # The next file's tests may take the same port: wait until it is free (a stuck viewer
    # fails here, named, rather than there as "already answers").
    deadline = time.monotonic() + 60
    while _info() is not None:
        assert time.monotonic() < deadline, f"the viewer on port {PORT} did not stop"
        time.sleep(0.1)


@pytest.fixture(scope="session")
def scripts_on_path():
    """Our `leverjs` on PATH: the command the client runs when no viewer answers."""
    old = os.environ["PATH"]
    os.environ["PATH"] = str(ROOT / "scripts") + os.pathsep + old
    yield
    os.environ["PATH"] = old


@pytest.fixture(scope="session")
def viewer_port(scripts_on_path):
    if _info() is not None:
        pytest.fail(f"something already answers on port {PORT}; stop it first")
    yield PORT
    _stop_viewer()


@pytest.fixture(scope="session")
def figure(viewer_port):
    """The figure number the published client is pointed at (its viewer is stopped after)."""
    return FIGURE


@pytest.fixture(scope="session")
def url(viewer_port):
    return lambda path: f"http://localhost:{viewer_port}{path}"
