"""Generated stand-ins for real data (nothing is downloaded): dense noisy backgrounds with
bright structures, as a fluorescence stack, an MRI head, a 4-D int16 series and a two-channel
float stack look, so the first look is tested on what users show, not on a clean phantom."""

import numpy as np


def _grid(z, y, x):
    return np.meshgrid(np.arange(z), np.arange(y), np.arange(x), indexing="ij")


def _blobs(rng, shape, count, radius, anisotropy=(1, 1, 1)):
    """Sum of `count` soft ellipsoids with random centres, radii and brightnesses in [0.5, 1]."""
    z, y, x = shape
    zz, yy, xx = _grid(z, y, x)
    out = np.zeros(shape)
    for _ in range(count):
        c = rng.uniform(0.1, 0.9, 3) * shape
        r = radius * rng.uniform(0.7, 1.3, 3) / np.asarray(anisotropy, float)
        d = ((zz - c[0]) / r[0]) ** 2 + ((yy - c[1]) / r[1]) ** 2 + ((xx - c[2]) / r[2]) ** 2
        out = np.maximum(out, rng.uniform(0.5, 1.0) / (1 + np.exp(np.minimum((d - 1) * 6, 50))))
    return out


def nuclei_uint16(seed=0, shape=(32, 72, 72)):
    """Fluorescent nuclei: camera offset ~400 with shot and read noise everywhere, ~40 textured
    nuclei up to ~4000, a few hot pixels; z sampled coarser than x, y."""
    rng = np.random.default_rng(seed)
    nuc = _blobs(rng, shape, 40, 6.0, anisotropy=(2, 1, 1))
    texture = 1 + 0.25 * rng.standard_normal(shape)
    signal = 400 + 3500 * nuc * texture
    a = rng.poisson(np.clip(signal, 0, None)) + rng.normal(0, 12, shape)
    a = np.clip(a, 0, 65535).astype(np.uint16)
    hot = rng.integers(0, a.size, 6)
    a.flat[hot] = 65535
    return a


def mri_float(seed=1, shape=(48, 60, 52)):
    """An MRI head, float, 1 mm voxels: Rician-like noise in the air, a bright scalp/skull
    shell, grey and white matter with texture, dark ventricles."""
    rng = np.random.default_rng(seed)
    z, y, x = shape
    zz, yy, xx = _grid(z, y, x)
    c = np.array(shape) / 2
    r = (((zz - c[0]) / (0.42 * z)) ** 2 + ((yy - c[1]) / (0.45 * y)) ** 2
         + ((xx - c[2]) / (0.42 * x)) ** 2) ** 0.5
    head = np.where(r < 1.0, 1.0, 0.0)
    scalp = np.where((r > 0.86) & (r < 1.0), 1.0, 0.0)
    brain = np.where(r < 0.84, 1.0, 0.0)
    white = (np.sin(zz / 3.1) * np.sin(yy / 2.7) * np.sin(xx / 3.4) > 0.1) & (r < 0.7)
    ventricle = (np.abs(yy - c[1]) < 3) & (np.abs(xx - c[2]) < 6) & (np.abs(zz - c[0]) < 8)
    img = 0.0 * head
    img = img + scalp * 220.0
    img = img + brain * 90.0 + white * 50.0
    img = np.where(ventricle, 25.0, img)
    img = img * (1 + 0.08 * rng.standard_normal(shape))
    noise = rng.normal(0, 6, shape + (2,))
    img = np.hypot(img + noise[..., 0], noise[..., 1])  # magnitude: Rician
    return img.astype(np.float32)


def series_int16(seed=2, frames=3, shape=(24, 56, 56)):
    """A 4-D (t, z, y, x) int16 series: background around −900 with noise (an offset signed
    sensor), bright structures that move between time points."""
    rng = np.random.default_rng(seed)
    out = np.empty((frames,) + shape, np.int16)
    for t in range(frames):
        s = _blobs(np.random.default_rng(seed * 10 + t), shape, 12, 5.0)
        a = -900 + 2200 * s * (1 + 0.2 * rng.standard_normal(shape)) + rng.normal(0, 25, shape)
        out[t] = np.clip(a, -32768, 32767).astype(np.int16)
    return out


def two_channel_float(seed=3, shape=(28, 64, 64)):
    """Two float channels (c, z, y, x): nuclei on a noisy offset, and thin bright filaments on
    a dimmer noisy offset."""
    rng = np.random.default_rng(seed)
    nuc = 0.1 + 0.9 * _blobs(rng, shape, 25, 5.0) + rng.normal(0, 0.03, shape)
    z, y, x = shape
    zz, yy, xx = _grid(z, y, x)
    fil = np.zeros(shape)
    for _ in range(14):
        p = rng.uniform(0, 1, 3) * shape
        d = rng.normal(size=3)
        d /= np.linalg.norm(d)
        v = np.stack([zz - p[0], yy - p[1], xx - p[2]])
        along = np.tensordot(d, v, axes=1)
        perp2 = (v ** 2).sum(axis=0) - along ** 2
        fil = np.maximum(fil, np.exp(-perp2 / 2.0))
    mem = 2.0 + 30.0 * fil + rng.normal(0, 1.0, shape)
    return np.stack([nuc, mem]).astype(np.float32)
