import json
import math
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from companion.law.config import LawConfig
from companion.law.file import load_law, load_law_config, save_law_config
from companion.law.g_law import (
    ClExpectation,
    HeadroomSchedule,
    KeyPoints,
    LawConfigError,
    commanded_speed,
    conditioned_cl,
    g1,
    g2,
    g_value,
    w1,
    w2,
)
from companion.law.speed_law import ConstantLaw, CrConditionedLaw, OverFomoLaw
from mission.errors import UserError

TEST_DATA = Path(__file__).parent / "data"
REPO = Path(__file__).parents[1]


def test_g_matches_every_shared_vector():
    vectors = json.loads((TEST_DATA / "glaw-vectors.json").read_text())["vectors"]
    assert len(vectors) > 50
    law = OverFomoLaw(nominal=3.0, q=1.0)
    for vector in vectors:
        assert law.G(vector["cr"], vector["cl"]) == pytest.approx(vector["G"], abs=1e-9), vector


@pytest.mark.parametrize(
    "case,cr,cl,sign",
    [
        ("sparse vegetation, confident", 0.05, 0.85, +1),
        ("lush vegetation, confident", 0.35, 0.80, -1),
        ("sparse vegetation, insecure", 0.05, 0.40, -1),
        ("motion blurred", 0.30, 0.45, -1),
        ("lush, overly confident", 0.45, 0.97, +1),
    ],
)
def test_characteristic_cases_have_the_papers_sign(case, cr, cl, sign):
    assert math.copysign(1.0, OverFomoLaw().G(cr, cl)) == sign, case


def test_pieces_at_the_paper_key_points():
    assert [g1(x) for x in (-1.0, 0.0, 0.075, 0.15, 0.275, 0.40, 0.9)] == pytest.approx(
        [1, 1, 0.5, 0, -0.5, -1, -1]
    )
    assert [g2(x) for x in (0.0, 1 / 3, 0.75, 0.875, 1.0)] == pytest.approx([-1, -1, 0, 0.5, 1])
    assert w1(2 / 3) == pytest.approx(1.0)
    assert w1(1 / 3) == pytest.approx(0.0, abs=1e-12) and w1(1.0) == pytest.approx(0.0, abs=1e-12)
    assert w1(0.1) == 0.0 and w2(0.1) == 1.0
    assert w1(0.5) == pytest.approx(0.75)


def test_general_key_points_bend_where_told():
    kp = KeyPoints(cr_points=(0.1, 0.2, 0.5), cl_points=(0.9, 0.93, 0.96))
    assert kp.w1_centre == pytest.approx(0.93) and kp.w1_half_width == pytest.approx(0.03)
    assert g1(0.1, kp) == 1.0 and g1(0.2, kp) == 0.0 and g1(0.35, kp) == pytest.approx(-0.5)
    assert g2(0.9, kp) == -1.0 and g2(0.93, kp) == 0.0 and g2(0.945, kp) == pytest.approx(0.5)
    assert w1(0.9, kp) == pytest.approx(0.0, abs=1e-12) and w1(0.96, kp) == pytest.approx(0.0, abs=1e-12)
    skewed = KeyPoints(cl_points=(0.9, 0.92, 0.98))  # the parabola peaks mid-range, not at the break-point
    assert skewed.w1_centre == pytest.approx(0.94)
    assert KeyPoints.paper().w1_centre == pytest.approx(
        2 / 3
    ) and KeyPoints.paper().w1_half_width == pytest.approx(1 / 3)


@pytest.mark.parametrize(
    "kwargs",
    [
        {"cl_points": (0.5, 0.5, 0.9)},
        {"cl_points": (0.9, 0.8, 0.95)},
        {"cr_points": (0.0, 0.15)},
        {"cr_points": (0.0, float("nan"), 0.4)},
        {"w1_half_width": 0.0},
        {"w1_centre": float("inf")},
    ],
)
def test_bad_key_points_are_refused(kwargs):
    with pytest.raises(LawConfigError):
        KeyPoints(**kwargs)


