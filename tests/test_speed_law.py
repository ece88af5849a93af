import json
import math
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from companion.speed_law import (
    ConstantLaw,
    KeyPoints,
    LawConfig,
    LawConfigError,
    OverFomoLaw,
    commanded_speed,
    g1,
    g2,
    load_law,
    load_law_config,
    save_law_config,
    w1,
    w2,
)
from mission.errors import UserError

SHARED = Path(__file__).parents[2] / "shared"
REPO = Path(__file__).parents[1]


def test_g_matches_every_shared_vector():
    vectors = json.loads((SHARED / "glaw-vectors.json").read_text())["vectors"]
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
    assert [g1(x) for x in (-1.0, 0.0, 0.075, 0.15, 0.275, 0.40, 0.9)] == pytest.approx([1, 1, 0.5, 0, -0.5, -1, -1])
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
    assert KeyPoints.paper().w1_centre == pytest.approx(2 / 3) and KeyPoints.paper().w1_half_width == pytest.approx(1 / 3)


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


increasing_triple = st.lists(st.floats(-0.5, 1.5, allow_nan=False), min_size=3, max_size=3, unique=True).map(sorted)
metric = st.one_of(st.floats(allow_nan=False, allow_infinity=False, width=32), st.floats(0.0, 1.0))


@settings(max_examples=150, deadline=None, derandomize=True)
@given(
    nominal=st.floats(0.5, 20.0),
    q_fraction=st.floats(0.0, 0.99),
    cr_points=increasing_triple,
    cl_points=increasing_triple,
    half_width=st.one_of(st.none(), st.floats(1e-3, 2.0)),
    frames=st.lists(st.tuples(metric, metric), min_size=1, max_size=30),
)
def test_commanded_speed_never_leaves_its_band(nominal, q_fraction, cr_points, cl_points, half_width, frames):
    if cr_points[1] - cr_points[0] < 1e-9 or cr_points[2] - cr_points[1] < 1e-9:
        return
    if cl_points[1] - cl_points[0] < 1e-9 or cl_points[2] - cl_points[1] < 1e-9:
        return
    q = nominal * q_fraction
    kp = KeyPoints(cr_points=tuple(cr_points), cl_points=tuple(cl_points), w1_half_width=half_width)
    law = OverFomoLaw(nominal=nominal, q=q, key_points=kp)
    for cr, cl in frames:
        g = law.G(cr, cl)
        assert -1.0 <= g <= 1.0
        speed = law.step(cr, cl)
        assert nominal - q <= speed <= nominal + q


def test_flying_measured_points_at_another_speed_warns(tmp_path, caplog):
    kp = KeyPoints(cl_points=(0.925, 0.943, 0.967))
    path = save_law_config(tmp_path / "law.toml", LawConfig(nominal=4.0, q=1.0, key_points=kp,
                                                            calibration={"method": "measured"}))
    OverFomoLaw.from_toml(path, nominal=4.0)
    assert "calibrate-law" not in caplog.text
    law = load_law(path, nominal=3.0)
    assert "calibrated for 4 +/- 1 m/s, flown at 3 +/- 1 m/s" in caplog.text
    assert law.nominal == 3.0 and law.key_points == kp


def test_toml_round_trip(tmp_path):
    kp = KeyPoints(cl_points=(0.925, 0.943, 0.967), w1_centre=0.943, w1_half_width=0.009)
    calibration = {"method": "measured", "model": "m.onnx", "fields": ["a", "b"], "blur_px": [3.0, 5.0, 7.0],
                   "unused": None}
    law = OverFomoLaw(nominal=4.0, q=1.0, key_points=kp, calibration=calibration)
    path = save_law_config(tmp_path / "law.toml", law.config())
    assert not list(tmp_path.glob(".*.tmp"))
    loaded = OverFomoLaw.from_toml(path)
    assert loaded.key_points == kp
    assert (loaded.nominal, loaded.q) == (4.0, 1.0)
    assert loaded.calibration["fields"] == ["a", "b"] and "unused" not in loaded.calibration
    assert loaded.G(0.25, 0.95) == law.G(0.25, 0.95)
    overridden = OverFomoLaw.from_toml(path, nominal=5.0, q=0.5)
    assert (overridden.nominal, overridden.q, overridden.key_points) == (5.0, 0.5, kp)
    constant = save_law_config(tmp_path / "c.toml", LawConfig(kind="constant", nominal=3.0, q=0.0, key_points=None))
    assert isinstance(load_law(constant), ConstantLaw)
    with pytest.raises(LawConfigError, match="constant"):
        OverFomoLaw.from_toml(constant)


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
        ("[law]\nnominal_mps = 3.0\nq_mps = 1.0\n[key_points]\ncl = [0.9, 0.8, 1.0]\n", "strictly increasing"),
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
        OverFomoLaw.from_toml(tmp_path / "nope.toml")
