import numpy as np
import pytest

from companion.law.g_law import ClExpectation, KeyPoints, g_value
from companion.law.speed_law import CrConditionedLaw, OverFomoLaw
from companion.perception.segmenter import frame_metrics
from ground_tools.calibration.key_points import (
    CalibrationError,
    band_edge_g,
    calibrate_cr_conditioned,
    calibrate_key_points,
    cl_at_speed,
    fit_cl_expectation,
    isotonic_fit,
)
from ground_tools.calibration.probabilities import (
    apply_temperature,
    expected_calibration_error,
    fit_temperature,
    reliability_bins,
    sample_pixels,
    softmax,
)
from ground_tools.calibration.speed_sweep import (
    calibration_speeds,
    measure_cl_by_blur,
    measure_cl_by_speed,
    sweep_speeds,
)
from mission.errors import UserError
from mission.motion_blur import blur_length_px

# DESIGN.md's measured table: mean cl of a well-trained, uncalibrated model against blur length (px).
CL_BY_BLUR = {1: 0.972, 3: 0.967, 5: 0.943, 7: 0.925, 9: 0.909, 11: 0.899}
# Blur L = 2 v - 3 px, so speed v = (L + 3) / 2 (2 m/s has L = 1).
CL_BY_SPEED = {(length + 3) / 2: cl for length, cl in CL_BY_BLUR.items()}


def test_the_table_speeds_have_the_table_blur():
    for speed, cl in CL_BY_SPEED.items():
        assert CL_BY_BLUR[int(blur_length_px(speed))] == cl


# --- temperature scaling ------------------------------------------------------------------------------


def _overconfident_pixels(seed=0, n=20_000, classes=3, sharpen=3.0):
    """Logits whose softmax is the true class distribution, then sharpened by `sharpen`."""
    rng = np.random.default_rng(seed)
    true_logits = rng.normal(0.0, 1.5, size=(n, classes))
    true_probs = softmax(true_logits)
    labels = (rng.random(n)[:, None] > np.cumsum(true_probs, axis=1)).sum(axis=1)
    return true_logits * sharpen, labels


def test_fit_temperature_undoes_a_known_sharpening_and_lowers_ece():
    logits, labels = _overconfident_pixels()
    temperature = fit_temperature(logits, labels)
    assert temperature == pytest.approx(3.0, rel=0.08)
    before = expected_calibration_error(softmax(logits), labels)
    after = expected_calibration_error(apply_temperature(logits, temperature), labels)
    assert before > 0.1
    assert after < 0.03


def test_fit_temperature_on_image_layout_is_deterministic_and_subsamples():
    logits, labels = _overconfident_pixels(n=4 * 50 * 60, sharpen=0.5)  # underconfident: T < 1
    image_logits = logits.reshape(4, 50, 60, 3).transpose(0, 3, 1, 2)  # (N, C, H, W)
    image_labels = labels.reshape(4, 50, 60)
    t1 = fit_temperature(image_logits, image_labels, max_pixels=5000, seed=1)
    t2 = fit_temperature(image_logits, image_labels, max_pixels=5000, seed=1)
    assert t1 == t2
    assert t1 == pytest.approx(0.5, rel=0.15)
    channel_last = fit_temperature(
        image_logits.transpose(0, 2, 3, 1), image_labels, class_axis=-1, max_pixels=5000, seed=1
    )
    assert channel_last == pytest.approx(t1, rel=1e-6)


def test_apply_temperature_is_a_softmax_of_scaled_logits():
    logits = np.array([[2.0, 0.0, -1.0]])
    probs = apply_temperature(logits, 2.0)
    expected = np.exp([1.0, 0.0, -0.5]) / np.exp([1.0, 0.0, -0.5]).sum()
    assert probs == pytest.approx(expected[None, :], abs=1e-6)
    assert probs.dtype == np.float32
    with pytest.raises(CalibrationError):
        apply_temperature(logits, 0.0)


