"""`overfomo evaluate --ray`: each flight a Ray task on a local two-CPU Ray instance. The same sweep gives the
same results.csv as the sequential run, a failed task is retried once and then recorded, finished flights
are not flown again, and an unreachable cluster is a one-line error in seconds."""

import csv
import json
import os
import socket
import time
from pathlib import Path

import pytest
from cli_fixtures import run_cli

from overfomo.evaluation.paths import EvalPaths
from overfomo.evaluation.processes import StageError
from overfomo.evaluation.runner import run_evaluation
from overfomo.evaluation.specs import EvalConfig, RaySettings, flight_specs

ray = pytest.importorskip(
    "ray", reason="Ray is not installed: pip install 'overfomo[cluster]' (make test does)"
)

# The columns of results.csv that hold wall-clock measurements, which no two runs share: none. Lockstep
# flights run on simulated time, so flight_time_s and every speed are simulated values.
WALL_CLOCK_COLUMNS: set[str] = set()
# Lockstep flights repeat exactly (docs/sitl_bridge.md, "Reproducible flights"): every other column of the
# sequential run and the Ray run must be equal, flight_time_s, coverage, IoU and speeds included.


@pytest.fixture(scope="module")
def local_ray():
    """A local Ray instance with two CPUs (two flights at once), a small object store and no dashboard; its
    workers import the tests' helpers (a fly stage of a test's own travels to them)."""
    tests = str(Path(__file__).resolve().parent)
    saved = os.environ.get("PYTHONPATH")
    os.environ["PYTHONPATH"] = os.pathsep.join(p for p in [tests, saved] if p)
    try:
        ray.init(
            num_cpus=2, object_store_memory=80 * 1024 * 1024, include_dashboard=False, log_to_driver=False
        )
        yield ray
    finally:
        ray.shutdown()
        if saved is None:
            os.environ.pop("PYTHONPATH", None)
        else:
            os.environ["PYTHONPATH"] = saved


def read_rows(path: Path) -> list[dict]:
    with open(path) as fh:
        return list(csv.DictReader(fh))


@pytest.mark.slow
def test_a_sweep_on_ray_gives_the_sequential_results_and_resumes(tmp_path, tiny_model, local_ray):
    def config(out: str, **extra) -> EvalConfig:
        return EvalConfig(
            out=tmp_path / out,
            fields=["synth:3:12x16"],
            speeds=[4.0],
            q=1.0,
            methods=["stc-pa", "overfomo-paper"],
            ideal=False,
            model=tiny_model,
            flight_timeout_s=150,
            **extra,
        )

    sequential = run_evaluation(config("sequential", jobs=1))
    assert sequential.failed == [], [r["error"] for r in sequential.rows]
    on_ray = run_evaluation(config("ray", ray=RaySettings()))
    assert on_ray.failed == [], [r["error"] for r in on_ray.rows]
    assert sorted(on_ray.ran) == ["synthetic-3 overfomo-paper-4", "synthetic-3 stc-pa-4"]

    expected = read_rows(tmp_path / "sequential" / "results.csv")
    got = read_rows(tmp_path / "ray" / "results.csv")
    assert len(got) == len(expected) == 2
    assert [(r["method"], r["status"]) for r in got] == [(r["method"], r["status"]) for r in expected]

    # Each task took its own ports: the two flights flew at once on one machine without a clash.
    paths = EvalPaths(tmp_path / "ray")
    ports = set()
    for spec in flight_specs(config("ray"), ["synthetic-3"]):
        command = (paths.flight(spec) / "sitl.log").read_text().splitlines()[0]
        ports.add(command.split("udpout://127.0.0.1:")[1].split()[0])
        assert not paths.failed(spec).exists()
    assert len(ports) == 2
    windows = []  # and they did fly at once: two workers
    for spec in flight_specs(config("ray"), ["synthetic-3"]):
        events = [json.loads(line) for line in (paths.log(spec) / "events.jsonl").read_text().splitlines()]
        windows.append((events[0]["t_wall"], events[-1]["t_wall"]))
    assert max(start for start, _ in windows) < min(end for _, end in windows)

    again = run_evaluation(config("ray", ray=RaySettings()))  # resumable: nothing is flown again
    assert again.ran == [] and len(again.skipped) == 2
    assert read_rows(tmp_path / "ray" / "results.csv") == got

    differences = {
        (row["method"], column): (want[column], row[column])
        for want, row in zip(expected, got, strict=True)
        for column in want
        if column not in WALL_CLOCK_COLUMNS and want[column] != row[column]
    }
    assert differences == {}, f"lockstep flights differ; (method, column): (sequential, ray) {differences}"


