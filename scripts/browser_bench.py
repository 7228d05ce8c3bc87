"""The browser view's benchmark and README screenshot (run by scripts/bench-browser).

Starts a headless viewer with the built-in sample and Debian's Chromium headless, sizes the
page so that its view is WIDTHxHEIGHT device pixels, drags across the view for a few seconds
(pointer moves every 16 ms, as a mouse reports them) and counts the previews the page showed,
then the time to the refined frame after the release. Writes a Markdown section, spliced into
docs/BENCHMARKS.md between its markers, and optionally a screenshot of the page.
"""

import argparse
import math
import pathlib
import re
import sys
import time

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests" / "browser"))

from browser_fixtures import (CHROMEDRIVER, CHROMIUM, Served, page_state, settled,  # noqa: E402
                              start_browser, stop_browser, wait_for)

BEGIN = "<!-- browser-view benchmark: written by scripts/bench-browser -->"
END = "<!-- /browser-view benchmark -->"


def size_view(browser, width, height):
    """Resizes the window until the page's view is width×height CSS pixels."""
    for _ in range(5):
        w, h = browser.execute_script(
            "const v = document.getElementById('view'); return [v.clientWidth, v.clientHeight];")
        if (w, h) == (width, height):
            return
        win = browser.get_window_size()
        browser.set_window_size(win["width"] + width - w, win["height"] + height - h)
    raise AssertionError(f"the view is {w}×{h}, not {width}×{height}")


def drag(browser, seconds, step_ms=16):
    """A circular drag around the view's centre; returns (moves, seconds taken)."""
    from selenium.webdriver.common.actions.action_builder import ActionBuilder
    from selenium.webdriver.common.actions.mouse_button import MouseButton

    view = browser.find_element("id", "view")
    moves = int(seconds * 1000 / step_ms)
    actions = ActionBuilder(browser, duration=step_ms)
    pointer = actions.pointer_action
    pointer.move_to(view, 0, 0)
    pointer.pointer_down(MouseButton.LEFT)
    for k in range(1, moves + 1):
        a = 2 * math.pi * k / 90
        pointer.move_to(view, int(120 * math.cos(a)) - 120 + k % 2, int(80 * math.sin(a)))
    start = time.monotonic()
    actions.perform()
    taken = time.monotonic() - start
    return moves, taken, start


def turned(degrees, axis):
    """worldRot (16 numbers, column-major) of a rotation about an axis."""
    import numpy as np
    a = np.asarray(axis, float) / np.linalg.norm(axis)
    t = np.radians(degrees)
    k = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    r = np.eye(4)
    r[:3, :3] = np.eye(3) + np.sin(t) * k + (1 - np.cos(t)) * k @ k
    return r.flatten(order="F").tolist()


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--size", default="800x600")
    ap.add_argument("--seconds", type=float, default=6)
    ap.add_argument("--out", default=str(ROOT / "docs" / "BENCHMARKS.md"))
    ap.add_argument("--screenshot", default=None, help="also write a PNG of the page")
    args = ap.parse_args()
    width, height = (int(x) for x in args.size.split("x"))

    viewer = Served(66)
    browser = start_browser((CHROMIUM, CHROMEDRIVER), width + 260, height + 80)
    try:
        info = viewer.get("/info").json()
        browser.get(viewer.url("/"))
        size_view(browser, width, height)
        settled(browser)
        from selenium.webdriver.common.actions.action_builder import ActionBuilder
        from selenium.webdriver.common.actions.mouse_button import MouseButton
        before = page_state(browser)
        moves, taken, _ = drag(browser, args.seconds)
        during = page_state(browser)
        release = time.monotonic()
        actions = ActionBuilder(browser)
        actions.pointer_action.pointer_up(MouseButton.LEFT)
        actions.perform()
        s = settled(browser)
        refined = time.monotonic() - release
        previews = during["previews"] - before["previews"]
        frames = during["frames"] - before["frames"]
        rate = previews / taken
        image = info["image"]
        dims = "×".join(str(d) for d in image["Dimensions"])
        lines = [
            BEGIN,
            "## The browser view: a drag in Chromium",
            "",
            f"`bash scripts/bench-browser` (headless Chromium {browser.capabilities.get('browserVersion', '')}"
            f" and the viewer on one machine, over loopback; renderer `{info['renderer']}`): the built-in"
            f" sample ({dims}, {image['NumberOfChannels']} channels) in a page whose view is"
            f" {width}×{height}, dragged for {taken:.1f} s with a pointer move every 16 ms"
            f" ({moves} moves).",
            "",
            "| what | value |",
            "| --- | --- |",
            f"| previews shown while dragging | {previews} ({rate:.1f} a second) |",
            f"| frames shown while dragging, previews included | {frames} |",
            f"| preview size | {width // 2}×{height // 2}, JPEG, scaled up by the page |",
            f"| release to the refined {width}×{height} frame on the page | {refined * 1000:.0f} ms |",
            "",
            "The page asks for one frame at a time and for the next as soon as it has drawn the last,"
            " so the preview rate is the round trip of one preview: render, encode, transfer,"
            " decode and draw. Ten a second is the bar.",
            END,
        ]
        section = "\n".join(lines)
        print(section)
        out = pathlib.Path(args.out)
        text = out.read_text() if out.exists() else "# Benchmarks\n"
        if BEGIN in text:
            text = re.sub(re.escape(BEGIN) + ".*?" + re.escape(END), lambda m: section, text,
                          flags=re.S)
        elif "## Reading these numbers" in text:
            text = text.replace("## Reading these numbers", section + "\n\n## Reading these numbers")
        else:
            text = text.rstrip("\n") + "\n\n" + section + "\n"
        out.write_text(text)
        if args.screenshot:
            viewer.post("/viewParams", {"worldRot": turned(35, (1, 0.6, 0)), "zoom": 0.2})
            wait_for(lambda: page_state(browser)["view"]["zoom"] == 0.2, what="the view to turn")
            settled(browser)
            browser.save_screenshot(args.screenshot)
            print("wrote", args.screenshot)
    finally:
        stop_browser(browser)
        viewer.stop()


if __name__ == "__main__":
    main()
