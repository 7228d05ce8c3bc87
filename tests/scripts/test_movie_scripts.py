"""The paper's movie scripts (macro, Groovy, Python) run headless and make their movies."""

import os
import pathlib
import subprocess
import sys

import numpy as np
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
FPS = 3
FRAMES = FPS + 2 * FPS + FPS + 2 * FPS + 2 * FPS  # zoom, turn, clip sweep, turn back, slice


def run(*args, timeout=300):
    p = subprocess.run([*args], cwd=ROOT, capture_output=True, text=True, timeout=timeout)
    assert p.returncode == 0, f"{args} failed ({p.returncode}):\n{p.stdout}\n{p.stderr}"
    return p.stdout


def avi_header(path):
    data = pathlib.Path(path).read_bytes()
    assert data[:4] == b"RIFF" and data[8:12] == b"AVI "
    i = data.index(b"avih") + 8
    frames, width, height = (int.from_bytes(data[i + k:i + k + 4], "little")
                             for k in (16, 32, 36))
    return frames, width, height


def test_the_macro_makes_the_movie_and_the_same_frames_twice(tmp_path):
    movies = []
    for k in range(2):
        out = tmp_path / f"macro{k}.avi"
        text = run("bash", "scripts/run-script", "scripts/paper_movie.ijm",
                   f"out={out} fps={FPS} width=96 height=72")
        assert f"{FRAMES} frames of 96x72" in text
        assert avi_header(out) == (FRAMES, 96, 72)
        movies.append(out.read_bytes())
    assert movies[0] == movies[1]


def test_the_groovy_script_makes_the_movie_and_the_same_frames_twice(tmp_path):
    movies = []
    for k in range(2):
        out = tmp_path / f"groovy{k}.avi"
        run("bash", "scripts/run-script", "scripts/paper_movie.groovy", f"output={out}",
            f"fps={FPS}", "width=96", "height=72")
        assert avi_header(out) == (FRAMES, 96, 72)
        movies.append(out.read_bytes())
    assert movies[0] == movies[1]


def test_the_python_script_makes_mp4_and_tiff_movies(tmp_path):
    import imageio.v2 as imageio
    from leversc_fiji import read_tiff

    env = dict(os.environ, LEVERSC_LEVERJS=str(ROOT / "scripts" / "leverjs"),
               LEVERSC_HEADLESS="1")  # as before: no window on the test display
    mp4 = tmp_path / "paper.mp4"
    subprocess.run([sys.executable, "scripts/paper_movie.py", f"--out={mp4}", f"--fps={FPS}",
                    "--size=96x72", "--figure=73"], cwd=ROOT, env=env, check=True, timeout=300)
    import imageio_ffmpeg
    assert imageio_ffmpeg.count_frames_and_secs(str(mp4))[0] == FRAMES
    assert imageio.get_reader(str(mp4)).get_data(0).shape[:2] == (72, 96)
    stacks = []
    for k in range(2):
        tif = tmp_path / f"paper{k}.tif"
        subprocess.run([sys.executable, "scripts/paper_movie.py", f"--out={tif}",
                        f"--fps={FPS}", "--size=96x72", "--figure=73"], cwd=ROOT, env=env,
                       check=True, timeout=300)
        stacks.append(read_tiff(tif))
    assert len(stacks[0]) == FRAMES
    assert all(np.array_equal(a, b) for a, b in zip(*stacks)), "same parameters, same frames"
    distinct = [not np.array_equal(a, b) for a, b in zip(stacks[0], stacks[0][1:])]
    assert sum(distinct) >= FRAMES - 3, "the movie moves"


def test_macro_errors_stop_the_macro_with_the_viewers_message(tmp_path):
    macro = tmp_path / "bad.ijm"
    macro.write_text('setBatchMode(true);\nrun("Leversc Viewer");\n'
                     'Ext.leverscSetValue("viewParams", "zoom", "5");\nprint("not reached");\n')
    p = subprocess.run(["bash", "scripts/run-script", str(macro)], cwd=ROOT,
                       capture_output=True, text=True, timeout=300)
    assert p.returncode == 1
    assert "viewParams.zoom" in p.stdout + p.stderr
    assert "not reached" not in p.stdout