def test_ece_on_hand_built_bins():
    # 10 pixels at confidence 0.9, 5 right: |0.5 - 0.9| = 0.4; 10 at 0.6, 6 right: 0.0.
    probs = np.array([[0.9, 0.05, 0.05]] * 10 + [[0.6, 0.3, 0.1]] * 10)
    labels = np.array([0] * 5 + [1] * 5 + [0] * 6 + [2] * 4)
    assert expected_calibration_error(probs, labels, bins=10) == pytest.approx(0.2)
    bins = reliability_bins(probs, labels, bins=10)
    assert bins.counts.sum() == 20 and np.isnan(bins.accuracy[0])
    assert expected_calibration_error(np.array([[1.0, 0.0, 0.0]]), np.array([0])) == 0.0


def test_ignored_and_bad_labels():
    probs = np.array([[0.9, 0.1], [0.8, 0.2]])
    assert expected_calibration_error(probs, np.array([0, 255]), ignore_index=255, bins=10) == pytest.approx(
        0.1
    )
    with pytest.raises(CalibrationError, match="class indices"):
        expected_calibration_error(probs, np.array([0, 3]))
    with pytest.raises(CalibrationError, match="do not match"):
        fit_temperature(probs, np.array([0, 1, 1]))


# --- law key points -----------------------------------------------------------------------------------


def test_paper_points_speed_up_everywhere_on_an_uncalibrated_model():
    """The problem DESIGN.md measured: cl never drops near 0.75, so the paper's law always says faster."""
    law = OverFomoLaw()
    assert all(law.G(0.25, cl) > 0 for cl in CL_BY_BLUR.values())


@pytest.mark.parametrize("nominal", [3.0, 4.0, 5.0, 6.0])
def test_calibrated_points_come_from_the_band(nominal):
    kp = calibrate_key_points(CL_BY_SPEED, nominal=nominal, q=1.0)
    assert kp.cl_points == pytest.approx(
        (CL_BY_SPEED[nominal + 1], CL_BY_SPEED[nominal], CL_BY_SPEED[nominal - 1])
    )
    assert kp.cr_points == KeyPoints.paper().cr_points
    assert kp.w1_centre == pytest.approx(CL_BY_SPEED[nominal])
    assert kp.w1_half_width < min(kp.cl_points[1] - kp.cl_points[0], kp.cl_points[2] - kp.cl_points[1])


def test_calibrated_points_for_nominal_4_are_the_squeezed_range():
    kp = calibrate_key_points(CL_BY_SPEED, nominal=4.0, q=1.0)
    assert kp.cl_points == pytest.approx((0.925, 0.943, 0.967))


@pytest.mark.parametrize("nominal", [3.0, 4.0, 5.0, 6.0])
@pytest.mark.parametrize("cr", [0.2, 0.25, 0.3, 0.45])
def test_calibrated_law_slows_a_blurred_vegetated_frame_and_speeds_up_a_sharp_one(nominal, cr):
    q = 1.0
    kp = calibrate_key_points(CL_BY_SPEED, nominal=nominal, q=q)
    edges = band_edge_g(kp, CL_BY_SPEED, nominal=nominal, q=q, cr=cr)
    assert edges["fast"] < 0 < edges["slow"]
    assert edges["nominal"] < 0  # at the nominal's own blur the vegetation decides: lush -> slower
    # A frame a little off the mean keeps the sign: anything nearer the band edge than w1's reach.
    lo, mid, hi = kp.cl_points
    for share in (0.0, 0.25, 0.45):
        assert g_value(cr, lo + share * (mid - lo), kp) < 0
        assert g_value(cr, hi - share * (hi - mid), kp) > 0
    # ... and beyond the ends, too (sharper than at nominal - q, blurrier than at nominal + q).
    assert g_value(cr, hi + 0.01, kp) > 0 and g_value(cr, lo - 0.01, kp) < 0


def test_calibrated_law_keeps_the_vegetation_term_at_the_nominal():
    kp = calibrate_key_points(CL_BY_SPEED, nominal=4.0, q=1.0)
    mid = kp.cl_points[1]
    assert g_value(0.05, mid, kp) > 0 > g_value(0.35, mid, kp)


def test_speeds_between_measurements_are_interpolated():
    assert cl_at_speed(CL_BY_SPEED, 3.5) == pytest.approx((0.967 + 0.943) / 2)
    kp = calibrate_key_points(CL_BY_SPEED, nominal=4.0, q=0.5)
    assert kp.cl_points == pytest.approx(((0.943 + 0.925) / 2, 0.943, (0.967 + 0.943) / 2))