def test_step_starts_at_nominal_moves_by_g_q_and_clips():
    law = OverFomoLaw(nominal=4.0, q=1.0)
    assert law.current == 4.0
    g = law.G(0.05, 0.85)
    assert law.step(0.05, 0.85) == pytest.approx(4.0 + g)
    for _ in range(5):
        law.step(0.0, 1.0)  # G = +1
    assert law.current == 5.0
    for _ in range(5):
        law.step(0.45, 0.2)  # G = -1
    assert law.current == 3.0
    assert law.last_G == pytest.approx(-1.0)
    law.reset()
    assert law.current == 4.0 and law.last_G is None


def test_nan_metrics_are_a_value_error_and_leave_the_state():
    law = OverFomoLaw()
    law.step(0.0, 1.0)
    before = law.current
    for cr, cl in ((float("nan"), 0.9), (0.2, float("nan")), (0.2, None), (0.2, float("inf"))):
        with pytest.raises(ValueError, match="cr|cl"):
            law.step(cr, cl)
    assert law.current == before


def test_commanded_speed_is_the_clipped_update():
    assert commanded_speed(3.0, 0.5, 3.0, 1.0) == 3.5
    assert commanded_speed(3.8, 0.5, 3.0, 1.0) == 4.0
    assert commanded_speed(2.2, -1.0, 3.0, 1.0) == 2.0


def test_constant_law_holds_the_nominal():
    law = ConstantLaw(nominal=5.0, q=1.0)
    assert law.G(0.45, 0.3) == 0.0
    assert [law.step(0.0, 1.0) for _ in range(3)] == [5.0, 5.0, 5.0]
    assert law.current == 5.0
    with pytest.raises(ValueError):
        law.step(float("nan"), 0.5)


@pytest.mark.parametrize("nominal,q", [(0.0, 0.0), (-3.0, 1.0), (3.0, -1.0), (3.0, 3.0), (float("nan"), 1.0)])
def test_bad_speeds_are_user_errors(nominal, q):
    with pytest.raises(UserError):
        OverFomoLaw(nominal=nominal, q=q)


increasing_triple = st.lists(st.floats(-0.5, 1.5, allow_nan=False), min_size=3, max_size=3, unique=True).map(
    sorted
)
metric = st.one_of(st.floats(allow_nan=False, allow_infinity=False, width=32), st.floats(0.0, 1.0))


@settings(max_examples=150, deadline=None, derandomize=True)
@given(
    nominal=st.floats(0.5, 20.0),
    q_fraction=st.floats(0.0, 0.99),
    cr_points=increasing_triple,
    cl_points=increasing_triple,
    half_width=st.one_of(st.none(), st.floats(1e-3, 2.0)),
    headroom=st.one_of(st.none(), st.floats(0.0, 3.0)),
    frames=st.lists(st.tuples(metric, metric), min_size=1, max_size=30),
)
def test_commanded_speed_never_leaves_its_band(
    nominal, q_fraction, cr_points, cl_points, half_width, headroom, frames
):
    if cr_points[1] - cr_points[0] < 1e-9 or cr_points[2] - cr_points[1] < 1e-9:
        return
    if cl_points[1] - cl_points[0] < 1e-9 or cl_points[2] - cl_points[1] < 1e-9:
        return
    q = nominal * q_fraction
    kp = KeyPoints(cr_points=tuple(cr_points), cl_points=tuple(cl_points), w1_half_width=half_width)
    law = OverFomoLaw(nominal=nominal, q=q, key_points=kp, headroom=headroom)
    top = nominal + (q if headroom is None else headroom)
    for cr, cl in frames:
        g = law.G(cr, cl)
        assert -1.0 <= g <= 1.0
        speed = law.step(cr, cl)
        assert nominal - q <= speed <= top + 1e-12


def test_flying_measured_points_at_another_speed_warns(tmp_path, caplog):
    kp = KeyPoints(cl_points=(0.925, 0.943, 0.967))
    path = save_law_config(
        tmp_path / "law.toml",
        LawConfig(nominal=4.0, q=1.0, key_points=kp, calibration={"method": "measured"}),
    )
    load_law(path, nominal=4.0)
    assert "calibrate-law" not in caplog.text
    law = load_law(path, nominal=3.0).law
    assert "calibrated for 4 +/- 1 m/s, flown at 3 +/- 1 m/s" in caplog.text
    assert law.nominal == 3.0 and law.key_points == kp


