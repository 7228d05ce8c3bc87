"""Fixtures and helpers of the browser view's tests: a headless viewer with the built-in sample,
and Debian's Chromium driven by WebDriver (scripts/setup-system installs both; tests/requirements.txt brings selenium).

Without Chromium or its driver the tests are skipped, unless LEVERSC_REQUIRE_BROWSER=1 (set by
scripts/test) makes that a failure. Everything stays on 127.0.0.1: the browser is started with
the flags that keep it from calling out.
"""

import base64
import io
import os
import pathlib
import shutil
import subprocess
import tempfile
import time

import imageio.v3 as iio
import numpy as np
import pytest
import requests

ROOT = pathlib.Path(__file__).resolve().parents[2]
CHROMIUM = os.environ.get("LEVERSC_CHROMIUM", "/usr/bin/chromium")
CHROMEDRIVER = os.environ.get("LEVERSC_CHROMEDRIVER", "/usr/bin/chromedriver")
FIGURE = 66  # port 3066, away from the figures a user may have open and the other suites'


class Served:
    """A viewer process started for a test, with its log and address."""

    def __init__(self, figure, token=None, extra=()):
        self.port = 3000 + figure
        self.token = token
        try:
            requests.get(f"http://127.0.0.1:{self.port}/info", timeout=2)
            raise AssertionError(f"something already answers on port {self.port}; stop it first")
        except requests.exceptions.ConnectionError:
            pass  # free, as it should be
        self.log = tempfile.NamedTemporaryFile(prefix="leverjs-", suffix=".log", delete=False)
        env = dict(os.environ)
        env.pop("LEVERSC_TOKEN", None)
        if token:
            env["LEVERSC_TOKEN"] = token
        self.proc = subprocess.Popen(
            [str(ROOT / "scripts" / "leverjs"), f"--port={self.port}", f"--title=figure {figure}",
             "--headless", "--sample", *extra],
            env=env, stdin=subprocess.DEVNULL, stdout=self.log, stderr=subprocess.STDOUT)
        self.session = requests.Session()
        if token:
            self.session.headers["Authorization"] = f"Bearer {token}"
        deadline = time.time() + 90
        while True:
            if self.proc.poll() is not None:
                raise AssertionError(f"leverjs exited with {self.proc.returncode}: {self.log_text()}")
            try:
                info = self.get("/info").json()
                if info.get("image"):
                    break
            except requests.exceptions.ConnectionError:
                pass
            if time.time() > deadline:
                raise AssertionError("the viewer did not show its sample: " + self.log_text())
            time.sleep(0.2)

    def url(self, path):
        return f"http://127.0.0.1:{self.port}{path}"

    def get(self, path, **kw):
        return self.session.get(self.url(path), timeout=60, **kw)

    def post(self, path, value):
        r = self.session.post(self.url(path), json=value, timeout=60)
        r.raise_for_status()
        return r.json()

    def log_text(self):
        return pathlib.Path(self.log.name).read_text(errors="replace")

    def stop(self):
        self.proc.terminate()
        try:
            self.proc.wait(timeout=20)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()
        self.session.close()
        self.log.close()
        os.unlink(self.log.name)


@pytest.fixture(scope="session")
def chromium_paths():
    missing = [p for p in (CHROMIUM, CHROMEDRIVER) if not shutil.which(p)]
    if missing:
        message = f"{', '.join(missing)} missing: bash scripts/setup-system installs them"
        if os.environ.get("LEVERSC_REQUIRE_BROWSER") == "1":
            pytest.fail(message)
        pytest.skip(message)
    return CHROMIUM, CHROMEDRIVER


def start_browser(paths, width=800, height=600):
    """Headless Chromium through its WebDriver, in a fresh profile, talking to no one."""
    os.environ["SE_AVOID_STATS"] = "true"  # selenium would report usage otherwise
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service

    chromium, driver = paths
    profile = tempfile.mkdtemp(prefix="leversc-chromium-")
    options = webdriver.ChromeOptions()
    options.binary_location = chromium
    for flag in ("--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                 "--disable-background-networking", "--disable-component-update",
                 "--disable-sync", "--disable-dev-shm-usage", "--force-device-scale-factor=1",
                 f"--window-size={width},{height}", f"--user-data-dir={profile}"):
        options.add_argument(flag)
    browser = webdriver.Chrome(service=Service(executable_path=driver), options=options)
    browser.set_script_timeout(30)
    browser._leversc_profile = profile
    return browser


def stop_browser(browser):
    browser.quit()
    shutil.rmtree(browser._leversc_profile, ignore_errors=True)


@pytest.fixture(scope="session")
def viewer():
    v = Served(FIGURE)
    yield v
    v.stop()


@pytest.fixture(scope="session")
def browser(chromium_paths):
    b = start_browser(chromium_paths)
    yield b
    stop_browser(b)


def wait_for(condition, timeout=30, interval=0.02, what="condition"):
    """Polls until condition() is truthy; returns its value."""
    deadline = time.time() + timeout
    while True:
        value = condition()
        if value:
            return value
        if time.time() > deadline:
            raise AssertionError(f"timed out after {timeout} s waiting for {what}")
        time.sleep(interval)


def page_state(browser):
    """What the page knows: its state version, the frame on its canvas, its POSTs in flight."""
    return browser.execute_script(
        "const s = window.leversc; return s && {version: s.version, shown: s.shown,"
        " frames: s.frames, previews: s.previews, posting: s.posting, denied: s.denied,"
        " live: s.live, view: s.view, gestures: s.gestures, interacting: s.interacting,"
        " following: s.following,"
        " pans: s.pans, zooms: s.zooms,"
        " inFlight: s.inFlight, width: document.getElementById('frame').width,"
        " height: document.getElementById('frame').height,"
        " message: document.getElementById('message').textContent};")


def settled(browser, timeout=60):
    """The page's state once its last frame is the full one of the newest state it heard."""
    last = {}

    def done():
        s = last["state"] = page_state(browser)
        ok = (s and s["live"] and s["posting"] == 0 and not s["interacting"] and not s["inFlight"]
              and s["shown"] and not s["shown"]["preview"] and s["shown"]["version"] >= s["version"]
              and s["shown"]["width"] == s["width"])
        return s if ok else None
    try:
        return wait_for(done, timeout=timeout, what="the page's full frame")
    except AssertionError as e:
        raise AssertionError(f"{e}; the page: {last.get('state')}") from None


def canvas_pixels(browser):
    """The page's canvas as H×W×3 uint8."""
    url = browser.execute_script("return document.getElementById('frame').toDataURL('image/png');")
    data = base64.b64decode(url.split(",", 1)[1])
    return iio.imread(io.BytesIO(data))[..., :3]


def png_pixels(response):
    assert response.status_code == 200, response.text
    return np.asarray(iio.imread(io.BytesIO(response.content)))[..., :3]
