import numpy as np
import pytest

from companion.perception import frame_metrics
from companion.speed_law import KeyPoints, OverFomoLaw, g_value
from ground_tools.calibration import (
    CalibrationError,
    apply_temperature,
    band_edge_g,
    calibrate_key_points,
    calibration_speeds,
    cl_at_speed,
    expected_calibration_error,
    fit_temperature,
    measure_cl_by_blur,
    measure_cl_by_speed,
    reliability_bins,
    sample_pixels,
    softmax,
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
    channel_last = fit_temperature(image_logits.transpose(0, 2, 3, 1), image_labels, class_axis=-1,
                                   max_pixels=5000, seed=1)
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
    assert expected_calibration_error(probs, np.array([0, 255]), ignore_index=255, bins=10) == pytest.approx(0.1)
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
            frame[row:row + rng.integers(2, 5), col:col + rng.integers(2, 5), 1] = 255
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
    """A segmenter with its own onboard (cr, cl), as companion.perception.Segmenter.metrics."""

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
    pairs = [sample_pixels(f, lab, 2000, seed=i) for i, (f, lab) in enumerate(zip(frames, frame_labels, strict=True))]
    rows = np.concatenate([r for r, _ in pairs])
    assert rows.shape == (8000, 3)
    sampled = fit_temperature(rows, np.concatenate([lab for _, lab in pairs]))
    assert sampled == pytest.approx(fit_temperature(logits, labels), rel=0.1)
