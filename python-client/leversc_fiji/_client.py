"""The viewer client: one `Viewer` per figure, talking to its HTTP API (port 3000 + figure)."""

import collections
import html
import json
import os
import shutil
import socket
import struct
import subprocess
import sys
import threading
import time
import urllib.parse
import warnings
import webbrowser

import numpy as np
import requests

from ._arrays import Encoding, axes_of, channel_ranges, is_lazy, sizes, time_point

BASE_PORT = 3000
CHANNELS_PER_PART = 4
CAPTURE_WAIT_S = 130  # the viewer's own wait for a complete frame (120 s), and some margin
STDERR_LINES_KEPT = 40  # of a viewer this client started: what an exit's error quotes


class ViewerError(Exception):
    """A request the viewer refused or could not answer; `message` is the viewer's own."""

    def __init__(self, message, status=None):
        super().__init__(message if status is None else f"{message} (HTTP {status})")
        self.message = message
        self.status = status


class IgnoredFieldsWarning(UserWarning):
    """A parameter update named fields the viewer does not know (it accepted the rest)."""


def normalize_channels(image):
    """Returns (channels, uint8 array shaped (c, z, y, x)) for a (c, z, y, x) or (z, y, x) array.

    As the viewer normalizes ImageJ data: uint8 passes through; booleans become 0/255; any
    other dtype maps each channel's own [min, max] linearly onto [0, 255] (NaN counts as min).
    """
    a = np.asarray(image)
    if a.ndim == 3:
        a = a[np.newaxis]
    if a.ndim != 4:
        raise ValueError(f"image must be (z, y, x) or (c, z, y, x), got shape {a.shape}")
    if 0 in a.shape:
        raise ValueError(f"image has an empty axis: shape {a.shape}")
    if a.dtype == np.uint8:
        return np.ascontiguousarray(a)
    if a.dtype == np.bool_:
        return a.astype(np.uint8) * 255
    if not (np.issubdtype(a.dtype, np.integer) or np.issubdtype(a.dtype, np.floating)):
        raise TypeError(f"cannot show an image of dtype {a.dtype}")
    out = np.empty(a.shape, dtype=np.uint8)
    for c in range(a.shape[0]):
        ch = a[c].astype(np.float64)
        finite = np.isfinite(ch)
        if not finite.any():
            out[c] = 0
            continue
        lo, hi = ch[finite].min(), ch[finite].max()
        scale = 255.0 / (hi - lo) if hi > lo else 0.0
        ch = np.where(finite, ch, lo)
        out[c] = np.clip(np.rint((ch - lo) * scale), 0, 255).astype(np.uint8)
    return out


def _headless_by_default():
    """True where no window can be shown: ``$LEVERSC_HEADLESS`` set, or no display answers."""
    if os.environ.get("LEVERSC_HEADLESS", "0") not in ("", "0"):
        return True
    return not display_reachable()


def display_reachable(display=None):
    """Whether an X display answers (``display`` defaults to ``$DISPLAY``); on macOS and
    Windows the desktop is taken to be there."""
    if sys.platform in ("darwin", "win32"):
        return True
    display = os.environ.get("DISPLAY", "") if display is None else display
    host, sep, rest = display.rpartition(":")
    if not sep:
        return False
    number = rest.split(".", 1)[0]
    if not number.isdigit():
        return False
    try:
        if host in ("", "unix"):
            s = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
            s.settimeout(1)
            path = f"/tmp/.X11-unix/X{number}"
            try:
                s.connect(path)
            except OSError:
                if not sys.platform.startswith("linux"):
                    raise
                s.connect("\0" + path)  # Linux's abstract socket, where the file is hidden
            s.close()
        else:
            socket.create_connection((host, 6000 + int(number)), timeout=1).close()
        return True
    except OSError:
        return False


