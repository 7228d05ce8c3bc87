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


DRAG = """
const [seconds, stepMs, done] = arguments;
const view = document.getElementById('view');
const r = view.getBoundingClientRect();
const cx = r.left + r.width / 2, cy = r.top + r.height / 2;
const S = window.leversc;
const ev = (type, x, y, buttons) => view.dispatchEvent(new PointerEvent(type, {
  bubbles: true, pointerId: 1, pointerType: 'mouse', isPrimary: true, button: 0, buttons,
  clientX: x, clientY: y}));
ev('pointerdown', cx + 120, cy, 1);
const start = performance.now();
const p0 = S.previews, f0 = S.frames;
S.frameMs.length = 0;
let k = 0;
const timer = setInterval(() => {
  k++;
  const a = 2 * Math.PI * k / 90;
  ev('pointermove', cx + 120 * Math.cos(a), cy + 80 * Math.sin(a), 1);
  const t = performance.now() - start;
  if (t >= seconds * 1000) {
    clearInterval(timer);
    const previews = S.previews - p0, frames = S.frames - f0;
    const ms = S.frameMs.slice().sort((x, y) => x - y);
    const released = performance.now();
    ev('pointerup', cx + 120 * Math.cos(a), cy + 80 * Math.sin(a), 0);
    done({moves: k, seconds: t / 1000, previews, frames, released,
          median: ms.length ? ms[Math.floor(ms.length / 2)] : null});
  }
}, stepMs);
"""


def drag(browser, seconds, step_ms=16):
    """Pointer events dispatched in the page every step_ms along a circle, through the page's
    own handlers (WebDriver's input pipeline is far slower than a mouse on a loaded machine)."""
    browser.set_script_timeout(seconds + 60)
    return browser.execute_async_script(DRAG, seconds, step_ms)


def turned(degrees, axis):
    """worldRot (16 numbers, column-major) of a rotation about an axis."""
    import numpy as np
    a = np.asarray(axis, float) / np.linalg.norm(axis)
    t = np.radians(degrees)
    k = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    r = np.eye(4)
    r[:3, :3] = np.eye(3) + np.sin(t) * k + (1 - np.cos(t)) * k @ k
    return r.flatten(order="F").tolist()


def scripted(viewer, width, height, rounds=12):
    """A script's loop of changes, each followed by its preview: the rate and the previews' sizes."""
    start = time.monotonic()
    sizes = []  # the preview budget sizes each preview: read what it gave from the PNG header
    for k in range(rounds):
        viewer.post("/viewParams", {"worldRot": turned(3 * k, (0, 1, 0))})
        r = viewer.get(f"/frame?width={width}&height={height}&preview=1")
        r.raise_for_status()
        sizes.append((int.from_bytes(r.content[16:20], "big"),
                      int.from_bytes(r.content[20:24], "big")))
    return rounds / (time.monotonic() - start), sizes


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
        d = drag(browser, args.seconds)
        release = time.monotonic()
        settled(browser)
        refined = time.monotonic() - release
        moves, taken, previews, frames = d["moves"], d["seconds"], d["previews"], d["frames"]
        rate = previews / taken
        # The same previews asked for by a script, first with the page open (it follows each
        # change, with previews while they stream), then without it: the viewer's share.
        before = page_state(browser)
        watched, _ = scripted(viewer, width, height)
        after = settled(browser)
        followed = after["frames"] - before["frames"]
        followed_full = followed - (after["previews"] - before["previews"])
        browser.get("about:blank")
        direct, sizes = scripted(viewer, width, height)
        small, large = min(sizes), max(sizes)
        sized = (f"{small[0]}×{small[1]}" if small == large
                 else f"{small[0]}×{small[1]} to {large[0]}×{large[1]}")
        uptime = pathlib.Path("/proc/loadavg").read_text().split()[0]
        image = info["image"]
        dims = "×".join(str(d) for d in image["Dimensions"])
        lines = [
            BEGIN,
            "## The browser view: a drag in Chromium",
            "",
            f"`bash scripts/bench-browser` (headless Chromium {browser.capabilities.get('browserVersion', '')}"
            f" and the viewer on one machine, over loopback; renderer `{info['renderer']}`): the built-in"
            f" sample ({dims}, {image['NumberOfChannels']} channels) in a page whose view is"
            f" {width}×{height}, dragged for {taken:.1f} s by pointer events dispatched in the page"
            f" every 16 ms ({moves} moves) through its own handlers.",
            "",
            "| what | value |",
            "| --- | --- |",
            f"| previews shown while dragging | {previews} ({rate:.1f} a second) |",
            f"| frames shown while dragging, previews included | {frames} |",
            f"| median time from a frame's request to its drawing on the page | {d['median'] or 0:.0f} ms |",
            f"| preview size (the script's previews, as the preview budget sized them) | {sized} PNG, scaled up by the page |",
            f"| release to the refined {width}×{height} frame on the page | {refined * 1000:.0f} ms |",
            f"| the same previews asked for by a script (POST, then `/frame?preview=1`), same run, page closed | {direct:.1f} a second |",
            f"| the same, with the page open and following | {watched:.1f} a second (the page drew {followed} frames, {followed_full} of them full) |",
            f"| load average (1 min) at the end | {uptime} |",
            "",
            "The page asks for one frame at a time and for the next as soon as it has drawn the last,"
            " so its preview rate is the round trip of one preview: render, encode, transfer,"
            " decode and draw. The script's rate with the page closed is what the viewer alone"
            " gives; where the two are close, the page adds nothing and the rate is the"
            " renderer's (on a machine shared with other work, the load average says how much of"
            " it this run had). With the page open, every change the script makes reaches the"
            " page, which draws it too: as previews while the changes come faster than a full"
            " frame, the full frame once they rest (a full frame for each, every one outdated"
            " before it arrived, had held the script to a third of its rate). The bar is ten"
            " previews a second.",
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
            browser.get(viewer.url("/"))
            settled(browser)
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
