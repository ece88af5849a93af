"""The evaluation's paired statistics and figures, from a synthetic results table (nothing flies), and the
`overfomo evaluate` flags that need no flight: --report-only, --gps-noise and --gcps."""

from __future__ import annotations

import json

import numpy as np
import pytest
from cli_fixtures import run_cli

from overfomo.evaluation.comparison import bootstrap_mean_interval, paired_differences
from overfomo.evaluation.report import report_from_results

FIELDS = [f"weedmap-00{i}" for i in range(5)]


def row(field, method, speed, iou_crop, iou_weed, time_s, *, ideal=False, status="ok"):
    return {
        "field": field,
        "method": method,
        "speed": speed,
        "q": 1.0,
        "ideal": ideal,
        "iou_crop": iou_crop,
        "iou_weed": iou_weed,
        "flight_time_s": time_s,
        "coverage": 0.99,
        "ssim_mean": 0.9,
        "frames": 100,
        "mean_speed_mps": speed,
        "mean_speed_cmd_mps": speed,
        "speed_excess_mps": 0.0,
        "status": status,
        "error": "" if status == "ok" else "the companion exited with 1",
    }


def synthetic_rows() -> list[dict]:
    """Five fields; overfomo-paper is better than STC-PA on every field (clearly outside the noise), the
    oracle's weed IoU is better on some fields and worse on others (inside it)."""
    rows = []
    for i, field in enumerate(FIELDS):
        rows.append(row(field, "stc-pa", 2.0, 0.86, 0.46, 180.0 + i, ideal=True))
        for speed in (3.0, 6.0):
            base_crop, base_weed, base_time = (
                0.84 - 0.01 * speed + 0.004 * i,
                0.44 - 0.01 * speed,
                130 / speed * 3,
            )
            rows.append(row(field, "stc-pa", speed, base_crop, base_weed, base_time + i))
            rows.append(
                row(
                    field,
                    "overfomo-paper",
                    speed,
                    base_crop + 0.02 + 0.001 * i,
                    base_weed + 0.01,
                    base_time + i + 2.0,
                )
            )
            rows.append(
                row(field, "oracle", speed, base_crop, base_weed + (0.01 if i % 2 else -0.01), base_time + i)
            )
    return rows


def test_the_bootstrap_interval_covers_the_true_mean_about_95_percent_of_the_time():
    rng = np.random.default_rng(5)
    true_mean, trials = 0.3, 300
    covered = 0
    for _ in range(trials):
        _, low, high = bootstrap_mean_interval(rng.normal(true_mean, 1.0, size=30), resamples=2000)
        covered += low <= true_mean <= high
    assert 0.89 <= covered / trials <= 0.99  # percentile bootstrap at n = 30: a little under 95 %


def test_the_bootstrap_is_deterministic_and_brackets_the_mean():
    values = [0.01, 0.03, -0.02, 0.05, 0.02]
    first = bootstrap_mean_interval(values)
    assert first == bootstrap_mean_interval(values)
    mean, low, high = first
    assert mean == pytest.approx(np.mean(values))
    assert min(values) <= low < mean < high <= max(values)
    assert bootstrap_mean_interval([0.4]) == (0.4, 0.4, 0.4)
    with pytest.raises(ValueError):
        bootstrap_mean_interval([])


def test_paired_differences_are_marked_inside_or_outside_the_noise():
    differences = {(d.method, d.speed, d.metric): d for d in paired_differences(synthetic_rows())}
    crop = differences[("overfomo-paper", 6.0, "iou_crop")]
    assert crop.fields == 5
    assert crop.mean == pytest.approx(0.022)
    assert 0 < crop.low <= crop.mean <= crop.high
    assert not crop.inside_noise
    assert differences[("overfomo-paper", 3.0, "flight_time_s")].mean == pytest.approx(2.0)
    assert not differences[("overfomo-paper", 3.0, "flight_time_s")].inside_noise
    weed = differences[("oracle", 3.0, "iou_weed")]
    assert weed.low < 0 < weed.high and weed.inside_noise
    assert ("stc-pa", 3.0, "iou_crop") not in differences  # the baseline is not paired with itself
    assert not any(d.speed == 2.0 for d in differences.values())  # the ideal is no method's pair


