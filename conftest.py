"""Machine-wide rules for the Python tests.

Groups for parallel runs (scripts/test runs two workers, pytest-xdist's `--dist loadgroup`): a
group runs on one worker in file order. Each file is a group, as its fixtures may hold a viewer
or a browser for the whole file; the client's suite (python-client/tests) is one, its modules
taking turns on figure 71. The movie scripts' and Octave tests start everything they use
themselves and are the longest files: each of their tests is a group, so they spread over both
workers. (run-sample's tests stay together: each run may build, and two builds at once would
write the same classes.)
No two groups use one figure number (see DEVELOPERS.md), so any two can run at once; a file split
into groups checks each figure it needs in the test that uses it, never for the whole file.

The figures are fixed numbers (the published LEVERSC client finds its viewer at port 3000 + its
figure), so two runs on one machine would take each other's ports: a run holds a lock for its
whole session, and a second run waits for it instead of failing on a taken port.
"""

import fcntl
import os
import sys
import tempfile

import pytest

_lock = None


def pytest_configure(config):
    global _lock
    if hasattr(config, "workerinput"):
        return  # an xdist worker: the run that started it holds the lock
    _lock = open(os.path.join(tempfile.gettempdir(), "leversc-python-tests.lock"), "w")
    try:
        fcntl.flock(_lock, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        sys.stderr.write("waiting for another run of the Python tests on this machine to end"
                         " (they use the same figure numbers)\n")
        fcntl.flock(_lock, fcntl.LOCK_EX)


def pytest_collection_modifyitems(config, items):
    for item in items:
        rel = item.path.relative_to(config.rootpath)
        if rel.parts[0] == "python-client":
            group = "python-client"
        elif rel.as_posix() in ("tests/scripts/test_movie_scripts.py",
                                "tests/matlab/test_octave_client.py"):
            group = item.nodeid
        else:
            group = rel.as_posix()
        item.add_marker(pytest.mark.xdist_group(group))