def test_custom_cr_points_are_kept():
    kp = calibrate_key_points(CL_BY_SPEED, nominal=4.0, q=1.0, cr_points=(0.0, 0.1, 0.3))
    assert kp.cr_points == (0.0, 0.1, 0.3)


@pytest.mark.parametrize(
    "cl_by_speed,nominal,q,match",
    [
        ({3.0: 0.95, 4.0: 0.96, 5.0: 0.94}, 4.0, 1.0, "does not fall with blur"),
        ({3.0: 0.95, 4.0: 0.95, 5.0: 0.94}, 4.0, 1.0, "does not fall with blur"),
        (CL_BY_SPEED, 6.5, 1.0, "no cl measured near 7.5"),
        ({1.0: 0.97, 2.0: 0.97, 3.0: 0.96}, 2.0, 1.0, "blur does not grow"),
        ({}, 4.0, 1.0, "no cl measurements"),
        ({3.0: float("nan"), 4.0: 0.9, 5.0: 0.8}, 4.0, 1.0, "NaN"),
        (CL_BY_SPEED, 4.0, 0.0, "q > 0"),
        (CL_BY_SPEED, 4.0, 5.0, "q must be"),
    ],
)
def test_unusable_measurements_are_user_errors(cl_by_speed, nominal, q, match):
    with pytest.raises(UserError, match=match):
        calibrate_key_points(cl_by_speed, nominal=nominal, q=q)


def test_calibration_speeds_span_the_band():
    assert calibration_speeds(4.0, 1.0) == (3.0, 3.5, 4.0, 4.5, 5.0)
    assert calibration_speeds(3.0, 1.0, steps=1) == (2.0, 3.0, 4.0)


# --- measuring cl against speed with a stand-in model ------------------------------------------------


class GreennessSegmenter:
    """A stand-in model: vegetation probability is the green channel, so blur smears edges into doubt."""

    def probabilities(self, rgb):
        green = rgb[..., 1].astype(np.float32) / 255.0
        return np.stack([1.0 - green, 0.8 * green, 0.2 * green], axis=-1)


def _plant_frames(count=3, seed=7):
    rng = np.random.default_rng(seed)
    frames = []
    for _ in range(count):
        frame = np.zeros((48, 64, 3), dtype=np.uint8)
        for _ in range(12):
            row, col = rng.integers(0, 44), rng.integers(0, 60)
            frame[row : row + rng.integers(2, 5), col : col + rng.integers(2, 5), 1] = 255
        frames.append(frame)
    return frames


def test_measured_cl_falls_with_speed_and_calibrates_a_law():
    frames = _plant_frames()
    speeds = calibration_speeds(4.0, 1.0)
    sweep = sweep_speeds(GreennessSegmenter(), frames, speeds)
    assert sweep.blur_px == (3.0, 4.0, 5.0, 6.0, 7.0)
    assert sweep.cl.shape == (5, 3)
    assert sweep.frames_where_cl_falls == 1.0
    cl_by_speed = sweep.cl_by_speed
    assert list(cl_by_speed.values()) == sorted(cl_by_speed.values(), reverse=True)
    assert measure_cl_by_speed(GreennessSegmenter(), frames, speeds) == cl_by_speed
    kp = calibrate_key_points(cl_by_speed, nominal=4.0, q=1.0)
    edges = band_edge_g(kp, cl_by_speed, nominal=4.0, q=1.0, cr=0.25)
    assert edges["fast"] < 0 < edges["slow"]
    assert [row["speed_mps"] for row in sweep.table()] == list(speeds)


def test_cl_by_blur_length_matches_cl_by_the_speed_of_that_blur():
    frames = _plant_frames(count=2)
    by_blur = measure_cl_by_blur(GreennessSegmenter(), frames, [1, 3, 5])
    by_speed = measure_cl_by_speed(GreennessSegmenter(), frames, [2.0, 3.0, 4.0])
    assert list(by_blur) == [1.0, 3.0, 5.0]
    assert list(by_blur.values()) == pytest.approx(list(by_speed.values()))
    with pytest.raises(CalibrationError):
        measure_cl_by_blur(GreennessSegmenter(), frames, [0.5])


