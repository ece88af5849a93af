"""The same evaluation flown on several vehicles, side by side (README, "The paper's evaluation on PX4" and
"... on ArduPilot"):

    .venv/bin/overfomo evaluate --methods stc-pa overfomo --ideal --speeds 3 6 --out runs/builtin
    .venv/bin/overfomo evaluate --autopilot px4-sih --speedup 2 --true-poses --methods stc-pa overfomo \\
        --ideal --speeds 3 6 --out runs/px4
    .venv/bin/overfomo evaluate --autopilot ardupilot-sitl --speedup 2 --true-poses --methods stc-pa \\
        overfomo --speeds 3 6 --out runs/ardupilot
    .venv/bin/python scripts/compare_vehicles.py runs/builtin runs/px4 runs/ardupilot \\
        --names built-in PX4 ArduPilot

Prints three markdown tables from each folder's results.json: every method and speed on every vehicle (mean
and standard deviation over the fields), each other vehicle minus the first flight by flight (paired by
field, method and speed: mean and 95 % bootstrap interval), and each method's gain over STC-PA on each
vehicle (paired by field, as the evaluation's own report pairs them).
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from ground_tools.report.document import markdown_table
from overfomo.evaluation.comparison import bootstrap_mean_interval, paired_differences

METRICS = (("iou_crop", "IoU crop", 3), ("iou_weed", "IoU weed", 3), ("flight_time_s", "flight time (s)", 1))


def scored_rows(folder: Path) -> list[dict]:
    path = folder / "results.json"
    if not path.is_file():
        raise SystemExit(f"compare_vehicles: {path} does not exist (run `overfomo evaluate --out {folder}`)")
    return [r for r in json.loads(path.read_text())["flights"] if r["status"] == "ok"]


def key(row: dict) -> tuple[str, float, bool]:
    return row["method"], float(row["speed"]), bool(row["ideal"])


def label(method: str, speed: float, ideal: bool) -> list[str]:
    return [f"{speed:g}", "ideal (STC-PA, no blur)" if ideal else method]


def interval(values, digits: int) -> str:
    mean, low, high = bootstrap_mean_interval(values)
    return f"{mean:+.{digits}f} [{low:+.{digits}f}, {high:+.{digits}f}]"


def ordered(groups) -> list:
    return sorted(groups, key=lambda k: (k[1], not k[2], k[0]))


def side_by_side(vehicles: list[list[dict]], names: list[str]) -> tuple[list[str], list[list[str]]]:
    header = ["nominal speed (m/s)", "method"]
    header += [f"{what}, {' / '.join(names)}" for _, what, _ in METRICS]
    header += [f"mean speed (m/s), {' / '.join(names)}"]
    rows = []
    for group in ordered({key(r) for rows_of in vehicles for r in rows_of}):
        cells = label(*group)
        for metric, _, digits in (*METRICS, ("mean_speed_mps", "", 2)):
            shown = []
            for rows_of in vehicles:
                values = [float(r[metric]) for r in rows_of if key(r) == group and r[metric] is not None]
                shown.append(f"{np.mean(values):.{digits}f} ± {np.std(values):.{digits}f}" if values else "-")
            cells.append(" / ".join(shown))
        rows.append(cells)
    return header, rows


def flight_by_flight(a: list[dict], b: list[dict]) -> tuple[list[str], list[list[str]]]:
    header = ["nominal speed (m/s)", "method", "fields"] + [f"Δ {what}" for _, what, _ in METRICS]
    rows = []
    for group in ordered({key(r) for r in a} & {key(r) for r in b}):
        first = {r["field"]: r for r in a if key(r) == group}
        second = {r["field"]: r for r in b if key(r) == group}
        fields = sorted(first.keys() & second.keys())
        cells = [*label(*group), str(len(fields))]
        for metric, _, digits in METRICS:
            cells.append(
                interval([float(second[f][metric]) - float(first[f][metric]) for f in fields], digits)
            )
        rows.append(cells)
    return header, rows


def law_gains(vehicles: list[list[dict]], names: list[str]) -> tuple[list[str], list[list[str]]]:
    header = ["nominal speed (m/s)", "method minus stc-pa"]
    header += [f"Δ {what}, {name}" for _, what, _ in METRICS for name in names]
    gains = [{(d.method, d.speed, d.metric): d for d in paired_differences(rows)} for rows in vehicles]
    rows = []
    for method, speed in sorted({(m, s) for found in gains for m, s, _ in found}, key=lambda k: (k[1], k[0])):
        cells = [f"{speed:g}", method]
        for metric, _, digits in METRICS:
            for found in gains:
                d = found.get((method, speed, metric))
                cells.append(
                    "-" if d is None else f"{d.mean:+.{digits}f} [{d.low:+.{digits}f}, {d.high:+.{digits}f}]"
                )
        rows.append(cells)
    return header, rows


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument(
        "folders", type=Path, nargs="+", help="evaluation folders, the reference first (e.g. the built-in's)"
    )
    parser.add_argument("--names", nargs="+", metavar="NAME", help="one a folder (default: built-in PX4)")
    args = parser.parse_args(argv)
    names = args.names or ["built-in", "PX4", *(f"vehicle {i}" for i in range(3, len(args.folders) + 1))]
    if len(args.folders) < 2 or len(names) < len(args.folders):
        parser.error("give two evaluation folders or more, and a --names for each")
    names = names[: len(args.folders)]
    vehicles = [scored_rows(folder) for folder in args.folders]
    tables = [
        (f"Every vehicle, {' / '.join(names)} (mean ± std over the fields)", side_by_side(vehicles, names))
    ]
    for name, rows in zip(names[1:], vehicles[1:], strict=True):
        tables.append(
            (
                f"{name} minus {names[0]}, flight by flight (paired by field; 95 % bootstrap interval)",
                flight_by_flight(vehicles[0], rows),
            )
        )
    tables.append(
        ("The law's gain over STC-PA on each vehicle (paired by field)", law_gains(vehicles, names))
    )
    for title, table in tables:
        print(f"\n{title}\n")
        print(markdown_table(*table))
    return 0


if __name__ == "__main__":
    sys.exit(main())
