"""Keyframe movies as the viewer window saves them (its Movie panel's Save…): the same
interpolation, frame by frame, so a script renders the movie the window made.

JSON: ``{"fps": 25, "keyframes": [{"seconds": 2, "viewParams": {...}, "renderParams": [...]}]}``;
a keyframe's ``seconds`` is the time from it to the next. Rotations are interpolated by
quaternion slerp (the short way), zoom, pan, plane centre, background, sample rate, opacity,
levels and colour linearly; clip mode, time point and visibility switch at the next keyframe.
"""

import json
import math

import numpy as np

_LINEAR_VIEW = ("zoom", "pan", "planeCenter", "bgColor", "sampleRate")
_LINEAR_RENDER = ("alpha", "dark", "medium", "bright", "color_")


def load_keyframes(source):
    """A keyframe movie from a path, a JSON string or a dict, checked."""
    if isinstance(source, dict):
        movie = source
    elif isinstance(source, str) and source.lstrip().startswith("{"):
        movie = json.loads(source)
    else:
        with open(source, encoding="utf-8") as f:
            movie = json.load(f)
    fps = movie.get("fps")
    if not isinstance(fps, (int, float)) or not 0 < fps <= 120:
        raise ValueError(f"fps must be a number in (0, 120], got {fps!r}")
    keys = movie.get("keyframes")
    if not isinstance(keys, list) or not keys:
        raise ValueError("keyframes must be a non-empty list")
    for i, k in enumerate(keys):
        s = k.get("seconds") if isinstance(k, dict) else None
        if not isinstance(s, (int, float)) or not 0 < s <= 3600:
            raise ValueError(f"keyframes[{i}].seconds must be in (0, 3600], got {s!r}")
    return movie


def frame_count(movie):
    """Frames of the movie: one per 1/fps of its length, and the last keyframe."""
    keys = movie["keyframes"]
    return int(round(sum(k["seconds"] for k in keys[:-1]) * movie["fps"])) + 1


def _rotation(world_rot):
    return np.asarray(world_rot, dtype=float).reshape(4, 4, order="F")[:3, :3]


def _quaternion(m):
    t = m[0, 0] + m[1, 1] + m[2, 2]
    if t > 0:
        s = math.sqrt(t + 1) * 2
        q = [s / 4, (m[2, 1] - m[1, 2]) / s, (m[0, 2] - m[2, 0]) / s, (m[1, 0] - m[0, 1]) / s]
    elif m[0, 0] > m[1, 1] and m[0, 0] > m[2, 2]:
        s = math.sqrt(1 + m[0, 0] - m[1, 1] - m[2, 2]) * 2
        q = [(m[2, 1] - m[1, 2]) / s, s / 4, (m[0, 1] + m[1, 0]) / s, (m[0, 2] + m[2, 0]) / s]
    elif m[1, 1] > m[2, 2]:
        s = math.sqrt(1 + m[1, 1] - m[0, 0] - m[2, 2]) * 2
        q = [(m[0, 2] - m[2, 0]) / s, (m[0, 1] + m[1, 0]) / s, s / 4, (m[1, 2] + m[2, 1]) / s]
    else:
        s = math.sqrt(1 + m[2, 2] - m[0, 0] - m[1, 1]) * 2
        q = [(m[1, 0] - m[0, 1]) / s, (m[0, 2] + m[2, 0]) / s, (m[1, 2] + m[2, 1]) / s, s / 4]
    q = np.array(q)
    return q / np.linalg.norm(q)


def _matrix(q):
    w, x, y, z = q
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
        [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
        [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


def slerp(a, b, u):
    """Spherical linear interpolation of unit quaternions (w, x, y, z), the short way."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    d = float(a @ b)
    if d < 0:
        b, d = -b, -d
    if d > 0.9995:
        q = a + u * (b - a)
        return q / np.linalg.norm(q)
    theta = math.acos(min(1.0, d))
    return (math.sin((1 - u) * theta) * a + math.sin(u * theta) * b) / math.sin(theta)


def _lerp(a, b, u):
    if isinstance(a, list):
        return [x + (y - x) * u for x, y in zip(a, b)]
    return a + (b - a) * u


def interpolate_view(a, b, u):
    """View parameters part way from ``a`` (u = 0) to ``b`` (u = 1)."""
    if u <= 0:
        return dict(a)
    if u >= 1:
        return dict(b)
    out = dict(a)
    if "worldRot" in a and "worldRot" in b:
        r = _matrix(slerp(_quaternion(_rotation(a["worldRot"])),
                          _quaternion(_rotation(b["worldRot"])), u))
        m = np.eye(4)
        m[:3, :3] = r
        out["worldRot"] = m.ravel(order="F").tolist()
    for f in _LINEAR_VIEW:
        if f in a and f in b:
            out[f] = _lerp(a[f], b[f], u)
    return out


def interpolate_render(a, b, u):
    """Channel parameters part way from ``a`` to ``b`` (lists, one dict per channel)."""
    if u <= 0:
        return [dict(c) for c in a]
    if u >= 1:
        return [dict(c) for c in b]
    out = []
    for i in range(max(len(a), len(b))):
        if i >= len(a) or i >= len(b):
            out.append(dict(a[i] if i < len(a) else b[i]))
            continue
        c = dict(a[i])
        for f in _LINEAR_RENDER:
            if f in a[i] and f in b[i]:
                c[f] = _lerp(a[i][f], b[i][f], u)
        if "dark" in c and "bright" in c:
            c["bright"] = max(c["dark"], c["bright"])
        out.append(c)
    return out


def keyframe_params(movie, k):
    """(viewParams, renderParams) of frame ``k`` (0 … frame_count − 1), as the window has it."""
    keys = movie["keyframes"]
    n = frame_count(movie)
    if not 0 <= k < n:
        raise IndexError(f"frame {k} of {n}")
    last = n - 1
    total = sum(x["seconds"] for x in keys[:-1])
    t = total if k == last else k / movie["fps"]
    i = 0
    while i + 1 < len(keys) - 1 and t >= keys[i]["seconds"]:
        t -= keys[i]["seconds"]
        i += 1
    a = keys[i]
    if len(keys) == 1:
        return dict(a.get("viewParams", {})), list(a.get("renderParams", []))
    b = keys[i + 1]
    u = 1.0 if k == last else min(1.0, t / a["seconds"])
    return (interpolate_view(a.get("viewParams", {}), b.get("viewParams", {}), u),
            interpolate_render(a.get("renderParams", []), b.get("renderParams", []), u))
