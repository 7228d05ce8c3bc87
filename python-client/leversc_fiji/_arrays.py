"""How the client reads arrays: axes, time points, and the values it sends (SPEC §2, §9)."""

import numpy as np

AXES = "tczyx"
MAX_CHANNELS = 16  # the viewer shows at most 16 channels (GL)


def is_lazy(image):
    """Arrays that are not numpy arrays but index like them (zarr, dask, h5py...): read a time
    point at a time, never as a whole."""
    return (not isinstance(image, np.ndarray) and hasattr(image, "shape")
            and hasattr(image, "dtype") and hasattr(image, "__getitem__"))


def axes_of(image, axes=None, channels=None):
    """The axes of an array as a string of "t", "c", "z", "y", "x", one per dimension.

    Without ``axes``: an array's own ``dims`` (xarray) where it has them; else 5-D is
    (t, c, z, y, x) and 3-D is (z, y, x). A 4-D array is (c, z, y, x) only where that is not a
    guess: its first axis has length 1, or ``channels`` (the number of channel names given)
    says so; any other 4-D shape could be (t, z, y, x) as well and is refused with a message
    that names ``axes=`` (SPEC §9). 2-D images and RGB(A) arrays (a last axis of 3 or 4 uint8
    values) are refused with what to do instead, as is anything else.
    """
    shape = tuple(int(s) for s in image.shape)
    if axes is None and hasattr(image, "dims") and not isinstance(image, np.ndarray):
        dims = [str(d).lower() for d in image.dims]
        named = {"time": "t", "t": "t", "channel": "c", "c": "c", "ch": "c",
                 "z": "z", "y": "y", "x": "x"}
        if all(d in named for d in dims):
            axes = "".join(named[d] for d in dims)
    if axes is None:
        dtype = np.dtype(getattr(image, "dtype", np.float64))
        if len(shape) in (3, 4) and shape[-1] in (3, 4) and dtype == np.uint8:
            kind = "RGB" if shape[-1] == 3 else "RGBA"
            raise ValueError(
                f"an array of shape {shape} with a last axis of {shape[-1]} uint8 values looks "
                f"like {kind} colour: the viewer shows volumes of intensities, so say how to "
                f"read it: axes=\"{'zyxc' if len(shape) == 4 else 'yxc'}\" shows the colour "
                f"components as channels (a 2-D picture needs a z axis too: image[np.newaxis] "
                f"with axes=\"zyxc\"), axes=\"{'tzyx' if len(shape) == 4 else 'zyx'}\" reads "
                f"the last axis as x")
        if len(shape) == 5:
            axes = "tczyx"
        elif len(shape) == 3:
            axes = "zyx"
        elif len(shape) == 4:
            if shape[0] > MAX_CHANNELS:
                raise ValueError(
                    f"a 4-D array of shape {shape} is ambiguous: (c, z, y, x) would mean "
                    f"{shape[0]} channels (the viewer shows at most {MAX_CHANNELS}); if the first "
                    f"axis is time, say so with axes=\"tzyx\"")
            if shape[0] > 1 and channels != shape[0]:
                raise ValueError(
                    f"a 4-D array of shape {shape} is ambiguous: its first axis of {shape[0]} "
                    f"could be time points or channels; say which with axes=\"tzyx\" (time) or "
                    f"axes=\"czyx\" (channels), or give {shape[0]} channel names")
            axes = "czyx"
        elif len(shape) == 2:
            raise ValueError(
                f"a 2-D image of shape {shape} is not a volume: show it as one slice with "
                f"image[np.newaxis] (shape {(1,) + shape}), or name its axes with axes=")
        else:
            raise ValueError(
                f"image must be (t, c, z, y, x), (c, z, y, x) or (z, y, x), got shape {shape}; "
                f"name other layouts with axes=, e.g. axes=\"yx\" or \"ztcyx\"")
    axes = axes.lower()
    if len(axes) != len(shape):
        raise ValueError(f"axes \"{axes}\" name {len(axes)} dimensions, the image has "
                         f"{len(shape)} (shape {shape})")
    for a in axes:
        if a not in AXES:
            raise ValueError(f"axes \"{axes}\": '{a}' is not one of t, c, z, y, x")
        if axes.count(a) > 1:
            raise ValueError(f"axes \"{axes}\" name {a} twice")
    if "y" not in axes or "x" not in axes:
        raise ValueError(f"axes \"{axes}\" must include y and x")
    if 0 in shape:
        raise ValueError(f"image has an empty axis: shape {shape}")
    return axes


def sizes(image, axes):
    """{axis: length} for all five axes (missing ones are 1)."""
    out = {a: 1 for a in AXES}
    for a, n in zip(axes, image.shape):
        out[a] = int(n)
    return out


