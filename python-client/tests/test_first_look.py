"""The first look (SPEC §2): data shown with no settings is neither a white silhouette nor
black. Measured on the default capture over its *lit* pixels, those whose brightest component
is above 8/255 (visibly not the black background): at most 5 % are *saturated* (a component at
250/255 or more), and their luminance (0.2126 R + 0.7152 G + 0.0722 B, in [0, 1]) has a
standard deviation of at least 0.08. The overlays (plane grid, axes, scale bar) are hidden
for the measure: it is about the volume's pixels, and the grid is drawn saturated yellow."""

import numpy as np
import pytest

import microscopy

LIT = 8 / 255
SATURATED = 250 / 255


def capture(viewer):
    viewer.set_ui(planeGrid="none", axes="none", scaleBar="none")
    return viewer.capture(160, 120)


def look(frame):
    """(lit fraction of the frame, saturated fraction of the lit pixels, luminance spread)."""
    f = frame.astype(np.float64) / 255
    lit = f.max(axis=2) > LIT
    if not lit.any():
        return 0.0, 0.0, 0.0
    sat = (f[lit].max(axis=1) >= SATURATED).mean()
    lum = f[lit] @ np.array([0.2126, 0.7152, 0.0722])
    return lit.mean(), sat, lum.std()


CASES = {
    "uint16 nuclei": lambda: (microscopy.nuclei_uint16(), dict(voxel_size=(0.3, 0.3, 1.0))),
    "float MRI, 1 mm": lambda: (microscopy.mri_float(), dict(voxel_size=(1, 1, 1), unit="mm")),
    "int16 4-D series": lambda: (microscopy.series_int16(), dict(axes="tzyx")),
    "2-channel float": lambda: (microscopy.two_channel_float(), dict(names=["nuclei", "fibres"])),
}


@pytest.mark.parametrize("name", list(CASES))
def test_the_default_capture_is_neither_a_silhouette_nor_black(viewer, name):
    image, kwargs = CASES[name]()
    viewer.show(image, **kwargs)
    lit, sat, spread = look(capture(viewer))
    assert lit > 0.05, f"{name}: only {lit:.1%} of the frame is lit"
    assert sat <= 0.05, f"{name}: {sat:.1%} of the lit pixels are saturated"
    assert spread >= 0.08, f"{name}: luminance spread {spread:.3f}"


def test_the_old_defaults_fail_the_same_measure(viewer):
    """The measure can fail: opaque full-range levels (the settings before the first look)
    make the nuclei's noisy background a white silhouette of the box."""
    nuclei = microscopy.nuclei_uint16()
    nuclei[nuclei == 65535] = 400  # without hot pixels the range is the data's own
    viewer.show(nuclei, voxel_size=(0.3, 0.3, 1.0))
    viewer.set_channel(0, alpha=1, dark=0, bright=1)
    viewer.set_channel(0, color_=[1, 1, 1])
    lit, sat, spread = look(capture(viewer))
    assert sat > 0.05 or spread < 0.08, (lit, sat, spread)


def test_render_params_still_override_the_first_look(viewer):
    viewer.show(microscopy.two_channel_float(), names=["a", "b"])
    first = viewer.render
    assert all(0 < ch["alpha"] < 1 and 0 < ch["dark"] < ch["bright"] for ch in first)
    viewer.render = [{"alpha": 1.0, "dark": 0.0, "bright": 1.0}]
    assert viewer.render[0]["alpha"] == 1.0 and viewer.render[0]["dark"] == 0.0
    assert viewer.render[1] == first[1]
