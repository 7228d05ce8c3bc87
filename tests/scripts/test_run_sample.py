"""scripts/run-sample: --figure/--port pick the sample's figure; a taken port is a clear error."""

import pathlib
import socket
import subprocess

ROOT = pathlib.Path(__file__).resolve().parents[2]


def run_sample(*args, timeout=300):
    return subprocess.run(["bash", "scripts/run-sample", *args], cwd=ROOT, capture_output=True,
                          text=True, timeout=timeout)


def test_figure_picks_the_port_and_the_png_is_written(tmp_path):
    png = tmp_path / "sample.png"
    p = run_sample("--headless", "--exit", "--figure=79", f"--png={png}")
    assert p.returncode == 0, p.stdout + p.stderr
    assert "figure 79, scriptable on http://127.0.0.1:3079/" in p.stdout
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_a_taken_port_is_said_and_the_launcher_exits_instead_of_hanging(tmp_path):
    with socket.socket() as taken:
        taken.bind(("127.0.0.1", 3078))
        taken.listen()
        # with --exit, and without it (where it would otherwise serve until Ctrl-C)
        for flag, rest in (("--port=3078", ["--exit"]), ("--figure=78", [])):
            p = run_sample("--headless", flag, f"--png={tmp_path / 'x.png'}", *rest,
                           timeout=240)
            said = p.stdout + p.stderr
            assert p.returncode == 1, said
            assert "port 3078" in said and "taken" in said, said
            assert "--figure=N" in said, said
            assert "Exception in thread" not in said and "at org.leversc" not in said, said


def test_a_bad_figure_number_names_the_flag():
    p = run_sample("--headless", "--exit", "--port=80")
    assert p.returncode == 2
    assert "--port must be 3001…3099" in p.stderr
