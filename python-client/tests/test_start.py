"""How the client starts a viewer: what it says where the viewer exits, however much it wrote."""

import pytest

from leversc_fiji import Viewer, ViewerError

FIGURE = 69  # nothing serves it: the stand-in exits before it would


def test_a_viewer_that_writes_much_and_exits_is_reported_with_its_last_words(tmp_path,
                                                                             monkeypatch):
    # More than a pipe holds (64 KiB), then the reason: unread, the writes would block and the
    # client would wait out its timeout instead of reporting the exit.
    stand_in = tmp_path / "leverjs"
    stand_in.write_text("#!/bin/sh\n"
                        "i=0; while [ $i -lt 3000 ]; do echo \"warning $i: $*\" >&2; i=$((i+1)); done\n"
                        "echo 'leverjs: cannot start: no such renderer' >&2\n"
                        "exit 3\n")
    stand_in.chmod(0o755)
    monkeypatch.setenv("LEVERSC_LEVERJS", str(stand_in))
    with pytest.raises(ViewerError) as e:
        Viewer(figure=FIGURE, timeout=30, headless=True)
    message = str(e.value)
    assert "exited (3)" in message and "no such renderer" in message, message
    assert "warning 2999" in message and "warning 100:" not in message, "only the last lines"