def test_toml_round_trip(tmp_path):
    kp = KeyPoints(cl_points=(0.925, 0.943, 0.967), w1_centre=0.943, w1_half_width=0.009)
    calibration = {
        "method": "measured",
        "model": "m.onnx",
        "fields": ["a", "b"],
        "blur_px": [3.0, 5.0, 7.0],
        "unused": None,
    }
    law = OverFomoLaw(nominal=4.0, q=1.0, key_points=kp, calibration=calibration)
    path = save_law_config(tmp_path / "law.toml", law.config())
    assert not list(tmp_path.glob(".*.tmp"))
    loaded = load_law(path).law
    assert loaded.key_points == kp
    assert (loaded.nominal, loaded.q) == (4.0, 1.0)
    assert loaded.calibration["fields"] == ["a", "b"] and "unused" not in loaded.calibration
    assert loaded.G(0.25, 0.95) == law.G(0.25, 0.95)
    overridden = load_law(path, nominal=5.0, q=0.5).law
    assert (overridden.nominal, overridden.q, overridden.key_points) == (5.0, 0.5, kp)
    constant = save_law_config(
        tmp_path / "c.toml", LawConfig(kind="constant", nominal=3.0, q=0.0, key_points=None)
    )
    assert isinstance(load_law(constant).law, ConstantLaw)
    with pytest.raises(LawConfigError, match="constant"):
        load_law(constant, kind="overfomo")


def test_shipped_paper_preset_file_is_the_paper():
    config = load_law_config(REPO / "companion" / "laws" / "paper.toml")
    assert config.key_points == KeyPoints.paper()
    assert (config.nominal, config.q) == (3.0, 1.0)


@pytest.mark.parametrize(
    "text,match",
    [
        ("not = [toml", "not valid TOML"),
        ("[key_points]\ncl = [0.3, 0.75, 1.0]\n", r"\[law\]"),
        ("[law]\nkind = 'fast'\nnominal_mps = 3.0\n", "unknown law kind"),
        (
            "[law]\nnominal_mps = 3.0\nq_mps = 1.0\n[key_points]\ncl = [0.9, 0.8, 1.0]\n",
            "strictly increasing",
        ),
        ("[law]\nnominal_mps = 3.0\nq_mps = 5.0\n", "q must be"),
    ],
)
def test_bad_law_files_are_user_errors(tmp_path, text, match):
    path = tmp_path / "law.toml"
    path.write_text(text)
    with pytest.raises(UserError, match=match):
        load_law_config(path)


def test_missing_law_file_is_a_user_error(tmp_path):
    with pytest.raises(UserError, match="does not exist"):
        load_law(tmp_path / "nope.toml")


# --- the cr-conditioned law and smoothing ----------------------------------------------------------------

# A model whose cl rises with the cover (lush frames are the most confident) by more than blur moves it.
CONDITIONED_POINTS = KeyPoints(cl_points=(0.82, 0.83, 0.84), w1_centre=0.83, w1_half_width=0.005)
EXPECTATION = ClExpectation(cr_knots=(0.1, 0.3, 0.5), cl_knots=(0.80, 0.84, 0.88))


def conditioned_law(**kwargs) -> CrConditionedLaw:
    return CrConditionedLaw(3.0, 1.0, CONDITIONED_POINTS, EXPECTATION, **kwargs)


def test_the_expectation_is_piecewise_linear_and_constant_outside_its_knots():
    assert [EXPECTATION.expected(cr) for cr in (0.0, 0.1, 0.2, 0.3, 0.45, 0.5, 0.9)] == pytest.approx(
        [0.80, 0.80, 0.82, 0.84, 0.87, 0.88, 0.88]
    )
    falling = ClExpectation(cr_knots=(0.0, 1.0), cl_knots=(0.9, 0.7))
    assert falling.expected(0.25) == pytest.approx(0.85)


