"""The peer run of the benchmarks: napari renders the same volume at the same frame size.

Run by `bash scripts/bench` (through the Java benchmarks, so that both viewers are timed in one
run on one display). Reads the raw channels the benchmark wrote, shows each as a translucent
3-D layer whose colormap carries the viewer's opacity curve (napari's stock colormaps are
opaque at every value, which hides everything behind the first sample), samples at the
viewer's step (STEP voxels), and prints one JSON line: median frame milliseconds, covered pixel
fraction and the versions involved.

    python napari_frames.py RAW X Y Z CHANNELS FRAME TRANSFER_JSON REPS [FRAME_PNG [STEP]]

TRANSFER_JSON lists, a channel each, {"color": [r, g, b], "alpha": [256 opacities]} (the
opacity of one sample at STEP, which vispy does not correct for its step). STEP is the sample
spacing in voxels (vispy's relative_step_size), 1 by default.
"""

import json
import statistics
import sys
import time

import numpy as np


def main(argv):
    raw, sx, sy, sz, channels, frame, transfer, reps = argv[:8]
    sx, sy, sz, channels, frame, reps = map(int, (sx, sy, sz, channels, frame, reps))
    with open(transfer) as f:
        transfer = json.load(f)
    data = np.fromfile(raw, dtype=np.uint8).reshape(channels, sz, sy, sx)

    import napari
    import vispy
    from napari.utils.colormaps import Colormap

    viewer = napari.Viewer(show=True, ndisplay=3)
    layers = []
    for c in range(channels):
        alpha = np.asarray(transfer[c]["alpha"])
        rgba = np.empty((alpha.size, 4))
        rgba[:, :3] = transfer[c]["color"]
        rgba[:, 3] = alpha
        ramp = Colormap(rgba, controls=np.linspace(0, 1, alpha.size), name=f"ramp{c}")
        layers.append(
            viewer.add_image(
                data[c],
                name=f"channel {c + 1}",
                rendering="translucent",
                blending="translucent" if c == 0 else "additive",
                colormap=ramp,
                contrast_limits=(0, 255),
            )
        )
    canvas = viewer.window._qt_viewer.canvas
    step = float(argv[9]) if len(argv) > 9 else 1.0
    for layer in layers:
        # The viewer's step: 1 / sampleRate voxels on unit voxels.
        canvas.layer_to_visual[layer].node.relative_step_size = step

    camera = viewer.scene.camera if hasattr(viewer, "scene") else viewer.camera

    # The canvas at the frame size, drawn by vispy into an offscreen buffer and read back: one
    # draw a frame. (viewer.screenshot(size=...) resizes the widget and draws more than once.)
    canvas.size = (frame, frame)
    scene = canvas._scene_canvas

    def render(k):
        camera.angles = (20 + k, 35, 15)
        return scene.render()

    img = render(0)
    times = []
    for k in range(reps):
        t0 = time.perf_counter()
        img = render(k + 1)
        times.append((time.perf_counter() - t0) * 1000)
    if len(argv) > 8:
        import imageio.v3 as iio

        iio.imwrite(argv[8], img)
    covered = float((img[..., :3].max(axis=2) > 8).mean())

    from vispy.gloo import gl

    print(
        json.dumps(
            {
                "ms": statistics.median(times),
                "covered": covered,
                "shape": list(img.shape),
                "napari": napari.__version__,
                "vispy": vispy.__version__,
                "gl": gl.glGetParameter(gl.GL_RENDERER),
            }
        ),
        flush=True,
    )
    viewer.close()


if __name__ == "__main__":
    main(sys.argv[1:])
