"""The figure's browser view (SPEC §8) in a real Chromium, against a real headless viewer."""

import functools
import os
import re
import subprocess
import time

import numpy as np
import pytest

from browser_fixtures import (FIGURE, ROOT, Served, canvas_pixels, page_state, png_pixels, settled,
                      start_browser, stop_browser, wait_for)

# The page draws the PNG it fetched at 1:1 into its canvas, decoded without colour conversion,
# so the canvas should equal /screenCap exactly; one 8-bit level is allowed for a decoder
# that rounds differently.
TOLERANCE = 1
VIEW_JS = ROOT / "src" / "main" / "resources" / "web" / "view.js"


@pytest.fixture(scope="module")
def window_gesture(tmp_path_factory):
    """What the window's ui.Navigation makes of the same gesture (tests/browser/WindowDrag.java).

    Compiled once for the file: run as a single-file program, each call compiled it anew (1.6
    CPU s of a call's 1.8)."""
    classes = tmp_path_factory.mktemp("window-drag")
    built = str(ROOT / "target" / "classes")
    subprocess.run(["javac", "-J-XX:TieredStopAtLevel=1", "-d", str(classes), "-cp", built,
                    str(ROOT / "tests" / "browser" / "WindowDrag.java")],
                   capture_output=True, text=True, timeout=120, check=True)

    def replay(kind, numbers):
        out = subprocess.run(["java", "-XX:TieredStopAtLevel=1", "-cp",
                              str(classes) + os.pathsep + built, "WindowDrag", kind,
                              *[repr(float(x)) for x in numbers]],
                             capture_output=True, text=True, timeout=120, check=True)
        return [float(x) for x in out.stdout.split()]
    return replay


def open_page(browser, viewer, query=""):
    browser.get(viewer.url("/" + query))
    return settled(browser)


def reset(viewer):
    viewer.post("/viewParams", {"worldRot": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1],
                                "zoom": 0, "pan": [0, 0]})


def test_the_page_shows_the_frame_that_screencap_draws_at_its_size(browser, viewer):
    reset(viewer)
    s = open_page(browser, viewer)
    w, h = s["width"], s["height"]
    assert w > 200 and h > 200, "the view fills the page beside the sidebar"
    shown = canvas_pixels(browser)
    expected = png_pixels(viewer.get(f"/screenCap?width={w}&height={h}"))
    assert shown.shape == expected.shape == (h, w, 3)
    assert expected.max() > 0, "the sample is drawn"
    diff = np.abs(shown.astype(int) - expected.astype(int))
    assert diff.max() <= TOLERANCE, f"{np.count_nonzero(diff > TOLERANCE)} pixels differ"


def test_a_drag_on_the_page_rotates_as_the_windows_drag_does(browser, viewer, window_gesture):
    from selenium.webdriver.common.action_chains import ActionChains

    reset(viewer)
    open_page(browser, viewer)
    before = viewer.get("/viewParams").json()["worldRot"]
    view = browser.find_element("id", "view")
    browser.execute_script("window.leversc.gestures.length = 0;")
    drag = ActionChains(browser, duration=0)
    drag.move_to_element_with_offset(view, -60, -20).click_and_hold()
    for dx, dy in ((15, 4), (20, 6), (25, 10), (10, 15), (5, 20)):
        drag.move_by_offset(dx, dy)
    drag.release().perform()
    s = settled(browser)
    moves = s["gestures"]
    assert len(moves) >= 5, moves
    after = viewer.get("/viewParams").json()["worldRot"]
    assert not np.allclose(after, before), "the drag rotated the view"
    # The window's own arcball (ui.Navigation.rotate) applied to the same pointer moves.
    args = list(before) + [x for m in moves for x in m]
    np.testing.assert_allclose(after, window_gesture("rotate", args), atol=1e-9)
    # The moves are the drag's: it started where the pointer was pressed and went right and down.
    w, h = moves[0][4], moves[0][5]
    assert abs(moves[0][0] - (w / 2 - 60)) <= 1 and abs(moves[0][1] - (h / 2 - 20)) <= 1
    assert abs(moves[-1][2] - (w / 2 + 15)) <= 1 and abs(moves[-1][3] - (h / 2 + 35)) <= 1