class OnboardMetricsSegmenter(GreennessSegmenter):
    """A segmenter with its own onboard (cr, cl), as companion.perception.segmenter.Segmenter.metrics."""

    def metrics(self, rgb):
        return 0.5, 0.9 - float(rgb.std()) / 1000.0


def test_a_segmenters_own_onboard_metrics_are_what_gets_measured():
    frames = _plant_frames(count=1)
    sweep = sweep_speeds(OnboardMetricsSegmenter(), frames, [2.0, 4.0])
    assert sweep.cr.tolist() == [[0.5], [0.5]]
    assert sweep.cl[0, 0] == pytest.approx(0.9 - frames[0].std() / 1000.0)
    with_probabilities = sweep_speeds(OnboardMetricsSegmenter(), frames, [2.0, 4.0], metrics=frame_metrics)
    assert with_probabilities.cr[0, 0] != 0.5


def test_pixels_sampled_per_frame_fit_the_same_temperature():
    logits, labels = _overconfident_pixels(n=4 * 50 * 60)
    frames = logits.reshape(4, 50, 60, 3).transpose(0, 3, 1, 2)  # per frame C x H x W, as Segmenter.logits
    frame_labels = labels.reshape(4, 50, 60)
    pairs = [
        sample_pixels(f, lab, 2000, seed=i)
        for i, (f, lab) in enumerate(zip(frames, frame_labels, strict=True))
    ]
    rows = np.concatenate([r for r, _ in pairs])
    assert rows.shape == (8000, 3)
    sampled = fit_temperature(rows, np.concatenate([lab for _, lab in pairs]))
    assert sampled == pytest.approx(fit_temperature(logits, labels), rel=0.1)


# --- the cr-conditioned law's calibration ---------------------------------------------------------------


def test_isotonic_fit_pools_adjacent_violators():
    assert isotonic_fit(np.array([1.0, 3.0, 2.0, 4.0]), np.ones(4)).tolist() == [1.0, 2.5, 2.5, 4.0]
    assert isotonic_fit(np.array([1.0, 3.0, 2.0]), np.array([1.0, 1.0, 3.0])).tolist() == [1.0, 2.25, 2.25]
    assert isotonic_fit(np.array([4.0, 2.0, 3.0, 1.0]), np.ones(4), increasing=False).tolist() == [
        4.0,
        2.5,
        2.5,
        1.0,
    ]


def _content_and_noise(rng, frames, slope):
    cr = rng.uniform(0.1, 0.6, frames)
    return cr, np.clip(0.80 + slope * cr + rng.normal(0.0, 0.005, frames), 0.0, 1.0)


@pytest.mark.parametrize("slope", [0.15, -0.15])
def test_the_expectation_follows_cl_against_cr_either_way_and_averages_out(slope):
    cr, cl = _content_and_noise(np.random.default_rng(0), 200, slope)
    expectation = fit_cl_expectation(cr, cl, knots=5)
    assert len(expectation.cr_knots) == 5
    assert expectation.cr_knots[0] == pytest.approx(cr.min()) and expectation.cr_knots[-1] == pytest.approx(
        cr.max()
    )
    steps = np.diff(expectation.cl_knots)
    assert np.all(steps >= 0) if slope > 0 else np.all(steps <= 0)
    predicted = np.array([expectation.expected(c) for c in cr])
    assert np.mean(cl - predicted) == pytest.approx(0.0, abs=1e-12)
    for c in (0.2, 0.35, 0.5):
        assert expectation.expected(c) == pytest.approx(0.80 + slope * c, abs=0.006)
    assert np.std(cl - predicted) < 0.3 * np.std(cl)  # what is left is about the noise (0.005)


def test_a_flat_relation_gives_a_flat_expectation_and_few_distinct_cr_fewer_knots():
    flat = fit_cl_expectation([0.1, 0.2, 0.3, 0.4], [0.84, 0.84, 0.84, 0.84], knots=3)
    assert flat.cl_knots == pytest.approx((0.84, 0.84, 0.84)) and flat.cr_knots == pytest.approx(
        (0.1, 0.25, 0.4)
    )
    mostly_falling = fit_cl_expectation([0.1, 0.2, 0.3, 0.4], [0.85, 0.83, 0.85, 0.83], knots=4)
    assert mostly_falling.cl_knots == pytest.approx((0.85, 0.84, 0.84, 0.83))  # the better of the two fits
    two = fit_cl_expectation([0.1, 0.1, 0.5, 0.5, 0.5], [0.8, 0.8, 0.9, 0.9, 0.9], knots=5)
    assert two.cr_knots == (0.1, 0.5) and two.cl_knots == pytest.approx((0.8, 0.9))


