"""Waiting for a viewer this suite (or the client under test) started."""

import time

import requests

START_S = 90  # a JVM's start on a loaded 2-core machine; a quiet one answers within 2 s


def wait_for_viewer(base, proc=None, seconds=START_S):
    """/info of the viewer at base (http://host:port) once it answers; fails where proc (the
    process that should serve it, if given) exits first, or after seconds."""
    deadline = time.monotonic() + seconds
    while True:
        if proc is not None and proc.poll() is not None:
            err = proc.stderr.read() if proc.stderr else ""
            raise AssertionError(f"the viewer exited with {proc.returncode}: {err}")
        try:
            return requests.get(base + "/info", timeout=5).json()
        except (requests.exceptions.ConnectionError, requests.exceptions.Timeout):
            pass  # not listening yet, or its first answer slow on a loaded machine
        if time.monotonic() > deadline:
            raise AssertionError(f"no viewer answered on {base} within {seconds} s")
        time.sleep(0.1)
