"""mission.resample: the one image reduction and the one label rule that camera, training and scoring share."""

from __future__ import annotations

import numpy as np
import pytest

from mission.resample import camera_view, label_fractions, reduce_image, resolve_labels


def test_thin_blade_is_soil_and_broad_leaf_stays_at_the_camera_gsd():
    labels = np.zeros((200, 200), np.uint8)
    labels[:, 50] = 2  # a 1 cm blade at 1 cm/px: 0.36 of a 2.78 cm pixel
    labels[100:130, 120:150] = 1  # a 30 cm x 30 cm leaf
    camera = resolve_labels(labels, 1 / 2.78)
    assert not (camera == 2).any()
    leaf = camera == 1
    assert leaf.sum() == pytest.approx(30 * 30 / 2.78**2, rel=0.25)


def test_fractions_sum_to_one_and_ties_go_to_background():
    labels = np.zeros((4, 4), np.uint8)
    labels[:, :1] = 1  # half of each 2 x 2 block in the left column of blocks
    labels[:, 1:2] = 0
    fractions = label_fractions(labels, 0.5)
    assert np.allclose(fractions.sum(-1), 1.0)
    assert fractions[0, 0, 1] == pytest.approx(0.5)
    assert resolve_labels(labels, 0.5)[0, 0] == 0


def test_camera_view_matches_the_camera_emulators_prereduction():
    rng = np.random.default_rng(0)
    image = rng.integers(0, 255, (139, 278, 3), dtype=np.uint8)
    labels = rng.integers(0, 3, (139, 278), dtype=np.uint8)
    reduced, resolved = camera_view(image, labels, raster_gsd_m=0.01, camera_gsd_m=0.0139)
    assert reduced.shape[:2] == resolved.shape == (100, 200)
    assert np.array_equal(reduced, reduce_image(image, 0.01 / 0.0139))
    same, same_labels = camera_view(image, labels, raster_gsd_m=0.0139, camera_gsd_m=0.0139)
    assert same is image and same_labels is labels


def test_bad_factor_and_mismatched_grids_are_programming_errors():
    with pytest.raises(ValueError):
        reduce_image(np.zeros((4, 4), np.uint8), 0.0)
    with pytest.raises(ValueError):
        camera_view(
            np.zeros((4, 4, 3), np.uint8), np.zeros((5, 4), np.uint8), raster_gsd_m=0.01, camera_gsd_m=0.02
        )


def test_camera_view_with_fractions_gives_the_shares_the_labels_were_resolved_from():
    from mission.resample import camera_view_with_fractions

    rng = np.random.default_rng(1)
    image = rng.integers(0, 255, (139, 278, 3), dtype=np.uint8)
    labels = rng.integers(0, 3, (139, 278), dtype=np.uint8)
    reduced, resolved, fractions = camera_view_with_fractions(
        image, labels, raster_gsd_m=0.01, camera_gsd_m=0.0139
    )
    assert np.array_equal(resolved, camera_view(image, labels, raster_gsd_m=0.01, camera_gsd_m=0.0139)[1])
    assert fractions.shape == (100, 200, 3) and fractions.dtype == np.uint8
    assert np.abs(fractions.sum(-1).astype(int) - 255).max() <= 2
    expected = np.round(label_fractions(labels, 0.01 / 0.0139) * 255)
    assert np.array_equal(fractions, expected.astype(np.uint8))
    assert camera_view_with_fractions(image, labels, raster_gsd_m=0.0139, camera_gsd_m=0.0139)[2] is None