@pytest.mark.parametrize("cr", [0.0, 0.12, 0.2, 0.3, 0.41, 0.6])
def test_a_frame_as_confident_as_expected_is_steered_like_the_break_point(cr):
    law = conditioned_law()
    plain = OverFomoLaw(3.0, 1.0, CONDITIONED_POINTS)
    cl = EXPECTATION.expected(cr)
    assert conditioned_cl(cr, cl, CONDITIONED_POINTS, EXPECTATION) == pytest.approx(0.83)
    assert law.G(cr, cl) == pytest.approx(plain.G(cr, 0.83)) == pytest.approx(g1(cr))


def test_lower_cl_than_expected_is_slower_whatever_the_content():
    law = conditioned_law()
    assert law.G(0.3, 0.84 - 0.01) == -1.0 and law.G(0.3, 0.84 + 0.01) == 1.0
    assert law.G(0.1, 0.795) < law.G(0.1, 0.80)  # sparse: g1 > 0, a little doubt already slows it
    # Lush (g1 < 0), the G-law's parabola hands a little doubt to g2 (> g1): slower only at the band's end.
    assert law.G(0.3, 0.82) == -1.0 < law.G(0.3, 0.84) < law.G(0.3, 0.835) < 0
    # A lush frame is more confident than a sparse one even when blurred: the fixed break-point speeds up
    # over it; read against what its cover leads one to expect, it is blurred and slows down.
    plain = OverFomoLaw(3.0, 1.0, CONDITIONED_POINTS)
    assert plain.G(0.5, 0.87) == 1.0 and law.G(0.5, 0.87) == -1.0
    assert plain.G(0.1, 0.81) == -1.0 and law.G(0.1, 0.81) == 1.0  # a sharp sparse frame: faster
    assert law.G(0.3, 0.84) == pytest.approx(g1(0.3)) and g1(0.3) < 0


@settings(max_examples=200, deadline=None, derandomize=True)
@given(cr=st.floats(0.0, 0.6), a=st.floats(-0.03, 0.03), b=st.floats(-0.03, 0.03))
def test_g_rises_with_cl_on_the_side_where_confidence_and_cover_agree(cr, a, b):
    law = conditioned_law()
    low, high = sorted((a, b))
    expected = EXPECTATION.expected(cr)
    for cl in (expected + low, expected + high):
        assert -1.0 <= law.G(cr, cl) <= 1.0
        assert law.G(cr, cl) == pytest.approx(
            g_value(cr, cl - expected + 0.83, CONDITIONED_POINTS), abs=1e-12
        )
    # Below the expectation a sparse frame (g1 >= 0), above it a lush one (g1 <= 0): more cl, faster.
    if (g1(cr) >= 0 and high <= 0) or (g1(cr) <= 0 and low >= 0):
        assert law.G(cr, expected + low) <= law.G(cr, expected + high) + 1e-12


@pytest.mark.parametrize(
    "kwargs,match",
    [
        ({"cr_knots": (0.1, 0.1, 0.5), "cl_knots": (0.8, 0.84, 0.88)}, "strictly increasing"),
        ({"cr_knots": (0.5, 0.1), "cl_knots": (0.8, 0.84)}, "strictly increasing"),
        ({"cr_knots": (0.1, 0.3, 0.5), "cl_knots": (0.8, 0.9, 0.85)}, "monotone"),
        ({"cr_knots": (0.1,), "cl_knots": (0.8,)}, "at least two"),
        ({"cr_knots": (0.1, 0.5), "cl_knots": (0.8, 0.84, 0.88)}, "as many"),
        ({"cr_knots": (0.1, float("nan")), "cl_knots": (0.8, 0.84)}, "finite"),
        ({"cr_knots": "ab", "cl_knots": (0.8, 0.84)}, "numbers"),
    ],
)
def test_bad_expectation_knots_are_refused(kwargs, match):
    with pytest.raises(LawConfigError, match=match):
        ClExpectation(**kwargs)


