"""The evaluation's numbers: the table per speed and method, the plain comparison with STC-PA, and the
paired differences over the fields with their bootstrap intervals (NOISE_RULE says when one is inside the
noise). Pure: rows of results.json in, tables and notes out.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ground_tools.report.document import fmt
from overfomo.evaluation.specs import METHODS

BASELINE = "stc-pa"
PAIRED_METRICS = (
    ("iou_crop", "IoU crop", 3),
    ("iou_weed", "IoU weed", 3),
    ("flight_time_s", "flight time (s)", 1),
)
BOOTSTRAP_RESAMPLES = 10_000
BOOTSTRAP_SEED = 12  # fixed: the same results give the same intervals
ZERO_TOLERANCE = 1e-9  # an interval that ends this close to 0 contains it (float rounding of equal scores)
NOISE_RULE = (
    "A difference is 'inside the noise' when its 95 % bootstrap interval over the fields contains 0. "
    "Lockstep flights are reproducible, so the same flight repeated differs by exactly 0; the noise "
    "that remains is the field-to-field spread of the difference (each field is its own seeded "
    "synthetic world), and the interval measures it. With fewer than 3 fields the interval says "
    "nothing, and every difference is reported as inside the noise."
)


def summary_table(rows: list[dict]) -> tuple[list[str], list[list[str]]]:
    """Per nominal speed and method: mean (std) over fields of IoU crop, IoU weed and flight time."""

    def stat(values: list[float], digits: int) -> str:
        values = [v for v in values if isinstance(v, int | float) and math.isfinite(v)]
        if not values:
            return "-"
        mean = sum(values) / len(values)
        if len(values) == 1:
            return fmt(mean, digits)
        std = math.sqrt(sum((v - mean) ** 2 for v in values) / len(values))
        return f"{fmt(mean, digits)} ± {fmt(std, digits)}"

    groups: dict[tuple, list[dict]] = {}
    for row in rows:
        groups.setdefault(
            (row["speed"], not row["ideal"], row["method"] if not row["ideal"] else "ideal"), []
        ).append(row)
    header = ["nominal speed (m/s)", "method", "IoU crop", "IoU weed", "flight time (s)", "fields"]
    table = []
    order = {m: i for i, m in enumerate(METHODS)}
    for (speed, _, method), group in sorted(
        groups.items(), key=lambda kv: (kv[0][0], kv[0][1], order.get(kv[0][2], -1))
    ):
        ok = [r for r in group if r["status"] == "ok"]
        name = "ideal (STC-PA, no blur)" if method == "ideal" else method
        table.append(
            [
                f"{speed:g}",
                name,
                stat([r["iou_crop"] for r in ok], 3),
                stat([r["iou_weed"] for r in ok], 3),
                stat([r["flight_time_s"] for r in ok], 0),
                f"{len(ok)}/{len(group)}",
            ]
        )
    return header, table


def comparison_notes(rows: list[dict]) -> list[str]:
    """Plain statements of where each OverFOMO variant beats STC-PA and where it does not (mean over
    fields)."""

    def mean(method: str, speed: float, key: str) -> float | None:
        values = [
            r[key]
            for r in rows
            if r["method"] == method
            and r["speed"] == speed
            and not r["ideal"]
            and isinstance(r[key], int | float)
        ]
        return sum(values) / len(values) if values else None

    notes = []
    speeds = sorted({r["speed"] for r in rows if not r["ideal"]})
    for method in [m for m in METHODS if m != "stc-pa" and any(r["method"] == m for r in rows)]:
        for speed in speeds:
            parts = []
            for key, what in (("iou_crop", "IoU crop"), ("iou_weed", "IoU weed")):
                a, b = mean(method, speed, key), mean("stc-pa", speed, key)
                if a is not None and b is not None:
                    verdict = "equal" if abs(a - b) < 0.0005 else "better" if a > b else "worse"
                    parts.append(f"{what} {a:.3f} vs {b:.3f} ({verdict})")
            ta, tb = mean(method, speed, "flight_time_s"), mean("stc-pa", speed, "flight_time_s")
            if ta is not None and tb is not None:
                parts.append(f"flight time {ta:.0f} s vs {tb:.0f} s ({(ta - tb) / tb:+.0%})")
            if parts:
                notes.append(f"{method} vs stc-pa at {speed:g} m/s: " + "; ".join(parts) + ".")
    return notes


def bootstrap_mean_interval(
    values, *, level: float = 0.95, resamples: int = BOOTSTRAP_RESAMPLES, seed: int = BOOTSTRAP_SEED
) -> tuple[float, float, float]:
    """(mean, low, high): the mean and its percentile bootstrap interval at `level`, resampling the values
    with replacement from a seeded generator (deterministic). One value: its interval is the value itself."""
    data = np.asarray(values, dtype=float)
    if data.ndim != 1 or data.size == 0 or not np.all(np.isfinite(data)):
        raise ValueError("bootstrap_mean_interval needs a non-empty list of finite numbers")
    if not 0 < level < 1:
        raise ValueError(f"level must be in (0, 1), got {level}")
    mean = float(data.mean())
    if data.size == 1:
        return mean, mean, mean
    rng = np.random.default_rng(seed)
    means = data[rng.integers(0, data.size, size=(resamples, data.size))].mean(axis=1)
    tail = (1 - level) / 2 * 100
    low, high = np.percentile(means, [tail, 100 - tail])
    return mean, float(low), float(high)


@dataclass(frozen=True, kw_only=True)
class PairedDifference:
    """A method minus STC-PA in one metric at one nominal speed, paired by field."""

    method: str
    speed: float
    metric: str
    fields: int
    mean: float
    low: float
    high: float

    @property
    def inside_noise(self) -> bool:
        """True when the interval contains 0 (or there are too few fields for one): see NOISE_RULE."""
        return self.fields < 3 or self.low <= ZERO_TOLERANCE and self.high >= -ZERO_TOLERANCE


def paired_differences(rows: list[dict], *, baseline: str = BASELINE) -> list[PairedDifference]:
    """Every other method minus `baseline`, per nominal speed and metric, over the fields both scored."""

    def scored(row: dict, key: str) -> bool:
        value = row.get(key)
        return (
            row.get("status", "ok") == "ok"
            and not row.get("ideal")
            and isinstance(value, int | float)
            and math.isfinite(value)
        )

    out = []
    methods = [m for m in METHODS if m != baseline and any(r["method"] == m for r in rows)]
    for speed in sorted({float(r["speed"]) for r in rows if not r.get("ideal")}):
        at_speed = [r for r in rows if float(r["speed"]) == speed]
        for method in methods:
            for key, _, _ in PAIRED_METRICS:
                base = {
                    r["field"]: float(r[key]) for r in at_speed if r["method"] == baseline and scored(r, key)
                }
                mine = {
                    r["field"]: float(r[key]) for r in at_speed if r["method"] == method and scored(r, key)
                }
                common = sorted(base.keys() & mine.keys())
                if not common:
                    continue
                mean, low, high = bootstrap_mean_interval([mine[f] - base[f] for f in common])
                out.append(
                    PairedDifference(
                        method=method,
                        speed=speed,
                        metric=key,
                        fields=len(common),
                        mean=mean,
                        low=low,
                        high=high,
                    )
                )
    return out


def paired_table(differences: list[PairedDifference]) -> tuple[list[str], list[list[str]]]:
    """One row per method and speed: each metric's mean difference [95 % interval] and where it lies."""
    header = ["nominal speed (m/s)", "method minus stc-pa", "fields"]
    header += [f"Δ {what}" for _, what, _ in PAIRED_METRICS]
    groups: dict[tuple[float, str], dict[str, PairedDifference]] = {}
    for d in differences:
        groups.setdefault((d.speed, d.method), {})[d.metric] = d
    order = {m: i for i, m in enumerate(METHODS)}
    table = []
    for (speed, method), by_metric in sorted(groups.items(), key=lambda kv: (kv[0][0], order[kv[0][1]])):
        cells = []
        for key, _, digits in PAIRED_METRICS:
            d = by_metric.get(key)
            cells.append(
                "-"
                if d is None
                else f"{d.mean:+.{digits}f} [{d.low:+.{digits}f}, {d.high:+.{digits}f}] "
                f"({'inside' if d.inside_noise else 'outside'} the noise)"
            )
        fields = max(d.fields for d in by_metric.values())
        table.append([f"{speed:g}", method, str(fields), *cells])
    return header, table
