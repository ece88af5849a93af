"""The evaluation's battery: sized so that the slowest flight of each field (the ideal at 2 m/s, or the law
at nominal - q) has its survey, the way there and home and the guard's reserve; a field no survey
multicopter's battery can fly is refused before any flight, naming it."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from cli_fixtures import run_cli
from sitl_fixtures import ORIGIN

from mission.errors import UserError
from mission.geodesy import LocalFrame
from overfomo.evaluation.battery import (
    DEFAULT_BATTERY_MINUTES,
    MAX_BATTERY_MINUTES,
    battery_minutes_for,
    field_battery_minutes,
    slowest_speed,
)
from overfomo.evaluation.specs import EvalConfig


def outline_field(folder: Path, width_m: float, height_m: float) -> Path:
    """A field folder holding only its outline, a rectangle centred on ORIGIN (no flight needs more here)."""
    frame = LocalFrame(*ORIGIN)
    corners = [
        (-width_m / 2, -height_m / 2),
        (width_m / 2, -height_m / 2),
        (width_m / 2, height_m / 2),
        (-width_m / 2, height_m / 2),
    ]
    ring = []
    for east, north in corners + corners[:1]:
        lat, lon = frame.to_wgs84(east, north)
        ring.append([float(lon), float(lat)])
    folder.mkdir(parents=True)
    geometry = {"type": "Polygon", "coordinates": [ring]}
    (folder / "field.geojson").write_text(
        json.dumps(
            {
                "type": "FeatureCollection",
                "features": [{"type": "Feature", "properties": {}, "geometry": geometry}],
            }
        )
    )
    return folder


def test_the_slowest_flight_sets_the_speed_the_battery_is_sized_for(tmp_path):
    config = EvalConfig(out=tmp_path, fields=["synth:1"], speeds=[3.0, 6.0], q=1.0)
    assert slowest_speed(config) == 2.0  # the ideal at 2 m/s, and the law's floor at 3 - 1
    assert (
        slowest_speed(EvalConfig(out=tmp_path, fields=["synth:1"], speeds=[4.0, 6.0], q=0.5, ideal=False))
        == 3.5
    )


def test_the_battery_grows_with_the_survey_and_never_falls_below_a_survey_multicopters():
    assert battery_minutes_for(60.0) == DEFAULT_BATTERY_MINUTES
    long = battery_minutes_for(20 * 60.0)  # 20 min of survey: 25 with its margin, 2 more, 30 % kept: 38.6
    assert long == 39.0 and battery_minutes_for(21 * 60.0) > long


def test_a_field_sized_for_and_one_no_battery_can_fly(tmp_path):
    small = field_battery_minutes(outline_field(tmp_path / "small", 30.0, 40.0), "small", 2.0)
    assert small == DEFAULT_BATTERY_MINUTES
    big = outline_field(tmp_path / "big", 300.0, 400.0)  # about 2 h of survey at 2 m/s
    with pytest.raises(
        UserError,
        match=rf"field big: its survey at 2 m/s takes about \d+ min.*more than the {MAX_BATTERY_MINUTES:.0f}",
    ):
        field_battery_minutes(big, "big", 2.0)


def test_evaluate_refuses_a_field_no_battery_flies_before_any_flight(tmp_path):
    big = outline_field(tmp_path / "big", 300.0, 400.0)
    out = tmp_path / "eval"
    done = run_cli("evaluate", "--out", str(out), "--fields", str(big), "--speeds", "3", timeout=300)
    lines = done.stderr.strip().splitlines()
    assert done.returncode == 2 and "field big:" in lines[-1] and "Traceback" not in done.stderr, done.stderr
    assert not (out / "flights").exists()  # nothing was flown