def test_smoothing_moves_the_speed_by_the_mean_g_of_the_last_k_frames():
    frames = [(0.0, 1.0), (0.45, 0.2), (0.0, 1.0), (0.05, 0.85), (0.45, 0.2)]  # G = +1, -1, +1, g, -1
    raw = [g_value(cr, cl) for cr, cl in frames]
    law = OverFomoLaw(4.0, 1.0, smoothing_frames=3)
    speed = 4.0
    for index, (cr, cl) in enumerate(frames):
        window = raw[max(0, index - 2) : index + 1]
        peek = law.G(cr, cl)
        assert peek == pytest.approx(sum(window) / len(window))
        assert law.G(cr, cl) == peek  # G() leaves the state alone
        speed = min(5.0, max(3.0, speed + peek))
        assert law.step(cr, cl) == pytest.approx(speed) and law.last_G == pytest.approx(peek)
    law.reset()
    assert law.current == 4.0 and law.G(0.0, 1.0) == 1.0  # the memory starts over
    unsmoothed, paper = OverFomoLaw(4.0, 1.0, smoothing_frames=1), OverFomoLaw(4.0, 1.0)
    assert [unsmoothed.step(cr, cl) for cr, cl in frames] == [paper.step(cr, cl) for cr, cl in frames]
    conditioned = conditioned_law(smoothing_frames=2)
    first, second = conditioned.frame_G(0.3, 0.83), conditioned.frame_G(0.3, 0.85)
    conditioned.step(0.3, 0.83)
    assert conditioned.G(0.3, 0.85) == pytest.approx((first + second) / 2)


@pytest.mark.parametrize("frames", [0, -1, 11, 2.5, True, "3"])
def test_bad_smoothing_is_refused(frames):
    with pytest.raises(LawConfigError, match="smoothing_frames"):
        OverFomoLaw(3.0, 1.0, smoothing_frames=frames)


def test_cr_conditioned_law_file_round_trip(tmp_path):
    calibration = {"method": "measured", "cl_deviation_std": [0.01, 0.012]}
    law = conditioned_law(calibration=calibration, smoothing_frames=3)
    path = save_law_config(tmp_path / "law.toml", law.config())
    text = path.read_text()
    assert 'kind = "overfomo-cr-conditioned"' in text and "[cl_expectation]" in text and "cl_eff" in text
    assert "smoothing_frames = 3" in text
    for kind in (None, "overfomo"):  # --law overfomo flies the file's G-law kind
        loaded = load_law(path, kind=kind).law
        assert isinstance(loaded, CrConditionedLaw) and loaded.kind == "overfomo-cr-conditioned"
        assert loaded.cl_expectation == EXPECTATION and loaded.key_points == CONDITIONED_POINTS
        assert loaded.smoothing_frames == 3 and loaded.calibration == calibration
        assert loaded.config() == law.config()
        for cr, cl in ((0.1, 0.79), (0.3, 0.84), (0.5, 0.87)):
            assert loaded.G(cr, cl) == law.G(cr, cl)
    oracle = load_law(path, kind="oracle").law
    assert oracle.kind == "oracle" and oracle.key_points.cr_points == CONDITIONED_POINTS.cr_points
    assert isinstance(load_law(path, kind="constant").law, ConstantLaw)
    plain = save_law_config(tmp_path / "plain.toml", LawConfig(smoothing_frames=2))
    assert "[cl_expectation]" not in plain.read_text()
    loaded = load_law(plain).law
    assert type(loaded) is OverFomoLaw and loaded.smoothing_frames == 2


def test_the_paper_law_is_unchanged_by_the_new_kinds(tmp_path):
    law = OverFomoLaw(3.0, 1.0)
    assert law.smoothing_frames == 1 and law.kind == "overfomo"
    assert "smoothing_frames" not in law.as_dict()["law"] and "cl_expectation" not in law.as_dict()
    assert load_law_config(REPO / "companion" / "laws" / "paper.toml").smoothing_frames == 1


CONDITIONED_FILE = """[law]
kind = "overfomo-cr-conditioned"
nominal_mps = 3.0
q_mps = 1.0
[key_points]
cl = [0.82, 0.83, 0.84]
"""