def time_point(image, axes, t):
    """Time point t as a numpy (c, z, y, x) array: only that point is read from a lazy array."""
    index = tuple(t if a == "t" else slice(None) for a in axes)
    a = np.asarray(image[index])
    rest = [x for x in axes if x != "t"]
    for missing in "czyx":
        if missing not in rest:
            a = a[np.newaxis]
            rest.insert(0, missing)
    return np.transpose(a, [rest.index(x) for x in "czyx"])


class Encoding:
    """How one image's values go on the wire (SPEC §2, §6): uint8 as it is, bool as 0/255;
    uint16 as it is; int8/int16 shifted by the dtype's minimum; other integers shifted by each
    channel's minimum where their range fits 65535 levels; anything else quantized onto
    0…65535 over each channel's [min, max] (NaN as min, which is always transparent). The
    header's ``RawScale`` tells the viewer how to map the codes back, so everything it reports
    (``/pick`` raw, ``ValueRange``, the window's numbers) is in the array's own values."""

    def __init__(self, dtype, lo=None, hi=None):
        self.dtype = np.dtype(dtype)
        d = self.dtype
        if d == np.bool_ or d == np.uint8:
            self.kind, self.bits = ("bool" if d == np.bool_ else "uint8"), 8
        elif d == np.uint16:
            self.kind, self.bits = "uint16", 16
        elif d in (np.int8, np.int16):
            self.kind, self.bits = "shift", 16
            self.offset = np.full(0 if lo is None else len(lo), float(np.iinfo(d).min))
        elif np.issubdtype(d, np.integer) or np.issubdtype(d, np.floating):
            lo = np.asarray(lo, float)
            hi = np.asarray(hi, float)
            self.bits = 16
            if np.issubdtype(d, np.integer) and np.all(hi - lo <= 65535):
                self.kind, self.offset = "shift", lo
            else:
                self.kind, self.lo, self.hi = "quantize", lo, hi
        else:
            raise TypeError(f"cannot show an image of dtype {d}")

    @staticmethod
    def needs_range(dtype):
        """Whether encoding needs each channel's min and max first."""
        d = np.dtype(dtype)
        return not (d in (np.bool_, np.uint8, np.uint16, np.int8, np.int16))

    def encode(self, point):
        """A (c, z, y, x) time point as the uint8 or uint16 values sent."""
        if self.kind == "uint8" or self.kind == "uint16":
            return np.ascontiguousarray(point)
        if self.kind == "bool":
            return point.astype(np.uint8) * 255
        if self.kind == "shift":
            off = np.asarray(self.offset, float).reshape(-1, 1, 1, 1)
            if off.shape[0] != point.shape[0]:
                off = np.full((point.shape[0], 1, 1, 1), float(np.iinfo(self.dtype).min))
            return np.clip(point.astype(np.float64) - off, 0, 65535).astype(np.uint16)
        lo = self.lo.reshape(-1, 1, 1, 1)
        hi = self.hi.reshape(-1, 1, 1, 1)
        span = np.where(hi > lo, hi - lo, 1.0)
        p = point.astype(np.float64)
        p = np.where(np.isfinite(p), p, lo)
        return np.clip(np.rint((p - lo) * 65535.0 / span), 0, 65535).astype(np.uint16)

    def value_range(self, channels):
        """The header's ValueRange, in the array's own values: fixed where the encoding fixes
        it (quantized data spans [lo, hi] by construction), else None (the viewer measures)."""
        if self.kind == "quantize":
            return [[float(a), float(b)] for a, b in zip(self.lo, self.hi)]
        return None

    def raw_scale(self, channels):
        """The header's RawScale, [[offset, step], …]: code q on the wire means
        offset + step·q; None where the codes are the values (uint8, uint16, bool)."""
        if self.kind == "shift":
            off = np.asarray(self.offset, float)
            if off.shape[0] != channels:
                off = np.full(channels, float(np.iinfo(self.dtype).min))
            return [[float(o), 1.0] for o in off]
        if self.kind == "quantize":
            return [[float(a), float(b - a) / 65535.0 if b > a else 1.0]
                    for a, b in zip(self.lo, self.hi)]
        return None


def channel_ranges(image, axes, frames, nan_counts=None):
    """Each channel's finite [min, max] over all time points, reading one point at a time;
    adds each channel's count of NaN voxels to ``nan_counts`` where given."""
    lo = hi = None
    for t in range(frames):
        p = time_point(image, axes, t).astype(np.float64)
        c = p.shape[0]
        flat = p.reshape(c, -1)
        fin = np.isfinite(flat)
        if nan_counts is not None:
            nan_counts += np.isnan(flat).sum(axis=1)
        pmin = np.array([flat[i][fin[i]].min() if fin[i].any() else np.inf for i in range(c)])
        pmax = np.array([flat[i][fin[i]].max() if fin[i].any() else -np.inf for i in range(c)])
        lo = pmin if lo is None else np.minimum(lo, pmin)
        hi = pmax if hi is None else np.maximum(hi, pmax)
    lo = np.where(np.isfinite(lo), lo, 0.0)
    hi = np.where(np.isfinite(hi), hi, lo)
    return lo, hi
