"""The plugin jar reads OME-Zarr on Fiji's libraries alone: zstd-jni bundled as it is (its native
library loads from the jar), LZ4 relocated, every codec of the zarr-python fixtures decoded."""

import os
import pathlib
import subprocess
import sys
import zipfile

import numpy as np
import zarr

from test_plugin_jar import ROOT, plugin_jar

sys.path.insert(0, str(ROOT / "tests" / "zarr"))
import write_fixtures  # noqa: E402


def test_the_jar_bundles_zstd_jni_unrelocated_and_lz4_relocated():
    names = zipfile.ZipFile(plugin_jar()).namelist()
    assert "com/github/luben/zstd/Zstd.class" in names
    assert any(n.startswith("linux/amd64/libzstd-jni") for n in names)
    assert not any(n.startswith("net/jpountz/") for n in names), "unrelocated LZ4"
    assert any(n.startswith("org/leversc/fiji/shaded/lz4/lz4/") for n in names)
    assert not any(n.endswith("liblz4-java.so") for n in names), "LZ4's unused JNI libraries"


def test_the_jar_decodes_every_codec_on_fijis_libraries_alone(tmp_path):
    write_fixtures.main(str(tmp_path))
    names = [f[0] for f in write_fixtures.FIXTURES] + ["plain-array"]
    provided = (ROOT / "target" / "provided-classpath.txt").read_text().strip()
    out = subprocess.run(
        ["java", "-cp", plugin_jar() + os.pathsep + provided,
         str(ROOT / "tests" / "zarr" / "ReadZarr.java")] + [str(tmp_path / n) for n in names],
        capture_output=True, text=True, timeout=240)
    assert out.returncode == 0, out.stderr
    lines = out.stdout.strip().splitlines()
    assert len(lines) == len(names)
    for name, line in zip(names, lines):
        path, levels, x, y, z, total = line.rsplit(" ", 5)
        group = zarr.open(str(tmp_path / name), mode="r")
        arr = group if isinstance(group, zarr.Array) else group["0"]
        axes = next((f[2] for f in write_fixtures.FIXTURES if f[0] == name), "zyx")
        index = tuple(0 if a in "tc" else slice(None) for a in axes)
        data = np.asarray(arr[index], dtype=np.float64)
        assert float(total) == data.sum(), name
        spatial = [s for a, s in zip(axes, arr.shape) if a in "zyx"]
        assert [int(z), int(y), int(x)][-len(spatial):] == spatial, name
