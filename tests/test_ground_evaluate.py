"""The evaluation pipeline: stages, resuming after an interruption, results and figures.

Flights here are simulated (the bridge's camera emulator along a lawnmower path, tests/ground_fixtures.py)
in place of the MAVLink loop, so the pipeline's own behaviour is what is tested; stitching and scoring
are the real ones.
"""

import csv
import json

import pytest
from ground_fixtures import GreennessSegmenter, open_field, write_flight

from ground_tools.evaluate import EvalConfig, EvalPaths, flight_specs, parse_field_spec, run_evaluation
from mission.errors import UserError


class SimulatedFlights:
    """A fly stage that simulates each flight, counts them, and can be told to stop mid-run."""

    def __init__(self, *, interrupt_after: int | None = None):
        self.flown: list[str] = []
        self.interrupt_after = interrupt_after

    def __call__(self, spec, ctx):
        log = write_flight(ctx.paths.log(spec), open_field(ctx.fields[spec.field]), speed=spec.speed,
                           blur=not spec.ideal)
        self.flown.append(spec.label)
        if self.interrupt_after is not None and len(self.flown) >= self.interrupt_after:
            raise KeyboardInterrupt  # as if Ctrl-C arrived after this flight's log was written
        return log


def config(tmp_path, **overrides):
    base = {"out": tmp_path / "eval", "fields": ["synth:5:12x16"], "speeds": [3.0, 5.0], "q": 1.0,
            "methods": ["stc-pa", "overfomo-paper"], "ideal": True, "jobs": 1}
    base.update(overrides)
    return EvalConfig(**base)


def test_an_interrupted_evaluation_resumes_without_redoing_finished_flights(tmp_path):
    cfg = config(tmp_path)
    first = SimulatedFlights(interrupt_after=3)
    with pytest.raises(KeyboardInterrupt):
        run_evaluation(cfg, fly=first, segmenter=GreennessSegmenter())
    assert len(first.flown) == 3
    paths = EvalPaths(cfg.out)
    specs = flight_specs(cfg, ["synthetic-5"])
    scored = [s.label for s in specs if paths.result(s).is_file()]
    assert scored == first.flown[:2]  # the third was flown but not scored when the interrupt came

    second = SimulatedFlights()
    outcome = run_evaluation(cfg, fly=second, segmenter=GreennessSegmenter())
    assert second.flown == [s.label for s in specs[3:]]  # nothing finished is flown again
    assert outcome.skipped == first.flown[:2]
    assert sorted(outcome.ran) == sorted(s.label for s in specs[2:])  # the third was only scored
    assert outcome.failed == []

    with open(paths.results_csv) as fh:
        rows = list(csv.DictReader(fh))
    assert len(rows) == 5 and all(r["status"] == "ok" for r in rows)
    assert {r["method"] for r in rows} == {"stc-pa", "overfomo-paper"}
    ideal = [r for r in rows if r["ideal"] == "True"]
    assert len(ideal) == 1 and float(ideal[0]["speed"]) == 2.0
    # Faster flights are shorter, and blur lowers the image similarity.
    by = {(r["method"], float(r["speed"]), r["ideal"]): r for r in rows}
    assert float(by["stc-pa", 5.0, "False"]["flight_time_s"]) < float(by["stc-pa", 3.0, "False"]["flight_time_s"])
    assert float(by["stc-pa", 5.0, "False"]["ssim_mean"]) < float(ideal[0]["ssim_mean"])
    for name in ("iou_vs_speed.png", "flight_time.png", "ssim_comparison.png", "paths.png"):
        assert (paths.figures / name).stat().st_size > 1000
    report = outcome.report.read_text()
    assert "IoU crop" in report and "ideal" in report and "figures/iou_vs_speed.png" in report
    assert json.loads(paths.results_json.read_text())["flights"][0]["field"] == "synthetic-5"

    third = SimulatedFlights()  # everything done: a rerun only rewrites the table and the report
    outcome = run_evaluation(cfg, fly=third, segmenter=GreennessSegmenter())
    assert third.flown == [] and len(outcome.skipped) == 5


def test_a_failed_flight_is_recorded_and_retried_on_the_next_run(tmp_path):
    from ground_tools.pipeline import StageError

    cfg = config(tmp_path, speeds=[3.0], methods=["stc-pa"], ideal=False)
    calls = []

    def crashing(spec, ctx):
        calls.append(spec.label)
        raise StageError("fly", "the companion exited with 1", "see fly.log")

    outcome = run_evaluation(cfg, fly=crashing, segmenter=GreennessSegmenter())
    assert outcome.failed == ["synthetic-5 stc-pa-3"] and outcome.rows[0]["status"] == "failed"
    paths = EvalPaths(cfg.out)
    spec = flight_specs(cfg, ["synthetic-5"])[0]
    assert "companion exited" in json.loads(paths.failed(spec).read_text())["error"]
    retry = SimulatedFlights()
    outcome = run_evaluation(cfg, fly=retry, segmenter=GreennessSegmenter())
    assert retry.flown == ["synthetic-5 stc-pa-3"] and outcome.failed == []
    assert not paths.failed(spec).exists()


@pytest.mark.parametrize("fields, message", [
    (["synth:x"], "synth:SEED"),
    (["/no/such/field"], "field folder"),
    (["synth:5", "synth:5"], "twice"),
])
def test_bad_field_specs_are_refused_before_any_work(tmp_path, fields, message):
    cfg = config(tmp_path, fields=fields)
    with pytest.raises(UserError, match=message):
        run_evaluation(cfg, fly=SimulatedFlights(), segmenter=GreennessSegmenter())
    assert not (tmp_path / "eval" / "flights").exists()


def test_unknown_method_and_bad_speeds_are_refused(tmp_path):
    with pytest.raises(UserError, match="unknown method"):
        config(tmp_path, methods=["fastest"]).check()
    with pytest.raises(UserError, match="q"):
        config(tmp_path, q=3.0).check()


def test_field_spec_parsing():
    spec = parse_field_spec("synth:7:20x30", default_size_m=(30.0, 40.0))
    assert (spec.name, spec.seed, spec.size_m) == ("synthetic-7", 7, (20.0, 30.0))
    assert parse_field_spec("synth:8", default_size_m=(30.0, 40.0)).size_m == (30.0, 40.0)
