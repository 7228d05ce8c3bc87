"""Reading a voxel back through the viewer's /pick, shared by the client's tests."""

import numpy as np


def pick_voxel(viewer, x, y, z):
    """The pick at a voxel: the plane goes through it and the view is panned so that the
    centre pixel's ray passes through it."""
    img = viewer.info["image"]
    dims = np.array(img["Dimensions"], float)
    size = np.array(img["PixelPhysicalSize"], float)
    extent = (dims * size).max()
    world = (np.array([x, y, z]) + 0.5 - dims / 2) * size * 2 / extent
    viewer.set_view(planeCenter=[x, y, z], zoom=0.0, worldRot=np.eye(4).ravel().tolist(),
                    pan=[-world[0], -world[1]])
    p = viewer.pick(399.5, 299.5)  # the centre of the 800×600 view
    assert p["voxel"] == [x, y, z] and p["inside"]
    return p
