import os
import pathlib

import pytest

from leversc_fiji import Viewer

ROOT = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session", autouse=True)
def leverjs():
    """The client starts this project's viewer (scripts/leverjs) when none answers."""
    os.environ["LEVERSC_LEVERJS"] = str(ROOT / "scripts" / "leverjs")
    # Headless unless a test asks for the window (the display here is a test's Xvfb).
    os.environ.setdefault("LEVERSC_HEADLESS", "1")


@pytest.fixture(scope="module")
def viewer():
    v = Viewer(figure=71)
    assert v.process is not None, "figure 71 was already served: stop that viewer first"
    yield v
    v.close()
