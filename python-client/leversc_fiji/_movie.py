"""Movies from captured frames: MP4 through imageio-ffmpeg, or a multi-page RGB TIFF."""

import os
import struct

import numpy as np


class Movie:
    """Collects frames of a figure and writes them when closed.

    >>> with viewer.movie("turn.mp4", fps=10) as m:
    ...     for angle in range(0, 360, 10):
    ...         viewer.view = {"worldRot": rotation(angle)}
    ...         m.capture()
    """

    def __init__(self, viewer, path, fps=10, width=None, height=None):
        ext = os.path.splitext(path)[1].lower()
        if ext not in (".mp4", ".tif", ".tiff"):
            raise ValueError(f"movies are .mp4, .tif or .tiff, not {ext or path!r}")
        self.viewer = viewer
        self.path = path
        self.fps = fps
        self.size = (width, height)
        self.frames = []

    def capture(self):
        """Adds the current view and returns it. (A capture always reflects every change made
        before it, so there is nothing to wait for.)"""
        w, h = self.size
        frame = self.viewer.capture(w, h) if w else self.viewer.capture()
        self.frames.append(frame)
        return frame

    def add(self, frame):
        self.frames.append(np.asarray(frame, dtype=np.uint8))

    def write(self):
        if not self.frames:
            raise ValueError("a movie needs at least one frame")
        if self.path.lower().endswith(".mp4"):
            try:
                import imageio.v2 as imageio
            except ImportError as e:
                raise ImportError("MP4 movies need imageio and imageio-ffmpeg "
                                  "(pip install leversc-fiji[movies])") from e
            # Even sizes for H.264; every frame is kept (no 16-pixel block resizing).
            with imageio.get_writer(self.path, fps=self.fps, codec="libx264", quality=8,
                                    macro_block_size=2) as w:
                for f in self.frames:
                    w.append_data(f[: f.shape[0] // 2 * 2, : f.shape[1] // 2 * 2])
        else:
            write_tiff(self.path, self.frames)
        return self.path

    def __enter__(self):
        return self

    def __exit__(self, kind, *rest):
        if kind is None:
            self.write()


def write_tiff(path, frames):
    """Writes H×W×3 uint8 frames as an uncompressed multi-page RGB TIFF (baseline)."""
    frames = [np.ascontiguousarray(f, dtype=np.uint8) for f in frames]
    h, w = frames[0].shape[:2]
    if any(f.shape != (h, w, 3) for f in frames):
        raise ValueError("all frames must be H×W×3 of one size")
    with open(path, "wb") as out:
        out.write(b"II*\x00")
        out.write(struct.pack("<I", 0))  # patched with the first IFD's offset
        ifd_link = 4
        for f in frames:
            data_offset = out.tell()
            out.write(f.tobytes())
            if out.tell() % 2:
                out.write(b"\x00")
            bits_offset = out.tell()
            out.write(struct.pack("<HHH", 8, 8, 8))
            ifd = out.tell()
            entries = [
                (256, 4, 1, w), (257, 4, 1, h), (258, 3, 3, bits_offset), (259, 3, 1, 1),
                (262, 3, 1, 2), (273, 4, 1, data_offset), (277, 3, 1, 3), (278, 4, 1, h),
                (279, 4, 1, f.nbytes), (284, 3, 1, 1),
            ]
            out.write(struct.pack("<H", len(entries)))
            for tag, kind, count, value in entries:
                out.write(struct.pack("<HHII", tag, kind, count, value) if kind == 4 or count > 1
                          else struct.pack("<HHIHH", tag, kind, count, value, 0))
            next_link = out.tell()
            out.write(struct.pack("<I", 0))
            end = out.tell()
            out.seek(ifd_link)
            out.write(struct.pack("<I", ifd))
            out.seek(end)
            ifd_link = next_link


def read_tiff(path):
    """Reads a TIFF written by :func:`write_tiff` back into a list of H×W×3 frames."""
    with open(path, "rb") as f:
        data = f.read()
    if data[:4] != b"II*\x00":
        raise ValueError("not a little-endian TIFF")
    (offset,) = struct.unpack_from("<I", data, 4)
    frames = []
    while offset:
        (n,) = struct.unpack_from("<H", data, offset)
        tags = {}
        for i in range(n):
            tag, kind, count, value = struct.unpack_from("<HHII", data, offset + 2 + 12 * i)
            if kind == 3 and count == 1:
                value &= 0xFFFF
            tags[tag] = value
        w, h, start, size = tags[256], tags[257], tags[273], tags[279]
        frames.append(np.frombuffer(data, np.uint8, size, start).reshape(h, w, 3))
        (offset,) = struct.unpack_from("<I", data, offset + 2 + 12 * n)
    return frames