def test_only_fields_both_methods_scored_are_paired_and_two_fields_are_inside_the_noise():
    rows = [r for r in synthetic_rows() if r["field"] in FIELDS[:3]]
    rows = [
        dict(r, status="failed", iou_crop=None)
        if (r["field"] == FIELDS[2] and r["method"] == "stc-pa")
        else r
        for r in rows
    ]
    differences = {(d.method, d.speed, d.metric): d for d in paired_differences(rows)}
    assert differences[("overfomo-paper", 6.0, "iou_crop")].fields == 2
    assert differences[("overfomo-paper", 6.0, "iou_crop")].inside_noise  # too few fields for an interval


def write_results(out, rows):
    """results.json as the runner writes it, and each scored flight's score.json with an SSIM histogram."""
    out.mkdir(parents=True)
    (out / "results.json").write_text(json.dumps({"flights": rows}))
    edges = np.linspace(-1, 1, 201)
    for r in rows:
        key = f"ideal-{r['speed']:g}" if r["ideal"] else f"{r['method']}-{r['speed']:g}"
        score = out / "flights" / r["field"] / key / "score"
        score.mkdir(parents=True)
        centre = 0.95 if r["ideal"] else 1.0 - 0.05 * r["speed"]
        fraction = np.exp(-(((edges[:-1] - centre) / 0.05) ** 2))
        (score / "score.json").write_text(
            json.dumps(
                {
                    "ssim_histogram": {
                        "edges": edges.tolist(),
                        "fraction": (fraction / fraction.sum()).tolist(),
                        "count": 1000,
                    }
                }
            )
        )


def test_the_report_and_its_figures_are_redrawn_from_the_results_without_flying(tmp_path):
    out = tmp_path / "eval"
    rows = synthetic_rows() + [
        row("weedmap-000", "overfomo-calibrated", 3.0, None, None, None, status="failed")
    ]
    write_results(out, rows)
    report = report_from_results(out)
    for name in ("iou_vs_speed.png", "pareto.png", "ssim_histograms.png", "flight_time.png"):
        figure = out / "figures" / name
        assert figure.is_file() and figure.stat().st_size > 10_000, name
    text = report.read_text()
    assert "Paired differences against STC-PA" in text and "95 % bootstrap interval" in text
    assert "+0.022 [" in text and "(outside the noise)" in text and "(inside the noise)" in text
    assert "contains 0" in text  # the report says what the noise is
    assert "Failed flights" in text
    assert (out / "report.html").is_file()
    # The command does the same, and says where the report is.
    (out / "report.md").unlink()
    done = run_cli("evaluate", "--report-only", str(out))
    assert done.returncode == 0, done.stderr
    assert (out / "report.md").is_file() and str(out / "report.md") in done.stdout


def test_pareto_front():
    from ground_tools.report.evaluation_figures import pareto_front

    points = [(100.0, 1.2), (90.0, 1.25), (120.0, 1.3), (95.0, 1.1), (90.0, 1.25)]
    assert [points[i] for i in pareto_front(points)][:1] == [(90.0, 1.25)]
    assert 2 in pareto_front(points) and 0 not in pareto_front(points) and 3 not in pareto_front(points)


@pytest.mark.parametrize(
    "args, message",
    [
        (["--report-only", "{tmp}/nothing"], "does not exist"),
        (["--out", "{tmp}/a", "--report-only", "{tmp}/a"], "not both"),
        (
            ["--fields", "synth:2", "--out", "{tmp}/e", "--gps-noise", "-1"],
            "--gps-noise must be a non-negative",
        ),
        (
            ["--fields", "synth:2", "--out", "{tmp}/e", "--gps-noise", "lots"],
            "--gps-noise must be a non-negative",
        ),
        (["--fields", "synth:2", "--out", "{tmp}/e", "--gcps", "12"], "--gcps must be 0 to 9"),
    ],
)
def test_bad_evaluate_input_is_one_line_and_exit_2_with_nothing_written(tmp_path, args, message):
    done = run_cli("evaluate", *[a.format(tmp=tmp_path) for a in args])
    assert done.returncode == 2
    assert message in done.stderr and len(done.stderr.strip().splitlines()) == 1, done.stderr
    assert not (tmp_path / "e").exists() and not (tmp_path / "nothing").exists()