def test_shift_drag_pans_and_the_wheel_zooms_as_the_window_does(browser, viewer,
                                                                 window_gesture):
    from selenium.webdriver.common.action_chains import ActionChains
    from selenium.webdriver.common.actions.wheel_input import ScrollOrigin
    from selenium.webdriver.common.keys import Keys

    reset(viewer)
    open_page(browser, viewer)
    browser.execute_script("window.leversc.pans.length = 0; window.leversc.zooms.length = 0;")
    view = browser.find_element("id", "view")
    ActionChains(browser).scroll_from_origin(ScrollOrigin.from_element(view), 0, 100).perform()
    ActionChains(browser).scroll_from_origin(ScrollOrigin.from_element(view), 0, -300).perform()
    s = settled(browser)
    assert len(s["zooms"]) >= 2, s["zooms"]
    zoomed = viewer.get("/viewParams").json()["zoom"]
    assert zoomed != 0
    assert zoomed == pytest.approx(float(window_gesture("zoom", [0] + s["zooms"])[0]), abs=1e-12)

    drag = ActionChains(browser, duration=0).key_down(Keys.SHIFT)
    drag.move_to_element_with_offset(view, 10, 10).click_and_hold()
    for dx, dy in ((12, 3), (20, -5), (7, 9)):
        drag.move_by_offset(dx, dy)
    drag.release().key_up(Keys.SHIFT).perform()
    s = settled(browser)
    assert len(s["pans"]) >= 3, s["pans"]
    after = viewer.get("/viewParams").json()
    image = viewer.get("/info").json()["image"]
    args = image["Dimensions"] + image["PixelPhysicalSize"] + [zoomed, 0, 0] + [
        x for p in s["pans"] for x in p]
    np.testing.assert_allclose(after["pan"], window_gesture("pan", args), atol=1e-12)
    assert after["pan"][0] > 0, "dragged right: the volume follows the pointer"
    assert after["worldRot"] == [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1], "no rotation"


def test_a_level_change_on_the_page_reaches_render_params(browser, viewer):
    from selenium.webdriver.common.keys import Keys

    open_page(browser, viewer)
    before = viewer.get("/renderParams").json()[0]["dark"]
    dark = browser.find_element("css selector", '[data-channel="0"] .dark')
    dark.click()  # a click on a range input moves it to where it was clicked, as a user does
    for _ in range(5):
        dark.send_keys(Keys.ARROW_RIGHT)
    shown = float(dark.get_attribute("value"))
    assert shown != before
    wait_for(lambda: abs(viewer.get("/renderParams").json()[0]["dark"] - shown) < 1e-9,
             timeout=10, what="the page's level in /renderParams")
    settled(browser)


def test_a_change_posted_by_a_script_appears_on_the_page_within_a_second(browser, viewer):
    reset(viewer)
    open_page(browser, viewer)
    start = time.monotonic()
    viewer.post("/viewParams", {"zoom": 0.35, "clipMode": 1})

    def arrived():
        s = page_state(browser)
        clip = browser.execute_script("return document.getElementById('clip').value;")
        return s if s["view"]["zoom"] == 0.35 and clip == "1" else None

    s = wait_for(arrived, timeout=5, what="the script's change on the page")
    elapsed = time.monotonic() - start
    assert elapsed < 1.0, f"the change took {elapsed:.3f} s to reach the page"
    # ... and the page then shows that state's frame.
    version = s["version"]
    wait_for(lambda: (page_state(browser)["shown"] or {}).get("version", -1) >= version,
             timeout=30, what="the frame of the script's change")
    final = settled(browser)
    expected = png_pixels(viewer.get(f"/screenCap?width={final['width']}&height={final['height']}"))
    assert np.abs(canvas_pixels(browser).astype(int) - expected.astype(int)).max() <= TOLERANCE
    viewer.post("/viewParams", {"clipMode": 0})


def turned_about_y(degrees):
    """A worldRot (column-major 4×4) turned about y."""
    c, s = np.cos(np.radians(degrees)), np.sin(np.radians(degrees))
    return [c, 0, -s, 0, 0, 1, 0, 0, s, 0, c, 0, 0, 0, 0, 1]


