"""The evaluation's figures: IoU and flight time against speed, the Pareto plot, SSIM histograms, and the
methods' SSIM maps and paths side by side (drawn with ground_tools.report.figures' pieces)."""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ground_tools.report.figures import (
    histogram_floor,
    legend_if_any,
    plot_path,
    plot_ssim_map,
    pyplot,
    save_figure,
)

METHOD_STYLE = {
    "stc-pa": {"color": "tab:blue", "label": "STC-PA"},
    "overfomo-paper": {"color": "tab:orange", "label": "OverFOMO (paper key points)"},
    "overfomo-calibrated": {"color": "tab:green", "label": "OverFOMO (calibrated)"},
    "overfomo": {"color": "tab:green", "label": "OverFOMO"},
    "oracle": {"color": "tab:gray", "label": "oracle (true cr, evaluation only)"},
}


def _style(method: str) -> dict:
    return METHOD_STYLE.get(method, {"color": None, "label": method})


def aggregate(rows: Sequence[Mapping], key: str) -> dict[str, dict[float, tuple[float, float, int]]]:
    """{method: {speed: (mean, std, n)}} of a numeric column over fields."""
    groups: dict[str, dict[float, list[float]]] = {}
    for row in rows:
        value = row.get(key)
        if isinstance(value, int | float) and math.isfinite(value) and not row.get("ideal"):
            groups.setdefault(row["method"], {}).setdefault(float(row["speed"]), []).append(float(value))
    return {
        m: {s: (float(np.mean(v)), float(np.std(v)), len(v)) for s, v in sorted(by.items())}
        for m, by in groups.items()
    }


def plot_iou_vs_speed(rows: Sequence[Mapping], path: Path) -> Path:
    """IoU per class against nominal speed: mean line and spread (std) over fields; the ideal as a star."""
    plt = pyplot()
    fig, axes = plt.subplots(2, 1, figsize=(7, 8), sharex=True)
    for ax, cls in zip(axes, ("crop", "weed"), strict=True):
        for method, by_speed in aggregate(rows, f"iou_{cls}").items():
            speeds = np.array(list(by_speed))
            mean = np.array([v[0] for v in by_speed.values()])
            std = np.array([v[1] for v in by_speed.values()])
            style = _style(method)
            ax.plot(speeds, mean, marker="o", **style)
            ax.fill_between(speeds, mean - std, mean + std, color=style["color"], alpha=0.2)
        _plot_ideal(ax, rows, f"iou_{cls}", "ideal: STC-PA {speed:g} m/s, no blur")
        ax.set_ylabel(f"IoU {cls}")
        ax.grid(alpha=0.3)
        legend_if_any(ax)
    axes[-1].set_xlabel("nominal speed (m/s)")
    fig.suptitle("IoU of the rebuilt orthomosaic (mean and std over fields)")
    return save_figure(fig, path)


def _plot_ideal(ax, rows: Sequence[Mapping], column: str, label: str) -> None:
    """The ideal flight's mean `column` over fields as a black star at its speed; `label` may name {speed}."""
    ideal = [r[column] for r in rows if r.get("ideal") and isinstance(r.get(column), int | float)]
    if not ideal:
        return
    ideal_speed = next(float(r["speed"]) for r in rows if r.get("ideal"))
    ax.plot(
        [ideal_speed],
        [np.mean(ideal)],
        marker="*",
        markersize=15,
        color="black",
        linestyle="none",
        label=label.format(speed=ideal_speed),
    )


def plot_flight_time(rows: Sequence[Mapping], path: Path) -> Path:
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for method, by_speed in aggregate(rows, "flight_time_s").items():
        speeds = np.array(list(by_speed))
        mean = np.array([v[0] for v in by_speed.values()])
        std = np.array([v[1] for v in by_speed.values()])
        style = _style(method)
        ax.errorbar(speeds, mean, yerr=std, marker="o", capsize=3, **style)
    _plot_ideal(ax, rows, "flight_time_s", "ideal")
    ax.set_xlabel("nominal speed (m/s)")
    ax.set_ylabel("flight time (s)")
    ax.grid(alpha=0.3)
    legend_if_any(ax)
    return save_figure(fig, path)


