"""Python client for Leversc Viewer for Fiji.

>>> import numpy as np, leversc_fiji
>>> v = leversc_fiji.Viewer(figure=1)          # starts a viewer if none answers (a window under a display)
>>> v.show(np.random.rand(2, 40, 128, 128), voxel_size=(0.5, 0.5, 1.0), names=["a", "b"])
>>> v.view = {"zoom": 0.4}                      # partial updates keep the other fields
>>> frame = v.capture()                         # H×W×3 uint8
"""

from ._client import (IgnoredFieldsWarning, Viewer, ViewerError, display_reachable,
                      normalize_channels)
from ._movie import Movie, write_tiff, read_tiff
from ._keyframes import load_keyframes, frame_count, keyframe_params

__all__ = ["Viewer", "ViewerError", "IgnoredFieldsWarning", "display_reachable", "Movie", "normalize_channels", "write_tiff", "read_tiff",
           "load_keyframes", "frame_count", "keyframe_params"]