def test_a_macro_error_is_printed_and_the_run_fails_instead_of_hanging(tmp_path):
    macro = tmp_path / "typo.ijm"
    macro.write_text('print("started");\nx = noSuchFunction(3);\nprint("not reached");\n')
    p = subprocess.run(["bash", "scripts/run-script", str(macro)], cwd=ROOT,
                       capture_output=True, text=True, timeout=120)
    assert p.returncode == 1, p.stdout + p.stderr
    assert "Undefined identifier in line 2" in p.stderr
    assert "noSuchFunction" in p.stderr
    assert "started" in p.stdout and "not reached" not in p.stdout


def test_a_dialog_nobody_can_answer_ends_the_run(tmp_path):
    macro = tmp_path / "ask.ijm"
    macro.write_text('Dialog.create("Pick one");\nDialog.addNumber("size", 3);\n'
                     'Dialog.show();\nprint("not reached");\n')
    p = subprocess.run(["bash", "scripts/run-script", str(macro)], cwd=ROOT,
                       capture_output=True, text=True, timeout=120)
    assert p.returncode == 1, p.stdout + p.stderr
    assert '"Pick one"' in p.stderr
    assert "not reached" not in p.stdout


def test_macro_channels_count_from_one_and_zero_is_refused(tmp_path):
    macro = tmp_path / "zero.ijm"
    macro.write_text('setBatchMode(true);\nrun("Leversc Viewer");\n'
                     'Ext.leverscSetChannel(0, "alpha", "0.5");\nprint("not reached");\n')
    p = subprocess.run(["bash", "scripts/run-script", str(macro)], cwd=ROOT,
                       capture_output=True, text=True, timeout=300)
    assert p.returncode == 1
    assert "macros number channels 1…2" in p.stdout + p.stderr
    assert "not reached" not in p.stdout


def test_macro_params_snapshots_round_trip(tmp_path):
    saved = tmp_path / "view.json"
    macro = tmp_path / "snap.ijm"
    macro.write_text(f'''setBatchMode(true);
run("Leversc Viewer");
Ext.leverscSet("viewParams", "{{\\"zoom\\": 0.25, \\"clipMode\\": 2}}");
Ext.leverscSetChannel(2, "alpha", "0.5");
Ext.leverscSetValue("viewParams", "renderMode", "mip");
Ext.leverscSaveParams("{saved}");
Ext.leverscSet("viewParams", "{{\\"zoom\\": 0, \\"clipMode\\": 0}}");
Ext.leverscSetValue("viewParams", "renderMode", "composite");
Ext.leverscLoadParams("{saved}");
print("zoom=" + Ext.leverscGetValue("viewParams", "zoom") + " clip="
  + Ext.leverscGetValue("viewParams", "clipMode") + " mode="
  + Ext.leverscGetValue("viewParams", "renderMode"));
print("render=" + Ext.leverscGet("renderParams"));
print("pick=" + Ext.leverscPick(400, 300));
''')
    text = run("bash", "scripts/run-script", str(macro))
    assert "zoom=0.25 clip=2 mode=mip" in text
    assert '"alpha":0.5' in text
    assert '"time":0' in text and '"raw":[' in text


def test_the_imglib2_groovy_example_captures_a_frame(tmp_path):
    from PIL import Image

    out = tmp_path / "frame.png"
    text = run("bash", "scripts/run-script", "--no-sample", "scripts/imglib2_example.groovy",
               f"output={out}")
    assert "view: 0.3, channels: 2" in text
    frame = np.asarray(Image.open(out).convert("RGB"))
    assert frame.shape == (150, 200, 3)
    assert (frame[..., 0] > 200).sum() > 100, "the orange ball shows"