@pytest.mark.parametrize(
    "text,match",
    [
        (
            CONDITIONED_FILE + "[cl_expectation]\ncr = [0.1, 0.5, 0.3]\ncl = [0.8, 0.84, 0.88]\n",
            "cr knots must be strictly increasing",
        ),
        (CONDITIONED_FILE + "[cl_expectation]\ncr = [0.1, 0.3, 0.5]\ncl = [0.8, 0.9, 0.85]\n", "monotone"),
        (CONDITIONED_FILE + "[cl_expectation]\ncr = [0.1, 0.5]\n", "both cr and cl"),
        (CONDITIONED_FILE + "[cl_expectation]\ncr = [0.1, 0.5]\ncl = [0.8, 0.9]\nslope = 1\n", "unknown"),
        (CONDITIONED_FILE, r"needs a \[cl_expectation\]"),
        (
            CONDITIONED_FILE.replace("overfomo-cr-conditioned", "overfomo")
            + "[cl_expectation]\ncr = [0.1, 0.5]\ncl = [0.8, 0.9]\n",
            "only for kind overfomo-cr-conditioned",
        ),
        (
            "[law]\nkind = 'overfomo-cr'\nnominal_mps = 3.0\n",
            "unknown law kind 'overfomo-cr'.*overfomo-cr-conditioned",
        ),
        ("[law]\nnominal_mps = 3.0\nsmoothing_frames = 0\n", "smoothing_frames"),
        ("[law]\nkind = 'constant'\nnominal_mps = 3.0\nsmoothing_frames = 3\n", "smoothing_frames is for"),
        ("[law]\nnominal_mps = 3.0\nsmoothing_frame = 3\n", "unknown \\[law\\] entries: smoothing_frame"),
        ("cl_expectation = 1\n[law]\nnominal_mps = 3.0\n", "cl_expectation must be a table"),
        ("[law]\nnominal_mps = 3.0\nheadroom_mps = -0.5\n", "headroom must be a number of m/s >= 0"),
        ("[law]\nnominal_mps = 3.0\nheadroom_mps = 'none'\n", "headroom must be"),
        ("[law]\nkind = 'constant'\nnominal_mps = 3.0\nheadroom_mps = 0\n", "headroom_mps is for"),
        (
            "[law]\nnominal_mps = 3.0\nheadroom_mps = {nominal_mps = [5.0, 4.0], headroom_mps = [0, 1]}\n",
            "strictly increasing",
        ),
        (
            "[law]\nnominal_mps = 3.0\nheadroom_mps = {nominal_mps = [4.0, 6.0], headroom_mps = [0, -1]}\n",
            "headrooms >= 0",
        ),
        ("[law]\nnominal_mps = 3.0\nheadroom_mps = {nominal = [4.0, 6.0]}\n", "a headroom schedule is"),
        (
            "[law]\nnominal_mps = 3.0\nheadroom_mps = {nominal_mps = [4.0], headroom_mps = [0]}\n",
            "at least two",
        ),
    ],
)
def test_bad_cr_conditioned_law_files_are_user_errors(tmp_path, text, match):
    path = tmp_path / "law.toml"
    path.write_text(text)
    with pytest.raises(UserError, match=match):
        load_law_config(path)


@pytest.mark.parametrize(
    "text,match",
    [
        (CONDITIONED_FILE + "[cl_expectation]\ncr = [0.5, 0.1]\ncl = [0.8, 0.9]\n", "strictly increasing"),
        ("[law]\nkind = 'fastest'\nnominal_mps = 3.0\n", "unknown law kind"),
    ],
)
def test_a_bad_law_file_stops_a_flight_with_one_line_and_exit_2(tmp_path, capsys, text, match):
    from overfomo.cli import main

    path = tmp_path / "law.toml"
    path.write_text(text)
    code = main(["fly", "--mission-from-vehicle", "--law-config", str(path), "--log", str(tmp_path / "log")])
    assert code == 2
    err = capsys.readouterr().err.strip()
    assert match in err and "\n" not in err and "Traceback" not in err
    assert not (tmp_path / "log").exists()


