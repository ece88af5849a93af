"""The evaluation pipeline: stages, resuming after an interruption, results and figures.

Flights here are simulated (the bridge's camera emulator along a lawnmower path, tests/ground_fixtures.py)
in place of the MAVLink loop, so the pipeline's own behaviour is what is tested; stitching and scoring
are the real ones.
"""

import csv
import json

import pytest
from ground_fixtures import GreennessSegmenter, open_field, write_flight

from mission.errors import UserError
from overfomo.evaluation.paths import EvalPaths
from overfomo.evaluation.runner import run_evaluation
from overfomo.evaluation.specs import EvalConfig, flight_specs, parse_field_spec


class SimulatedFlights:
    """A fly stage that simulates each flight, counts them, and can be told to stop mid-run."""

    def __init__(self, *, interrupt_after: int | None = None):
        self.flown: list[str] = []
        self.interrupt_after = interrupt_after

    def __call__(self, spec, ctx):
        log = write_flight(
            ctx.paths.log(spec), open_field(ctx.fields[spec.field]), speed=spec.speed, blur=not spec.ideal
        )
        self.flown.append(spec.label)
        if self.interrupt_after is not None and len(self.flown) >= self.interrupt_after:
            raise KeyboardInterrupt  # as if Ctrl-C arrived after this flight's log was written
        return log


def config(tmp_path, **overrides):
    base = {
        "out": tmp_path / "eval",
        "fields": ["synth:5:12x16"],
        "speeds": [3.0, 5.0],
        "q": 1.0,
        "methods": ["stc-pa", "overfomo-paper"],
        "ideal": True,
        "jobs": 1,
    }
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
    reports = []
    outcome = run_evaluation(
        cfg,
        fly=second,
        segmenter=GreennessSegmenter(),
        progress=lambda task, done, total, note="": reports.append((task, done, total)),
    )
    # The flights bar starts at the flights already scored and counts each one this run finishes.
    assert reports[0] == ("flights", 2, 5) and reports[-1] == ("flights", 5, 5)
    assert [done for _, done, _ in reports] == sorted(done for _, done, _ in reports)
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
    assert float(by["stc-pa", 5.0, "False"]["flight_time_s"]) < float(
        by["stc-pa", 3.0, "False"]["flight_time_s"]
    )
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
    from overfomo.evaluation.processes import StageError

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


@pytest.mark.parametrize(
    "fields, message",
    [
        (["synth:x"], "synth:SEED"),
        (["/no/such/field"], "field folder"),
        (["synth:5", "synth:5"], "twice"),
    ],
)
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


# --- the default fields (WeedMap twins) and the oracle method --------------------------------------------


def test_the_default_fields_are_the_five_weedmap_twins(tmp_path):
    from overfomo.evaluation.specs import DEFAULT_FIELDS

    cfg = EvalConfig(out=tmp_path / "eval")
    assert cfg.fields == list(DEFAULT_FIELDS) == [f"weedmap:00{i}" for i in range(5)]
    specs = [parse_field_spec(f, default_size_m=(30.0, 40.0)) for f in cfg.fields]
    assert [s.name for s in specs] == [f"weedmap-00{i}" for i in range(5)]
    assert [s.weedmap for s in specs] == ["000", "001", "002", "003", "004"]
    # the paper's protocol: 5 fields x 4 speeds x the methods, plus one ideal per field
    assert len(flight_specs(cfg, [s.name for s in specs])) == 5 * 4 * len(cfg.methods) + 5
    with pytest.raises(UserError, match="weedmap:NNN"):
        parse_field_spec("weedmap:007", default_size_m=(30.0, 40.0))


def test_a_weedmap_twin_is_generated_once_and_reused(tmp_path):
    """The real stage at the evaluation's 1 cm (the smallest twin, 004: 13 Mpx)."""
    from overfomo.evaluation.stages import prepare_field

    paths = EvalPaths(tmp_path / "eval")
    spec = parse_field_spec("weedmap:004", default_size_m=(30.0, 40.0))
    folder = prepare_field(spec, paths)
    assert folder == paths.field("weedmap-004")
    meta = json.loads((folder / "field.json").read_text())
    assert meta["gsd_m"] == 0.01 and meta["seed"] == 64 and meta["twin_of"]["name"] == "004"
    stamp = (folder / "orthomosaic.tif").stat().st_mtime_ns
    assert prepare_field(spec, paths) == folder  # resumable: the folder is kept, not generated again
    assert (folder / "orthomosaic.tif").stat().st_mtime_ns == stamp


def test_the_oracle_needs_labels_and_flies_with_the_field(tmp_path):
    from overfomo.evaluation.processes import SitlFlight

    bare = tmp_path / "no-labels"
    bare.mkdir()
    (bare / "field.geojson").write_text(
        '{"type": "Polygon", "coordinates": [[[6.989, 50.614], [6.990, 50.614], '
        "[6.990, 50.6146], [6.989, 50.614]]]}"
    )
    with pytest.raises(UserError, match="oracle method reads the ground truth"):
        run_evaluation(
            config(tmp_path, fields=[str(bare)], methods=["stc-pa", "oracle"]),
            fly=SimulatedFlights(),
            segmenter=GreennessSegmenter(),
        )
    assert not (tmp_path / "eval").exists()  # refused before anything was written
    config(tmp_path, fields=[str(bare)], methods=["stc-pa"]).check()  # without the oracle it is fine
    flight = SitlFlight(
        field_dir=tmp_path / "twin",
        log_dir=tmp_path / "log",
        work_dir=tmp_path / "work",
        law="oracle",
        nominal=3.0,
        q=1.0,
        oracle_field=tmp_path / "twin",
    )
    _, fly = flight.commands(14540, 5600, tmp_path / "log.partial")
    assert fly[fly.index("--law") + 1] == "oracle"
    assert fly[fly.index("--oracle-field") + 1] == str(tmp_path / "twin")


def test_the_report_sets_the_oracle_beside_the_others():
    from overfomo.evaluation.comparison import comparison_notes, summary_table

    def row(method, speed, iou_crop, iou_weed, time_s, ideal=False):
        return {
            "field": "weedmap-000",
            "method": method,
            "speed": speed,
            "ideal": ideal,
            "iou_crop": iou_crop,
            "iou_weed": iou_weed,
            "flight_time_s": time_s,
            "status": "ok",
        }

    rows = [
        row("stc-pa", 2.0, 0.85, 0.45, 180.0, ideal=True),
        row("stc-pa", 6.0, 0.80, 0.38, 90.0),
        row("overfomo-paper", 6.0, 0.81, 0.39, 92.0),
        row("oracle", 6.0, 0.83, 0.42, 88.0),
    ]
    _, table = summary_table(rows)
    assert [r[1] for r in table] == ["ideal (STC-PA, no blur)", "stc-pa", "overfomo-paper", "oracle"]
    notes = comparison_notes(rows)
    assert any(
        n.startswith("oracle vs stc-pa at 6 m/s") and "IoU weed 0.420 vs 0.380 (better)" in n for n in notes
    )
