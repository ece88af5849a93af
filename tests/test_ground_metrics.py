"""IoU, coverage and SSIM on cases small enough to compute by hand."""

import math

import numpy as np
import pytest

from ground_tools.scoring.metrics import (
    BACKGROUND,
    CROP,
    WEED,
    confusion_matrix,
    coverage_fraction,
    iou_per_class,
    ssim_histogram,
    ssim_map,
)


def test_iou_hand_computed_with_uncovered_pixels_as_background():
    truth = np.array([[1, 1, 0, 0], [1, 1, 0, 2], [0, 0, 0, 2], [0, 0, 0, 0]], np.uint8)
    predicted = np.array([[1, 1, 0, 0], [1, 0, 1, 2], [0, 0, 0, 2], [1, 0, 0, 0]], np.uint8)
    covered = np.ones_like(truth, bool)
    covered[3, 0] = False  # the model's crop there was never seen: it counts as background
    covered[2, 3] = False  # and this weed pixel was missed
    iou = iou_per_class(predicted, truth, covered=covered)
    # crop: predicted {(0,0),(0,1),(1,0),(1,2)} vs truth {(0,0),(0,1),(1,0),(1,1)}: 3 / 5
    assert iou[CROP] == pytest.approx(3 / 5)
    # weed: predicted {(1,3)} (the (2,3) pixel is uncovered) vs truth {(1,3),(2,3)}: 1 / 2
    assert iou[WEED] == pytest.approx(1 / 2)


def test_iou_only_over_valid_pixels_and_none_for_an_absent_class():
    truth = np.array([[1, 0], [0, 0]], np.uint8)
    predicted = np.array([[1, 1], [0, 0]], np.uint8)
    valid = np.array([[True, False], [True, True]])
    iou = iou_per_class(predicted, truth, valid=valid, classes=(CROP, WEED, BACKGROUND))
    assert iou[CROP] == 1.0  # the false crop pixel lies outside the field
    assert iou[WEED] is None  # no weed anywhere: IoU undefined, not 0 or 1
    assert iou[BACKGROUND] == 1.0


def test_iou_rejects_arrays_on_different_grids():
    with pytest.raises(ValueError, match="one grid"):
        iou_per_class(np.zeros((2, 2), np.uint8), np.zeros((2, 3), np.uint8))


def test_coverage_hand_computed():
    covered = np.array([[1, 1, 0], [0, 1, 0]], bool)
    region = np.array([[1, 1, 1], [1, 0, 0]], bool)
    assert coverage_fraction(covered, region) == pytest.approx(2 / 4)
    assert coverage_fraction(covered) == pytest.approx(3 / 6)
    assert coverage_fraction(covered, np.zeros_like(region)) == 0.0


def test_ssim_of_an_image_with_itself_is_one_everywhere():
    rng = np.random.default_rng(0)
    image = rng.integers(0, 256, (40, 50, 3), dtype=np.uint8)
    result = ssim_map(image, image)
    assert result.mean == pytest.approx(1.0)
    assert np.allclose(result.map, 1.0, atol=1e-5)


def test_ssim_of_two_flat_images_is_the_luminance_term():
    # Flat images: both variances and the covariance vanish, so SSIM = (2 a b + C1) / (a^2 + b^2 + C1)
    # with C1 = (0.01 * 255)^2 (Wang et al.'s K1 = 0.01, L = 255), at every pixel.
    a, b = 100.0, 110.0
    c1 = (0.01 * 255) ** 2
    expected = (2 * a * b + c1) / (a * a + b * b + c1)
    result = ssim_map(np.full((30, 30), a, np.uint8), np.full((30, 30), b, np.uint8))
    assert result.mean == pytest.approx(expected, rel=1e-5)
    assert expected == pytest.approx(0.99548, abs=1e-5)


def test_ssim_map_is_reported_only_where_the_mosaic_covers():
    rng = np.random.default_rng(1)
    reference = rng.integers(0, 256, (40, 40), dtype=np.uint8)
    test = reference.copy()
    test[:, 20:] = 0  # the right half was never covered: its zeros must not lower the score
    mask = np.zeros((40, 40), bool)
    mask[:, :20] = True
    result = ssim_map(reference, test, mask=mask)
    assert result.mean == pytest.approx(1.0, abs=1e-5)
    assert np.isnan(result.map[:, 20:]).all()
    noisy = np.clip(reference.astype(int) + rng.normal(0, 40, reference.shape), 0, 255).astype(np.uint8)
    assert ssim_map(reference, noisy, mask=mask).mean < 0.9


def test_ssim_histogram_counts_the_scored_pixels():
    image = np.full((20, 20), 120, np.uint8)
    mask = np.zeros((20, 20), bool)
    mask[:5] = True
    hist = ssim_histogram(ssim_map(image, image, mask=mask), bins=10)
    assert hist["count"] == 100
    assert math.isclose(sum(hist["fraction"]), 1.0)
    assert hist["fraction"][-1] == 1.0  # all in the top bin [0.8, 1.0]


def test_confusion_matrix_hand_computed():
    truth = np.array([0, 1, 2, 2, 1])
    predicted = np.array([0, 2, 2, 1, 1])
    expected = np.array([[1, 0, 0], [0, 1, 1], [0, 1, 1]])
    assert (confusion_matrix(predicted, truth) == expected).all()


def test_thin_class_counts_split_thin_from_wide_and_tolerate_one_pixel():
    from ground_tools.scoring.metrics import thin_class_counts

    truth = np.zeros((10, 10), dtype=np.uint8)
    truth[0:5, 1] = 2  # a 1-px blade: thin
    truth[5:9, 5:9] = 2  # a 4 x 4 leaf: wide
    predicted = np.zeros_like(truth)
    predicted[0:5, 2] = 2  # the blade, one pixel to the side
    predicted[5:9, 5:9] = 2
    predicted[0, 9] = 2  # a call far from any weed
    counts = thin_class_counts(predicted, truth, 2)
    assert (counts.truth, counts.thin, counts.thin_found, counts.wide_found) == (21, 5, 0, 16)
    assert (counts.false_calls, counts.false_calls_next_to_truth) == (6, 5)
    assert (counts.found_within_1px, counts.false_calls_beyond_1px) == (21, 1)
    assert counts.iou == pytest.approx(16 / 27)
    assert counts.iou_within_1px == pytest.approx(21 / 22)
    both = counts + counts
    assert both.truth == 42 and both.iou == pytest.approx(counts.iou)
