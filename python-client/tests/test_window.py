"""Viewer() under a display opens the viewer window (SPEC §9); headless=True opens none."""

import re
import shutil
import subprocess

import numpy as np
import pytest

from leversc_fiji import IgnoredFieldsWarning, Viewer, display_reachable

needs_display = pytest.mark.skipif(not display_reachable(), reason="no X display answers")


def x_window_titles():
    """The names of every window the X server holds (xwininfo from Debian's x11-utils)."""
    if shutil.which("xwininfo") is None:
        pytest.fail("xwininfo is missing: bash scripts/setup-system installs x11-utils")
    tree = subprocess.run(["xwininfo", "-root", "-tree"], capture_output=True, text=True,
                          check=True).stdout
    return re.findall(r'^\s*0x[0-9a-f]+ "([^"]*)"', tree, re.MULTILINE)


@pytest.fixture
def windowed_default(monkeypatch):
    """What a user's shell has: a display, and nothing asking for headless."""
    monkeypatch.delenv("LEVERSC_HEADLESS", raising=False)


@needs_display
def test_viewer_under_a_display_opens_the_window(windowed_default):
    with Viewer(figure=76) as v:
        assert v.process is not None, "figure 76 was already served: stop that viewer first"
        assert not v.headless
        assert v.info["window"] is True
        assert "figure 76" in x_window_titles()
        img = v.show(np.arange(8 * 16 * 16, dtype=np.uint16).reshape(8, 16, 16))
        assert img["NumberOfChannels"] == 1
        v.wait_for_draw()
        assert v.capture().shape[2] == 3
        assert v.info["window"] is True
        assert "figure 76" in x_window_titles()


@needs_display
def test_headless_true_opens_no_window(windowed_default):
    with Viewer(figure=77, headless=True) as v:
        assert v.process is not None, "figure 77 was already served: stop that viewer first"
        assert v.info["window"] is False
        v.show(np.zeros((4, 8, 8), np.uint8))
        v.wait_for_draw()
        assert not [t for t in x_window_titles() if t.startswith("figure 77")]
        # unknown fields are accepted, and the client says which were ignored (SPEC §5)
        with pytest.warns(IgnoredFieldsWarning, match="zom"):
            v.set_view(zoom=0.3, zom=0.5)
        assert v.view["zoom"] == 0.3


def test_no_display_or_leversc_headless_means_headless(monkeypatch):
    monkeypatch.delenv("LEVERSC_HEADLESS", raising=False)
    monkeypatch.setenv("DISPLAY", ":9731")  # nothing listens there
    assert not display_reachable()
    assert Viewer(figure=70, start=False).headless
    monkeypatch.setenv("DISPLAY", "")
    assert Viewer(figure=70, start=False).headless
    monkeypatch.setenv("LEVERSC_HEADLESS", "1")
    assert Viewer(figure=70, start=False).headless