@pytest.mark.parametrize(
    "cr,cl,knots,match",
    [
        ([0.2, 0.2, 0.2], [0.8, 0.9, 0.85], 5, "two different coverage ratios"),
        ([0.2, 0.3], [0.8], 5, "one cl per cr"),
        ([0.2, float("nan")], [0.8, 0.9], 5, "NaN"),
        ([0.2, 1.3], [0.8, 0.9], 5, r"\[0, 1\]"),
        ([0.2, 0.3], [0.8, 0.9], 1, "2 to 20 knots"),
    ],
)
def test_unusable_expectation_samples_are_user_errors(cr, cl, knots, match):
    with pytest.raises(UserError, match=match):
        fit_cl_expectation(cr, cl, knots=knots)


def _synthetic_sweep(rng, frames=60, nominal=3.0, q=1.0):
    """cl = content (rising with cr, as for the shipped model, std about 0.035 between frames) - blur (0.0075
    per m/s, 0.015 across the band) + a little noise: the measured problem of the fixed break-point."""
    speeds = (nominal - q, nominal - q / 2, nominal, nominal + q / 2, nominal + q)
    cr = rng.uniform(0.1, 0.6, frames)
    content = 0.78 + 0.24 * cr
    cl = np.array([content - 0.0075 * (s - nominal) + rng.normal(0.0, 0.002, frames) for s in speeds])
    return speeds, np.tile(cr, (len(speeds), 1)), cl


def test_conditioned_calibration_separates_blur_from_content_where_fixed_points_cannot():
    speeds, cr, cl = _synthetic_sweep(np.random.default_rng(1))
    fitted = calibrate_cr_conditioned(speeds, cr, cl, nominal=3.0, q=1.0)
    lo, mid, hi = fitted.key_points.cl_points
    assert mid == pytest.approx(cl[2].mean(), abs=1e-12) == fitted.reference_cl
    assert mid - lo == pytest.approx(0.0075, abs=0.001) and hi - mid == pytest.approx(0.0075, abs=0.001)
    assert fitted.deviation_mean[2] == pytest.approx(0.0, abs=1e-12)
    assert max(fitted.deviation_std) < 0.005 < float(cl[2].std())
    law = CrConditionedLaw(3.0, 1.0, fitted.key_points, fitted.expectation)
    fast = [law.G(c, v) for c, v in zip(cr[-1], cl[-1], strict=True)]
    slow = [law.G(c, v) for c, v in zip(cr[0], cl[0], strict=True)]
    assert np.mean(np.array(fast) < 0) >= 0.9 and np.mean(np.array(slow) > 0) >= 0.9
    # The same frames with fixed key points: the content decides, and the signs are right on few frames.
    plain_points = calibrate_key_points(dict(zip(speeds, cl.mean(axis=1), strict=True)), nominal=3.0, q=1.0)
    plain = OverFomoLaw(3.0, 1.0, plain_points)
    right = np.mean([plain.G(c, f) < 0 < plain.G(c, s) for c, f, s in zip(cr[0], cl[-1], cl[0], strict=True)])
    assert right < 0.5


def test_conditioned_calibration_needs_the_nominal_speed_and_a_falling_cl():
    speeds, cr, cl = _synthetic_sweep(np.random.default_rng(2))
    with pytest.raises(UserError, match="nominal speed 3.3"):
        calibrate_cr_conditioned(speeds, cr, cl, nominal=3.3, q=1.0)
    with pytest.raises(UserError, match="does not fall with blur"):
        calibrate_cr_conditioned(speeds, cr, cl[::-1], nominal=3.0, q=1.0)
    with pytest.raises(UserError, match="speeds"):
        calibrate_cr_conditioned(speeds[:3], cr, cl, nominal=3.0, q=1.0)
    assert isinstance(calibrate_cr_conditioned(speeds, cr, cl, nominal=3.0, q=1.0).expectation, ClExpectation)