def _keep_lines(stream, kept):
    """Reads stream to its end, keeping its last lines in kept (a bounded deque)."""
    with stream:
        for line in iter(stream.readline, b""):
            kept.append(line)


class Viewer:
    """One figure of Leversc Viewer for Fiji.

    Parameters
    ----------
    figure : int
        Figure number; its API is on port 3000 + figure.
    host : str
        Where the viewer runs (loopback only, as the viewer refuses other hosts).
    start : bool
        Start a viewer (``leverjs`` on PATH, or ``$LEVERSC_LEVERJS``) when none answers: in
        its window or headless, as ``headless`` says.
    token : str, optional
        Sent as ``Authorization: Bearer``; defaults to ``$LEVERSC_TOKEN``.
    timeout : float
        Seconds to wait for a viewer to start, and for each request.
    start_args : sequence of str
        More options for a viewer this client starts, e.g. ``["--sample"]``.
    headless : bool, optional
        Whether a viewer this client starts opens no window. By default (None) it opens the
        viewer window where a display answers (``$DISPLAY`` on Linux; always on macOS and
        Windows), as napari opens its own, and is headless elsewhere or where
        ``$LEVERSC_HEADLESS`` is set (to anything but ``0``). A viewer that already answers is
        used as it is.
    """

    def __init__(self, figure=1, host="localhost", start=True, token=None, timeout=60.0,
                 start_args=(), headless=None):
        if figure < 1:
            raise ValueError("figure numbers start at 1")
        self.figure = figure
        self.url = f"http://{host}:{BASE_PORT + figure}"
        self.timeout = timeout
        self._session = requests.Session()
        token = token if token is not None else os.environ.get("LEVERSC_TOKEN")
        if token:
            self._session.headers["Authorization"] = f"Bearer {token}"
        self.process = None
        self.last_capture_complete = None
        self._start_args = list(start_args)
        if headless is None:
            headless = _headless_by_default()
        self.headless = bool(headless)
        if not self._answers() and start:
            self._start()

    # -- plumbing ---------------------------------------------------------------------

    def _answers(self):
        try:
            self._session.get(self.url + "/info", timeout=1)
            return True
        except requests.exceptions.Timeout:
            return True  # something listens there, busy (a viewer starting on a loaded machine)
        except requests.exceptions.ConnectionError:
            return False

    def _start(self):
        command = os.environ.get("LEVERSC_LEVERJS") or shutil.which("leverjs")
        if command is None:
            raise ViewerError("no viewer answers on " + self.url + " and no `leverjs` is on PATH"
                              " (set LEVERSC_LEVERJS to the viewer's scripts/leverjs)")
        self.process = subprocess.Popen(
            [command, f"--port={BASE_PORT + self.figure}", f"--title=figure {self.figure}",
             *([] if self.headless else ["--window"]), *self._start_args],
            stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
        # Read its messages as they come: a pipe nobody reads fills (64 KiB on Linux) and then
        # stops the viewer at its next warning. The last lines say why, should it exit.
        said = collections.deque(maxlen=STDERR_LINES_KEPT)
        reader = threading.Thread(target=_keep_lines, args=(self.process.stderr, said),
                                  name=f"leverjs {self.figure} stderr", daemon=True)
        reader.start()
        deadline = time.time() + self.timeout
        while time.time() < deadline:
            if self.process.poll() is not None:
                reader.join(5)  # what it wrote before it exited
                err = b"".join(said).decode(errors="replace").strip()
                raise ViewerError(f"the viewer exited ({self.process.returncode}): {err}")
            if self._answers():
                return
            time.sleep(0.1)
        raise ViewerError(f"the viewer did not answer on {self.url} within {self.timeout} s")

    def _request(self, method, path, timeout=None, **kwargs):
        try:
            r = self._session.request(method, self.url + path,
                                      timeout=timeout or self.timeout, **kwargs)
        except requests.exceptions.ConnectionError as e:
            raise ViewerError(f"no viewer answers on {self.url}: {e}") from e
        if r.status_code >= 400:
            try:
                message = r.json()["error"]
            except (ValueError, KeyError, TypeError):
                message = r.text or r.reason
            raise ViewerError(message, r.status_code)
        return r

    def _get(self, path, **params):
        return self._request("GET", path, params=params or None).json()

    def _post(self, path, value):
        r = self._request("POST", path, json=value)
        ignored = r.headers.get("X-Leversc-Ignored")
        if ignored:  # accepted, but a typo would otherwise pass unseen (SPEC §5)
            warnings.warn(f"the viewer ignored unknown fields of {path}: {ignored}",
                          IgnoredFieldsWarning, stacklevel=3)
        return r.json()

    # -- images -----------------------------------------------------------------------

    @property
    def info(self):
        """What the viewer says about itself and its image (``/info``)."""
        return self._get("/info")

    def show(self, image, voxel_size=None, names=None, axes=None, levels="auto", scale=None,
             unit=None, labels=None):
        """Shows an array: (t, c, z, y, x) or (z, y, x), a (c, z, y, x) array whose channels
        are named (``names``) or have one axis of length 1, or any layout named by ``axes``
        (e.g. ``"tzyx"``, ``"czyx"``; an xarray's own ``dims`` are used where it has them).
        A 4-D array whose first axis could be time or channels is refused with a message
        naming ``axes=``, never guessed; 2-D and RGB arrays are refused with what to do.

        ``voxel_size`` is (x, y, z), as on the wire; ``scale`` is the same in napari's
        (z, y, x) order (give one of them; default 1 each). ``unit`` names their length unit
        ("µm" by default; "nm", "mm", "voxels", … and common spellings such as "um"): the
        scale bar and ``/info`` say it.

        uint8 and bool are sent at 8 bits; every other dtype at 16 (SPEC §2): uint16 as it is,
        int8/int16 shifted by the dtype's minimum, other integers by each channel's minimum
        where their range fits, floats quantized over each channel's range, with the header's
        ``RawScale`` saying how: the viewer's readout, ``pick`` and ``ValueRange`` give the
        array's own values (exact for integers, within one 16-bit step of the channel's range
        for floats). NaN voxels are sent as the channel's minimum, which is always
        transparent, and reported (a warning, and ``NaNVoxels`` per channel in the answer).
        A time series goes in one request; a zarr, dask or other lazy array is read and sent
        one time point at a time (``/loadfig?time=t``), never as a whole.

        ``levels="auto"`` (or None) leaves the render settings to the viewer's first look
        (SPEC §2: dark at the background, bright near the top of the histogram, an opacity at
        which rays do not saturate); ``levels=(low, high)`` sets every channel's dark and
        bright at those values of the array.

        ``labels`` shows label images (SPEC §4 "Label channels": a colour per id, drawn as
        the surfaces of the labelled regions, never interpolated): an integer array of the
        image's (z, y, x) or (t, z, y, x) shape is added as a last channel of ids (a
        segmentation beside its image), or a channel index, a list of indices or a list of
        one bool per channel marks channels of ``image`` itself as labels.
        Returns the viewer's description of the image.
        """
        if scale is not None and voxel_size is not None:
            raise ValueError("give voxel_size (x, y, z) or scale (z, y, x), not both")
        if scale is not None:
            if len(scale) != 3:
                raise ValueError(f"scale must be three numbers (z, y, x), got {scale}")
            voxel_size = tuple(scale)[::-1]
        if voxel_size is None:
            voxel_size = (1.0, 1.0, 1.0)
        if labels is not None and hasattr(labels, "shape") and np.ndim(labels) >= 3:
            return self._show_with_labels(image, labels, voxel_size, names, axes, levels, unit)
        axes = axes_of(image, axes, channels=None if names is None else len(list(names)))
        n = sizes(image, axes)
        t_count, c, z, y, x = (n[a] for a in "tczyx")
        if names is None:
            names = [f"Channel {i + 1}" for i in range(c)]
        names = list(names)
        if len(names) != c:
            raise ValueError(f"{len(names)} names for {c} channels")
        if len(voxel_size) != 3 or not all(float(s) > 0 for s in voxel_size):
            raise ValueError(f"voxel_size must be three numbers > 0, got {voxel_size}")
        if not (levels in ("auto", None) or (isinstance(levels, (tuple, list))
                                             and len(levels) == 2)):
            raise ValueError(f'levels must be "auto", None or (low, high), got {levels!r}')
        if unit is not None and (not isinstance(unit, str) or not unit.strip()):
            raise ValueError(f"unit must be a unit name such as \"µm\" or \"nm\", got {unit!r}")
        label_channels = _label_channels(labels, c)
        lazy = is_lazy(image)
        source = image if lazy else np.asarray(image)
        dtype = np.dtype(source.dtype)
        if dtype == np.bool_ or not (np.issubdtype(dtype, np.integer)
                                     or np.issubdtype(dtype, np.floating)):
            if dtype != np.bool_:
                raise TypeError(f"cannot show an image of dtype {dtype}")
        lo = hi = None
        nans = np.zeros(c, np.int64)
        if Encoding.needs_range(dtype):
            lo, hi = channel_ranges(source, axes, t_count, nans)
        enc = Encoding(dtype, lo, hi)
        header = {"Dimensions": [x, y, z], "NumberOfChannels": c, "ChannelNames": names,
                  "PixelPhysicalSize": [float(s) for s in voxel_size],
                  "PixelFormat": "uint8" if enc.bits == 8 else "uint16"}
        if unit is not None:
            header["PhysicalUnit"] = unit.strip()
        if t_count > 1:
            header["NumberOfFrames"] = t_count
        vr = enc.value_range(c)
        if vr is not None:
            header["ValueRange"] = vr
        rs = enc.raw_scale(c)
        if rs is not None:
            header["RawScale"] = rs

        def encoded(t):
            return enc.encode(time_point(source, axes, t))

        if lazy and t_count > 1:
            for t in range(t_count):
                img = self._post_loadfig(header, [encoded(t)], time=t)
        else:
            img = self._post_loadfig(header, [encoded(t) for t in range(t_count)])
        if nans.any():
            img["NaNVoxels"] = nans.tolist()
            warnings.warn(
                "NaN voxels, shown as empty: "
                + ", ".join(f"{names[i]}: {int(k)}" for i, k in enumerate(nans) if k),
                stacklevel=2)
        if isinstance(levels, (tuple, list)):
            self._set_levels(float(levels[0]), float(levels[1]), img)
        self._label_channels = label_channels
        if label_channels:
            self._post("/renderParams", [{"labels": True, "alpha": 1.0} if i in label_channels
                                         else {} for i in range(max(label_channels) + 1)])
        return img

    def _show_with_labels(self, image, labels, voxel_size, names, axes, levels, unit):
        """An image and a labels array of its shape as one image, the ids its last channel."""
        if is_lazy(image) or is_lazy(labels):
            raise TypeError("labels= as an array needs in-memory arrays; for a lazy image, "
                            "add the ids as a channel and pass labels=<that channel's index>")
        axes = axes_of(image, axes)
        n = sizes(image, axes)
        t_count, c = n["t"], n["c"]
        ids = np.asarray(labels)
        if not (np.issubdtype(ids.dtype, np.integer) or ids.dtype == np.bool_):
            raise TypeError(f"labels must be an integer array of ids, got dtype {ids.dtype}")
        spatial = (n["z"], n["y"], n["x"])
        if ids.shape == spatial:
            ids = np.broadcast_to(ids, (t_count,) + spatial)
        elif ids.shape != (t_count,) + spatial:
            raise ValueError(f"labels has shape {ids.shape}; the image's (z, y, x) is {spatial}"
                             + (f" and (t, z, y, x) {(t_count,) + spatial}" if t_count > 1 else ""))
        points = np.stack([time_point(image, axes, t) for t in range(t_count)])
        dtype = np.result_type(points.dtype, ids.dtype)
        if dtype == np.bool_:
            dtype = np.uint8
        both = np.concatenate([points.astype(dtype, copy=False),
                               ids[:, None].astype(dtype, copy=False)], axis=1)
        if names is None:
            names = [f"Channel {i + 1}" for i in range(c)]
        names = list(names) + ["labels"]
        return self.show(both, voxel_size=voxel_size, names=names, axes="tczyx", levels=levels,
                         unit=unit, labels=[c])

    def open(self, path_or_url):
        """Opens a multiresolution image by path or URL (``POST /open``, SPEC §2a): an
        OME-Zarr directory on the viewer's machine (a relative path is made absolute here,
        where it was meant) or an http(s) URL of one. Nothing is copied through the API: the
        viewer reads the data itself, so it must have been started allowing it
        (``leverjs --open-roots=DIR[,DIR…]`` for paths under those directories,
        ``--open-urls`` for URLs); otherwise this raises ``ViewerError`` with status 403.
        Returns the viewer's description of the image, with ``ResolutionLevels`` (the
        [x, y, z] of each level, finest first).
        """
        where = os.fspath(path_or_url)
        if "://" not in where:
            where = os.path.abspath(where)
        return self._post("/open", {"path": where})

    def _post_loadfig(self, header, points, time=None):
        files = [("header", (None, json.dumps(header), "application/json"))]
        k = 0
        for data in points:
            c, z, y, x = data.shape
            for first in range(0, c, CHANNELS_PER_PART):
                part = data[first:first + CHANNELS_PER_PART]
                n = part.shape[0]
                # (z, y, x, n): channels fastest, then x, y, z, as the lbin format wants;
                # uint16 little-endian.
                values = np.moveaxis(part, 0, -1)
                if values.dtype == np.uint16:
                    values = values.astype("<u2")
                body = struct.pack(">HHHH", n, x, y, z) + values.tobytes()
                files.append(("lbins", (f"lbin{k}", body, "application/octet-stream")))
                k += 1
        path = "/loadfig" if time is None else f"/loadfig?time={int(time)}"
        return self._request("POST", path, files=files).json()

    def _set_levels(self, low, high, img):
        """Every channel's dark and bright at two values of the array (its ValueRange)."""
        fields = []
        for lo, hi in img.get("ValueRange") or []:
            if not hi > lo:
                fields.append({})
                continue
            dark = min(1.0, max(0.0, (low - lo) / (hi - lo)))
            bright = min(1.0, max(dark, (high - lo) / (hi - lo)))
            fields.append({"dark": dark, "bright": bright})
        if fields:
            self._post("/renderParams", fields)

    @property
    def time(self):
        """The time point shown (0-based); assign to change it."""
        return self.view["time"]

    @time.setter
    def time(self, t):
        self._post("/viewParams", {"time": int(t)})

    # -- parameters -------------------------------------------------------------------

    @property
    def view(self):
        """The view parameters (a dict). Assign a dict with some or all fields to change them."""
        return self._get("/viewParams")

    @view.setter
    def view(self, fields):
        self._post("/viewParams", fields)

    @property
    def render(self):
        """The render parameters, one dict per channel. Assign a list (first channels) or a
        dict (channel 1) with some fields to change them."""
        return self._get("/renderParams")

    @render.setter
    def render(self, value):
        self._post("/renderParams", value)

    @property
    def ui(self):
        """The UI parameters (a dict of strings; "none" hides)."""
        return self._get("/uiParams")

    @ui.setter
    def ui(self, fields):
        self._post("/uiParams", fields)

    @property
    def level(self):
        """The resolution level drawn: ``"auto"`` (each part at the coarsest level fine
        enough for the frame) or a fixed level, 0 the finest (``viewParams.level``). An image
        sent with :meth:`show` has one level (0)."""
        return self.view["level"]

    @level.setter
    def level(self, value):
        self._post("/viewParams", {"level": value})

    @property
    def render_mode(self):
        """``"composite"`` (front-to-back compositing, the default) or ``"mip"`` (maximum
        intensity projection); assign either to change it."""
        return self.view["renderMode"]

    @render_mode.setter
    def render_mode(self, mode):
        self._post("/viewParams", {"renderMode": mode})

    def set_view(self, **fields):
        """Changes some view fields: ``v.set_view(zoom=0.4, clipMode=1)``."""
        return self._post("/viewParams", fields)

    def set_channel(self, channel, **fields):
        """Changes some fields of one channel (0-based): ``v.set_channel(1, alpha=0.3)``."""
        count = len(self.render)
        if not 0 <= channel < count:
            raise ValueError(f"channel {channel} is not one of the image's {count}")
        return self._post("/renderParams", [{}] * channel + [fields])

    def set_ui(self, **fields):
        """Changes some UI fields: ``v.set_ui(sidebar="none")``."""
        return self._post("/uiParams", fields)

    def snapshot(self):
        """All three parameter sets as one dict, e.g. to save with :meth:`save_params`."""
        return {"viewParams": self.view, "renderParams": self.render, "uiParams": self.ui}

    def restore(self, snapshot):
        """Applies a :meth:`snapshot`: the view is reproduced exactly."""
        self.view = snapshot["viewParams"]
        self.render = snapshot["renderParams"]
        self.ui = snapshot["uiParams"]

    def save_params(self, path):
        with open(path, "w") as f:
            json.dump(self.snapshot(), f, indent=1)

    def load_params(self, path):
        with open(path) as f:
            self.restore(json.load(f))

    # -- frames -----------------------------------------------------------------------

    def draw_complete(self):
        return self._get("/drawComplete") is True

    def wait_for_draw(self, timeout=None):
        """Waits until every change so far is drawn."""
        deadline = time.time() + (timeout if timeout is not None else self.timeout)
        while not self.draw_complete():
            if time.time() > deadline:
                raise ViewerError("drawing did not complete in time")
            time.sleep(0.02)

    def capture(self, width=None, height=None):
        """The current view as an H×W×3 uint8 array, optionally rendered at another size.
        ``last_capture_complete`` says afterwards whether it was the complete frame."""
        params = {"format": "rgb"}
        if width is not None or height is not None:
            if width is None or height is None:
                raise ValueError("give both width and height, or neither")
            params.update(width=int(width), height=int(height))
        # The viewer waits up to 120 s for a multiresolution frame's bricks before it answers
        # the preview: wait for that answer rather than give up first.
        r = self._request("GET", "/screenCap", timeout=max(self.timeout, CAPTURE_WAIT_S),
                          params=params)
        # False where the viewer gave up waiting for a multiresolution image's bricks (120 s)
        # and answered the preview (SPEC §2a).
        self.last_capture_complete = r.headers.get("X-Leversc-Complete", "true") != "false"
        w = int(r.headers["X-Frame-Width"])
        h = int(r.headers["X-Frame-Height"])
        return np.frombuffer(r.content, dtype=np.uint8).reshape(h, w, 3)

    def pick(self, x, y):
        """What lies under pixel (x, y) of the render area, on the sampling plane:
        ``{"voxel": [x, y, z], "inside": bool, "time": t, "values": [...], "raw": [...],
        "position": [...]}``; ``values`` normalized to [0, 1], ``raw`` the array's own values
        as the viewer answers them (``show`` sends how to map its codes back: exact for
        integers, within one 16-bit step of the channel's range for floats; bool as 0/255);
        a label channel's raw value is its id, an int."""
        p = self._get("/pick", x=x, y=y)
        if p.get("raw") is not None:
            for i in getattr(self, "_label_channels", ()):
                if i < len(p["raw"]) and p["raw"][i] is not None:
                    p["raw"][i] = int(round(p["raw"][i]))  # an id
        return p

    def movie(self, path, fps=10, width=None, height=None):
        """A :class:`~leversc_fiji.Movie` that writes frames of this figure to ``path``
        (``.mp4`` through imageio-ffmpeg, ``.tif``/``.tiff`` as an RGB stack)."""
        from ._movie import Movie
        return Movie(self, path, fps=fps, width=width, height=height)

    def render_keyframes(self, keyframes, path, width=None, height=None):
        """Renders a keyframe movie saved by the window's Movie panel (a path, JSON text or a
        dict) into ``path`` (``.mp4`` or ``.tif``), frame by frame with the window's
        interpolation, at the movie's own frame rate; the view is restored afterwards.
        Returns the path."""
        from ._keyframes import frame_count, keyframe_params, load_keyframes
        movie = load_keyframes(keyframes)
        before = self.snapshot()
        try:
            with self.movie(path, fps=movie["fps"], width=width, height=height) as m:
                for k in range(frame_count(movie)):
                    view, render = keyframe_params(movie, k)
                    if view:
                        self.view = view
                    if render:
                        self.render = render
                    m.capture()
        finally:
            self.restore(before)
        return path

    # -- the browser view (the figure's own page, SPEC §8) ------------------------------

    @property
    def browser_url(self):
        """The figure's browser view; with a token, as the page is opened once (`/?token=…`).

        The page takes the token out of its address at once and keeps it for its own
        requests; the URL itself holds it, so share it as you would the token.
        """
        auth = self._session.headers.get("Authorization", "")
        token = auth[len("Bearer "):] if auth.startswith("Bearer ") else ""
        return self.url + "/" + ("?" + urllib.parse.urlencode({"token": token}) if token else "")

    def browser(self):
        """Opens the figure's live view in the system's web browser; returns its URL."""
        url = self.browser_url
        webbrowser.open(url)
        return url

    def _repr_html_(self, height=600):
        """Jupyter shows the figure's live view inline: the viewer's page in an iframe.

        The notebook's browser loads it from the viewer's loopback address, so it works where
        that browser runs beside the viewer; where the notebook is reached through an SSH
        tunnel, forward the viewer's port too (``ssh -L 8888:localhost:8888
        -L 3001:localhost:3001 host`` for figure 1).
        """
        src = html.escape(self.browser_url, quote=True)
        title = html.escape(f"Leversc Viewer figure {self.figure}", quote=True)
        return (f'<iframe src="{src}" title="{title}" width="100%" height="{int(height)}"'
                ' style="border: 1px solid #444" allow="fullscreen"></iframe>')

    def close(self):
        """Stops the viewer process this client started, if any."""
        if self.process is not None and self.process.poll() is None:
            self.process.terminate()
            self.process.wait(timeout=20)
        self._session.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def __repr__(self):
        return f"Viewer(figure={self.figure}, url={self.url!r})"


def _label_channels(labels, channels):
    """The channel indices ``labels=`` marks: None, an index, indices, or one bool a channel."""
    if labels is None or labels is False:
        return []
    if labels is True:
        return list(range(channels))
    if isinstance(labels, (int, np.integer)) and not isinstance(labels, bool):
        marked = [int(labels)]
    else:
        items = list(labels)
        if items and all(isinstance(b, (bool, np.bool_)) for b in items):
            if len(items) != channels:
                raise ValueError(f"{len(items)} labels flags for {channels} channels")
            marked = [i for i, b in enumerate(items) if b]
        else:
            marked = [int(i) for i in items]
    for i in marked:
        if not 0 <= i < channels:
            raise ValueError(f"labels names channel {i}; the image has {channels}")
    return sorted(set(marked))