def test_headroom_caps_the_speed_above_the_nominal_only():
    assert commanded_speed(3.0, 1.0, 3.0, 1.0, headroom=0.0) == 3.0
    assert commanded_speed(3.0, 1.0, 3.0, 1.0, headroom=0.4) == pytest.approx(3.4)
    assert commanded_speed(3.0, 1.0, 3.0, 1.0, headroom=2.0) == 4.0  # one step of q a frame
    assert commanded_speed(4.0, 1.0, 3.0, 1.0, headroom=2.0) == 5.0  # up to nominal + headroom
    assert commanded_speed(3.0, -1.0, 3.0, 1.0, headroom=0.0) == 2.0  # slowing down is untouched
    law = OverFomoLaw(3.0, 1.0, headroom=0.0)
    assert law.bounds == (2.0, 3.0)
    centre = 2.0 / 3.0  # w1 = 1 there: G = g1(cr)
    speeds = [law.step(cr, centre) for cr in (0.0, 0.0, 0.6, 0.6, 0.0, 0.0, 0.0)]
    # down over vegetation, back to the nominal, no higher
    assert speeds == [3.0, 3.0, 2.0, 2.0, 3.0, 3.0, 3.0]
    paper = OverFomoLaw(3.0, 1.0)
    assert [paper.step(cr, centre) for cr in (0.0, 0.0)] == [4.0, 4.0]


def test_headroom_travels_through_the_law_file(tmp_path):
    config = LawConfig(headroom=0.0, key_points=KeyPoints(cr_points=(0.0, 0.05, 0.3)))
    path = save_law_config(tmp_path / "slow.toml", config)
    text = path.read_text()
    assert "headroom_mps = 0.0" in text and "only slows down" in text
    law = load_law(path, nominal=5.0).law
    assert type(law) is OverFomoLaw and law.headroom == 0.0 and law.bounds == (4.0, 5.0)
    assert law.as_dict()["law"]["headroom_mps"] == 0.0
    oracle = load_law(path, kind="oracle", nominal=5.0).law
    assert oracle.bounds == (4.0, 5.0)
    assert "headroom_mps" not in OverFomoLaw(3.0, 1.0).as_dict()["law"]  # the paper's law says nothing new


def test_a_headroom_schedule_gives_each_nominal_its_own_band(tmp_path):
    schedule = HeadroomSchedule(nominal_knots=(5.0, 6.0), headroom_knots=(0.0, 1.0))
    assert [schedule.at(v) for v in (3.0, 5.0, 5.5, 6.0, 8.0)] == [0.0, 0.0, 0.5, 1.0, 1.0]
    path = save_law_config(tmp_path / "scheduled.toml", LawConfig(headroom=schedule))
    assert load_law_config(path).headroom == schedule
    bounds = {v: load_law(path, nominal=v).law.bounds for v in (3.0, 5.5, 6.0)}
    assert bounds == {3.0: (2.0, 3.0), 5.5: (4.5, 6.0), 6.0: (5.0, 7.0)}
    flown = load_law(path, nominal=5.5).law.as_dict()["law"]
    assert flown["headroom_mps"] == 0.5  # the flight log records the headroom flown, not the schedule


def test_the_shipped_models_law_only_slows_down_below_6_mps_and_reads_cr_alone():
    """companion/models/default-law.toml, what `overfomo fly` flies with the shipped model (README)."""
    from companion.flight.fly_config import law_file_for_model

    shipped = law_file_for_model(None)
    assert shipped == REPO / "companion" / "models" / "default-law.toml"
    bounds = {v: load_law(None, nominal=v, calibrated=shipped).law.bounds for v in (3.0, 4.0, 5.0, 6.0)}
    assert bounds == {3.0: (2.0, 3.0), 4.0: (3.0, 4.0), 5.0: (4.0, 5.0), 6.0: (5.0, 9.0)}
    law = load_law(None, nominal=3.0, calibrated=shipped).law
    assert law.G(0.5, 0.4) == pytest.approx(law.G(0.5, 0.99)) == pytest.approx(-1.0)  # cl does not move it
    assert law.G(0.0, 0.6) == pytest.approx(1.0)
    paper = load_law("paper", nominal=3.0, calibrated=shipped).law  # --law-config paper, by name
    assert paper.key_points == KeyPoints.paper() and paper.bounds == (2.0, 4.0)