def test_changes_a_script_streams_are_followed_with_previews_then_the_full_frame(browser, viewer):
    # A script animating the view while the page is open: were each change followed by a full
    # frame, every one would be outdated before it arrived and drawn at the cost of the script's
    # own previews (it made one full frame a change).
    # The page follows a push that comes within REFINE_DELAY_MS of the one before (or while a
    # frame is in flight); a longer gap is a rest, which earns a full frame. A loaded machine
    # spaces the script's rounds, so the bound counts the rests the page itself saw.
    refine_ms = float(re.search(r"REFINE_DELAY_MS = (\d+)", VIEW_JS.read_text()).group(1))

    def push_after(version):
        """(version, arrival in the page's ms) of the newest push, once newer than version."""
        v, at = browser.execute_script("return [window.leversc.version, window.leversc.pushedAt];")
        return (v, float("-inf") if at is None else at) if v > version else None

    reset(viewer)
    s = open_page(browser, viewer)
    frames, previews = s["frames"], s["previews"]
    version, at = push_after(-1)
    arrivals = [at]
    rounds = 12
    for k in range(rounds):
        viewer.post("/viewParams", {"worldRot": turned_about_y(3 * (k + 1))})
        viewer.get(f"/frame?width={s['width']}&height={s['height']}&preview=1").raise_for_status()
        version, at = wait_for(functools.partial(push_after, version),
                               what=f"the push of change {k + 1}")
        arrivals.append(at)
    final = settled(browser)
    drawn = final["frames"] - frames
    full = drawn - (final["previews"] - previews)
    rests = sum(b - a > refine_ms for a, b in zip(arrivals, arrivals[1:]))
    assert drawn >= 2 and full < drawn, f"the page followed with {drawn} frames, none a preview"
    # Each rest: the full frame of the changes before it, then at most one for the push after
    # it; and one once the last change rests. (Unloaded: one rest, before the first change.)
    gaps = [round(b - a) for a, b in zip(arrivals, arrivals[1:])]
    assert full <= 2 * rests + 1, (
        f"the page drew {full} full frames for {rounds} changes with {rests} rests"
        f" (ms between pushes: {gaps})")
    # ... and once the changes rest, the full frame of the last one, as /screenCap draws it.
    expected = png_pixels(viewer.get(f"/screenCap?width={final['width']}&height={final['height']}"))
    assert np.abs(canvas_pixels(browser).astype(int) - expected.astype(int)).max() <= TOLERANCE
    reset(viewer)


def test_a_hidden_page_asks_for_no_frames(browser, viewer):
    open_page(browser, viewer)

    def visibility(state):
        browser.execute_script(
            "Object.defineProperty(document, 'visibilityState',"
            " {value: arguments[0], configurable: true});"
            "document.dispatchEvent(new Event('visibilitychange'));", state)

    visibility("hidden")  # as when the tab goes to the background
    frames = page_state(browser)["frames"]
    viewer.post("/viewParams", {"zoom": 0.1})
    viewer.post("/viewParams", {"zoom": 0.15})
    # Events arrive in order and a visible page would have asked for a frame on the first at
    # once: once the second is in, nothing was asked for.
    s = wait_for(lambda: (lambda s: s if s["view"]["zoom"] == 0.15 else None)(page_state(browser)),
                 what="the changes to reach the hidden page")
    assert s["frames"] == frames and not s["inFlight"], "a hidden page fetched a frame"
    visibility("visible")
    wait_for(lambda: page_state(browser)["shown"]["version"] >= s["version"],
             what="the frame once visible again")


@pytest.fixture
def guarded(chromium_paths):
    v = Served(FIGURE + 1, token="page-test-secret-7f3a")
    b = start_browser(chromium_paths)
    yield v, b
    stop_browser(b)
    v.stop()


def test_without_the_token_the_page_gets_nothing_and_with_it_everything(guarded):
    viewer, browser = guarded
    browser.get(viewer.url("/"))
    message = wait_for(lambda: browser.find_element("id", "message").text, timeout=20,
                       what="the page to say it needs the token")
    assert "token" in message
    s = page_state(browser)
    assert s["frames"] == 0 and s["denied"], s
    assert browser.execute_script("return window.leversc.image;") is None
    # What the page would ask for is refused without the token (the browser's own request).
    status = browser.execute_async_script(
        "const done = arguments[0]; fetch('/frame?width=8&height=8').then(r => done(r.status));")
    assert status == 401
    # Opened once with the token: it works, and the address no longer holds it.
    s = open_page(browser, viewer, "?token=" + viewer.token)
    assert s["frames"] >= 1
    assert "token" not in browser.current_url
    assert viewer.token not in browser.execute_script("return location.href + document.referrer;")
    # A reload keeps working: the tab kept the token, not the address.
    browser.refresh()
    assert settled(browser)["frames"] >= 1
    assert viewer.token not in browser.current_url
    # The token never reaches the viewer's log.
    assert viewer.token not in viewer.log_text()
