"""Label images from numpy (SPEC §4 "Label channels", §9): ``show(image, labels=mask)`` and
the per-channel ``labels=`` option, against the real viewer."""

import numpy as np
import pytest

from voxel_pick import pick_voxel


def nuclei(z=8, y=12, x=14, seed=4):
    """Touching blocks of ids (0 around them, up to a few hundred) and a float image of them."""
    rng = np.random.default_rng(seed)
    zz, yy, xx = np.meshgrid(np.arange(z), np.arange(y), np.arange(x), indexing="ij")
    mask = (1 + (xx // 4) + 5 * (yy // 4) + 20 * (zz // 3)) * 13 % 401
    mask[:, :, :2] = 0
    image = (mask > 0) * 100.0 + rng.normal(0, 5, mask.shape)
    return image.astype(np.float32), mask.astype(np.int32)


VOXELS = [(3, 2, 1), (9, 5, 4), (13, 11, 7), (0, 0, 0), (6, 8, 2)]


class TestLabels:
    def test_a_labels_array_is_shown_beside_the_image_as_a_label_channel(self, viewer):
        image, mask = nuclei()
        img = viewer.show(image, labels=mask)
        assert img["NumberOfChannels"] == 2
        render = viewer.render
        assert [c["labels"] for c in render] == [False, True]
        assert render[1]["alpha"] == 1.0
        for (x, y, z) in VOXELS:
            p = pick_voxel(viewer, x, y, z)
            assert p["raw"][1] == int(mask[z, y, x]), (x, y, z)
            assert isinstance(p["raw"][1], int)
            assert abs(p["raw"][0] - image[z, y, x]) < 0.01

    def test_a_channel_of_the_image_itself_can_be_marked_as_labels(self, viewer):
        image, mask = nuclei(seed=5)
        both = np.stack([image.astype(np.int32), mask])  # (c, z, y, x)
        viewer.show(both, axes="czyx", labels=[False, True])
        assert [c["labels"] for c in viewer.render] == [False, True]
        viewer.show(mask, labels=0)
        assert [c["labels"] for c in viewer.render] == [True]
        p = pick_voxel(viewer, 9, 5, 4)
        assert p["raw"] == [int(mask[4, 5, 9])]

    def test_a_label_frame_shows_many_ids_colours(self, viewer):
        image, mask = nuclei(seed=6)
        viewer.show(image, labels=mask)
        viewer.render = [{"alpha": 0.0}]
        frame = viewer.capture(96, 72)
        colours = {tuple(p) for p in frame.reshape(-1, 3) if p.any()}
        assert len(colours) > 20, len(colours)

    def test_bad_labels_are_refused_before_anything_is_sent(self, viewer):
        image, mask = nuclei()
        viewer.show(image, labels=mask)
        before = viewer.info["image"]["NumberOfChannels"]
        with pytest.raises(ValueError, match="shape"):
            viewer.show(image, labels=mask[:, :, :5])
        with pytest.raises(TypeError, match="integer"):
            viewer.show(image, labels=mask.astype(np.float32))
        with pytest.raises(ValueError, match="channel 3"):
            viewer.show(image, labels=3)
        with pytest.raises(ValueError, match="flags"):
            viewer.show(np.stack([image, image]), axes="czyx", labels=[True])
        assert viewer.info["image"]["NumberOfChannels"] == before