def test_gps_noise_reaches_every_simulated_vehicle_with_a_seed_per_field(tmp_path):
    from overfomo.evaluation.processes import SitlFlight
    from overfomo.evaluation.stages import gnss_seed

    def sitl_command(noise):
        flight = SitlFlight(
            field_dir=tmp_path,
            log_dir=tmp_path / "log",
            work_dir=tmp_path,
            law="constant",
            nominal=3.0,
            q=1.0,
            gps_noise_m=noise,
            seed=gnss_seed("weedmap-001"),
        )
        return flight.commands(14540, 5600, tmp_path / "log.partial")[0]

    noisy = sitl_command(1.5)
    assert noisy[noisy.index("--gps-noise") + 1] == "1.5"
    assert noisy[noisy.index("--seed") + 1] == str(gnss_seed("weedmap-001"))
    assert "--gps-noise" not in sitl_command(0.0)  # the default: exact geotags, the bridge's own default
    assert gnss_seed("weedmap-001") == gnss_seed("weedmap-001") != gnss_seed("weedmap-002")


def test_the_report_draws_the_comparison_from_the_kept_maps_and_scores_no_mosaic_again(
    tmp_path, monkeypatch, caplog
):
    """The scoring stage keeps each compared flight's display maps; the report draws its SSIM and path
    figures from them without scoring (so segmenting) any mosaic again. A run folder from before they were
    kept falls back to scoring the mosaics, with one log line, and draws the very same figures."""
    import logging

    from ground_fixtures import GreennessSegmenter, open_field, write_flight

    import ground_tools.scoring.mosaic_score as scoring
    from overfomo.evaluation.paths import EvalPaths
    from overfomo.evaluation.runner import run_evaluation
    from overfomo.evaluation.specs import EvalConfig

    class CountingSegmenter(GreennessSegmenter):
        def __init__(self):
            self.calls = 0

        def probabilities(self, rgb):
            self.calls += 1
            return super().probabilities(rgb)

    def fly(spec, ctx):
        return write_flight(ctx.paths.log(spec), open_field(ctx.fields[spec.field]), speed=spec.speed)

    out = tmp_path / "eval"
    config = EvalConfig(
        out=out, fields=["synth:5:12x16"], speeds=[3.0, 5.0], q=1.0, methods=["stc-pa"], ideal=False, jobs=1
    )
    segmenter = CountingSegmenter()
    run_evaluation(config, fly=fly, segmenter=segmenter)
    assert segmenter.calls > 0  # the scoring stage segmented each mosaic once
    paths = EvalPaths(out)
    kept = [
        p.parent.parent.name for p in sorted(paths.out.glob(f"flights/*/*/score/{scoring.DISPLAY_MAPS_FILE}"))
    ]
    assert kept == ["stc-pa-3"]  # only the flights the comparison shows (3 m/s, the paper's speed)

    rescored = []
    real_score_mosaic = scoring.score_mosaic

    def counting_score_mosaic(*args, **kwargs):
        rescored.append(args[2])  # the segmenter it was given
        return real_score_mosaic(*args, **kwargs)

    monkeypatch.setattr(scoring, "score_mosaic", counting_score_mosaic)
    figures = ("ssim_comparison.png", "paths.png")
    segmenter.calls = 0
    with caplog.at_level(logging.INFO, logger="overfomo.evaluation.report_figures"):
        report_from_results(out)
    assert rescored == [] and segmenter.calls == 0
    assert not [r for r in caplog.records if scoring.DISPLAY_MAPS_FILE in r.getMessage()]
    drawn = {name: (paths.figures / name).read_bytes() for name in figures}

    # An older run folder, without the kept maps: the mosaic is scored again (not segmented), and logged.
    next(paths.out.glob(f"flights/*/*/score/{scoring.DISPLAY_MAPS_FILE}")).unlink()
    caplog.clear()
    with caplog.at_level(logging.INFO, logger="overfomo.evaluation.report_figures"):
        report_from_results(out)
    assert rescored == [None]
    assert len([r for r in caplog.records if scoring.DISPLAY_MAPS_FILE in r.getMessage()]) == 1
    assert {name: (paths.figures / name).read_bytes() for name in figures} == drawn