def flaky_fly(spec, ctx):
    """A fly stage that fails on its first try of every flight, and on every try of STC-PA; each try leaves
    a line in the flight's folder (the only folder a task writes)."""
    from ground_fixtures import open_field, write_flight

    tries = ctx.paths.flight(spec) / "tries.txt"
    tries.parent.mkdir(parents=True, exist_ok=True)
    with open(tries, "a") as fh:
        fh.write(f"{os.getpid()}\n")
    if spec.method == "stc-pa" or len(tries.read_text().splitlines()) == 1:
        raise StageError("fly", "the companion exited with 1", "see fly.log")
    return write_flight(ctx.paths.log(spec), open_field(ctx.fields[spec.field]), speed=spec.speed)


@pytest.mark.slow
def test_a_failed_task_is_retried_once_then_recorded_as_failed(tmp_path, local_ray):
    from ground_fixtures import GreennessSegmenter

    config = EvalConfig(
        out=tmp_path / "eval",
        fields=["synth:5:12x16"],
        speeds=[3.0],
        q=1.0,
        methods=["stc-pa", "overfomo-paper"],
        ideal=False,
        ray=RaySettings(),
    )
    outcome = run_evaluation(config, fly=flaky_fly, segmenter=GreennessSegmenter())
    paths = EvalPaths(config.out)
    stc, overfomo = flight_specs(config, ["synthetic-5"])
    assert len((paths.flight(stc) / "tries.txt").read_text().splitlines()) == 2  # tried, and once more
    assert len((paths.flight(overfomo) / "tries.txt").read_text().splitlines()) == 2  # its retry worked
    assert outcome.failed == ["synthetic-5 stc-pa-3"]
    rows = {r["method"]: r for r in read_rows(paths.results_csv)}
    assert rows["stc-pa"]["status"] == "failed" and rows["stc-pa"]["error"] == (
        "fly: the companion exited with 1 (see fly.log)"
    )  # the flight's own error, not Ray's wrapper
    assert rows["overfomo-paper"]["status"] == "ok" and float(rows["overfomo-paper"]["coverage"]) > 0.5
    assert "companion exited" in json.loads(paths.failed(stc).read_text())["error"]


def test_an_unreachable_cluster_is_a_one_line_error_in_seconds(tmp_path):
    with socket.socket() as sock:  # a port nothing listens on
        sock.bind(("127.0.0.1", 0))
        port = sock.getsockname()[1]
    started = time.monotonic()
    result = run_cli(
        "evaluate",
        "--out",
        str(tmp_path / "eval"),
        "--fields",
        "synth:5:12x16",
        "--ray",
        f"127.0.0.1:{port}",
        timeout=60,
    )
    assert time.monotonic() - started < 30
    assert result.returncode == 2, result.stderr
    lines = result.stderr.strip().splitlines()
    assert (
        len(lines) == 1
        and "cannot reach a Ray cluster there" in lines[0]
        and "Traceback" not in result.stderr
    )
    assert not (tmp_path / "eval").exists()  # refused before any work
    bad = run_cli(
        "evaluate", "--out", str(tmp_path / "eval"), "--fields", "synth:5:12x16", "--ray", "head-only"
    )
    assert bad.returncode == 2 and "HOST:PORT" in bad.stderr
