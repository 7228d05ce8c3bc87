"""The Fiji plugin jar: relocated, carrying only what Fiji lacks, and working on Fiji's libraries."""

import glob
import os
import pathlib
import subprocess
import time
import zipfile

import numpy as np
import pytest
import requests
from leversc import leversc

ROOT = pathlib.Path(__file__).resolve().parents[2]
FIGURE = 64
PORT = 3000 + FIGURE


def plugin_jar():
    jars = [j for j in glob.glob(str(ROOT / "target" / "leversc-fiji-*.jar"))
            if not os.path.basename(j).startswith("original-")]
    if not jars:
        pytest.fail("no plugin jar in target/: the test command builds it with `mvn package`")
    return jars[0]


def test_the_jar_bundles_only_what_fiji_lacks_and_relocates_it():
    names = zipfile.ZipFile(plugin_jar()).namelist()
    for foreign in ("io/javalin/", "org/eclipse/jetty/", "kotlin/", "jakarta/", "javax/"):
        assert not any(n.startswith(foreign) for n in names), f"unrelocated {foreign}"
    for provided in ("ij/", "org/scijava/", "net/imglib2/", "com/jogamp/", "jogamp/",
                     "com/fasterxml/", "org/slf4j/"):
        assert not any(n.startswith(provided) for n in names), f"bundles Fiji's {provided}"
    assert any(n.startswith("org/leversc/fiji/shaded/javalin/") for n in names)
    index = zipfile.ZipFile(plugin_jar()).read("META-INF/json/org.scijava.plugin.Plugin")
    assert b'"menuPath":"Plugins>Leversc Viewer"' in index
    assert b"DefaultLeverscService" in index
    assert "shaders/raycast/raycast.frag" in names


def test_the_jar_serves_on_fijis_libraries_alone():
    provided = (ROOT / "target" / "provided-classpath.txt").read_text().strip()
    env = {k: v for k, v in os.environ.items() if k != "DISPLAY"}
    proc = subprocess.Popen(
        ["java", "-cp", plugin_jar() + os.pathsep + provided,
         "org.leversc.fiji.launcher.Leverjs", f"--port={PORT}", "--size=96x64"],
        env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        deadline = time.time() + 30
        while True:
            try:
                info = requests.get(f"http://localhost:{PORT}/info", timeout=1).json()
                break
            except (requests.exceptions.ConnectionError, requests.exceptions.Timeout):
                # not up yet, or its first answer slow on a loaded machine
                assert proc.poll() is None, proc.stderr.read()
                assert time.time() < deadline, "the jar's viewer did not answer"
                time.sleep(0.2)
        assert info["renderer"] == "cpu"
        lsc = leversc(im=np.arange(6 * 8 * 10, dtype=np.float32).reshape(6, 8, 10),
                      figNumber=FIGURE)
        assert lsc.captureImage().shape[:2] == (64, 96)
        assert requests.get(f"http://localhost:{PORT}/info").json()["image"]["Dimensions"] \
            == [10, 8, 6]
    finally:
        proc.terminate()
        proc.wait(timeout=20)