def pareto_front(points: Sequence[tuple[float, float]]) -> list[int]:
    """Indices of the (time, quality) points no other point beats in both (shorter or equal time and higher
    or equal quality, one of them strictly), in order of time."""
    front = []
    for i, (t, q) in enumerate(points):
        dominated = any(
            t2 <= t and q2 >= q and (t2 < t or q2 > q) for j, (t2, q2) in enumerate(points) if j != i
        )
        if not dominated:
            front.append(i)
    return sorted(front, key=lambda i: points[i][0])


def plot_pareto(rows: Sequence[Mapping], path: Path) -> Path:
    """IoU crop + IoU weed against flight time: one point per method and nominal speed (mean over fields),
    the ideal as a star, and the Pareto front (no point both faster and better) as a dashed line."""
    plt = pyplot()
    points: list[tuple[float, float]] = []
    fig, ax = plt.subplots(figsize=(7, 5))
    groups: dict[tuple[str, float], list[tuple[float, float]]] = {}
    for row in rows:
        crop, weed, time_s = row.get("iou_crop"), row.get("iou_weed"), row.get("flight_time_s")
        if all(isinstance(v, int | float) and math.isfinite(v) for v in (crop, weed, time_s)):
            method = "ideal" if row.get("ideal") else row["method"]
            groups.setdefault((method, float(row["speed"])), []).append((float(time_s), float(crop + weed)))
    by_method: dict[str, list[tuple[float, float, float]]] = {}
    for (method, speed), values in sorted(groups.items(), key=lambda kv: kv[0][1]):
        t, q = np.mean(values, axis=0)
        by_method.setdefault(method, []).append((float(t), float(q), speed))
        points.append((float(t), float(q)))
    for method, values in by_method.items():
        t, q = [v[0] for v in values], [v[1] for v in values]
        if method == "ideal":
            ax.plot(
                t,
                q,
                marker="*",
                markersize=15,
                color="black",
                linestyle="none",
                label=f"ideal: STC-PA {values[0][2]:g} m/s, no blur",
            )
            continue
        style = _style(method)
        ax.plot(t, q, marker="o", **style)
        for ti, qi, speed in values:
            ax.annotate(f"{speed:g}", (ti, qi), textcoords="offset points", xytext=(4, 4), fontsize=7)
    if points:
        front = [points[i] for i in pareto_front(points)]
        ax.plot(
            [p[0] for p in front],
            [p[1] for p in front],
            linestyle="--",
            color="grey",
            linewidth=1,
            label="Pareto front",
        )
    ax.set_xlabel("flight time (s)")
    ax.set_ylabel("IoU crop + IoU weed")
    ax.set_title("map quality against flight time (mean over fields; labels: nominal speed in m/s)")
    ax.grid(alpha=0.3)
    legend_if_any(ax)
    return save_figure(fig, path)


def plot_ssim_histograms(histograms: Sequence[tuple[str, float, dict]], path: Path) -> Path:
    """The paper's figure 6: SSIM histograms of the mosaics, one panel per nominal speed with each method's
    histogram (the mean over its fields' flights) and the ideal's in every panel for reference.
    `histograms`: (method or "ideal", nominal speed, {"edges", "fraction"}) per flight."""
    plt = pyplot()
    pooled: dict[tuple[str, float], list[dict]] = {}
    for method, speed, hist in histograms:
        pooled.setdefault((method, float(speed)), []).append(hist)
    speeds = sorted({speed for method, speed in pooled if method != "ideal"}) or sorted(
        {s for _, s in pooled}
    )
    ideal = [(key, hists) for key, hists in pooled.items() if key[0] == "ideal"]
    fig, axes = plt.subplots(1, len(speeds), figsize=(4.5 * len(speeds), 4), squeeze=False, sharey=True)
    floor_of = []
    for ax, speed in zip(axes[0], speeds, strict=True):
        curves = [
            (key, hists) for key, hists in pooled.items() if key[1] == speed and key[0] != "ideal"
        ] + ideal
        for (method, method_speed), hists in curves:
            edges = np.array(hists[0]["edges"])
            same = [h for h in hists if len(h["edges"]) == len(edges) and np.allclose(h["edges"], edges)]
            fraction = np.mean([h["fraction"] for h in same], axis=0)
            floor_of.append({"edges": edges, "fraction": fraction})
            centres = (edges[:-1] + edges[1:]) / 2
            style = (
                {"color": "black", "label": f"ideal ({method_speed:g} m/s, no blur)", "linestyle": ":"}
                if method == "ideal"
                else _style(method)
            )
            ax.plot(centres, fraction, drawstyle="steps-mid", **style)
        ax.set_title(f"{speed:g} m/s")
        ax.set_xlabel("SSIM against the orthomosaic")
        ax.grid(alpha=0.3)
        legend_if_any(ax)
    for ax in axes[0]:
        ax.set_xlim(histogram_floor(floor_of), 1.0)
    axes[0][0].set_ylabel("fraction of covered pixels (mean over fields)")
    fig.suptitle("SSIM histograms of the rebuilt orthomosaics")
    return save_figure(fig, path)


@dataclass(kw_only=True)
class FlightView:
    """What the comparison figures need of one flight."""

    label: str
    grid: object
    ssim_map: np.ndarray | None  # over the grid, at full or display resolution (drawn at display resolution)
    ssim_histogram: dict | None
    frames: list[dict] = field(default_factory=list)
    background: np.ndarray | None = None


def plot_ssim_comparison(views: Sequence[FlightView], path: Path, *, title: str = "") -> Path:
    """The paper's figure 9: SSIM maps of each method side by side and their histograms overlaid."""
    plt = pyplot()
    views = [v for v in views if v.ssim_map is not None]
    fig, axes = plt.subplots(1, len(views) + 1, figsize=(4.5 * (len(views) + 1), 5.5), squeeze=False)
    image = None
    for ax, view in zip(axes[0], views, strict=False):
        image = plot_ssim_map(ax, view.ssim_map, view.grid, view.label)
    if image is not None:
        fig.colorbar(image, ax=list(axes[0][: len(views)]), shrink=0.7, label="SSIM")
    hist_ax = axes[0][-1]
    for view in views:
        edges = np.array(view.ssim_histogram["edges"])
        centres = (edges[:-1] + edges[1:]) / 2
        hist_ax.plot(centres, view.ssim_histogram["fraction"], label=view.label, drawstyle="steps-mid")
    hist_ax.set_xlim(histogram_floor([v.ssim_histogram for v in views]), 1.0)
    hist_ax.set_xlabel("SSIM")
    hist_ax.set_ylabel("fraction of covered pixels")
    legend_if_any(hist_ax)
    fig.suptitle(title)
    return save_figure(fig, path)


def plot_paths(views: Sequence[FlightView], path: Path, *, title: str = "") -> Path:
    """Each flight's path over the field coloured by commanded speed, on one shared colour scale."""
    plt = pyplot()
    speeds = [
        f.get("speed_cmd") for v in views for f in v.frames if isinstance(f.get("speed_cmd"), int | float)
    ]
    vmin, vmax = (min(speeds), max(speeds)) if speeds else (None, None)
    if vmin is not None and vmax - vmin < 0.2:  # constant speed: a scale around it, one colour
        vmin, vmax = vmin - 0.5, vmax + 0.5
    fig, axes = plt.subplots(1, len(views), figsize=(5 * len(views), 6.5), squeeze=False)
    sc = None
    for ax, view in zip(axes[0], views, strict=True):
        sc = plot_path(ax, view.frames, view.grid, view.background, view.label, vmin=vmin, vmax=vmax)
    if sc is not None:
        fig.colorbar(sc, ax=list(axes[0]), shrink=0.7, label="commanded speed (m/s)")
    fig.suptitle(title)
    return save_figure(fig, path)
