"""Figures (matplotlib, Agg): the drawing pieces every figure shares, and the figures of one scored flight.

Every figure is written to a temporary name and renamed, so a figure on disk is complete.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from mission.files import atomic_path

LABEL_COLOURS = np.array([[60, 45, 30], [40, 200, 60], [230, 40, 40]], np.uint8)  # background, crop, weed
UNCOVERED_GREY = np.array([200, 200, 200], np.uint8)
SSIM_MAP_MIN = 0.5  # the colour scale's red end: blur moves SSIM within about [0.5, 1]
DISPLAY_PX = 1100  # longest side of a map figure, so figures stay small whatever the field


def pyplot():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def save_figure(fig, path: Path) -> Path:
    plt = pyplot()
    try:
        with atomic_path(path) as staged:
            fig.savefig(staged, dpi=110, bbox_inches="tight")
    finally:
        plt.close(fig)
    return path


def legend_if_any(ax) -> None:
    if ax.get_legend_handles_labels()[0]:
        ax.legend(fontsize=8)


def display_step(shape: Sequence[int]) -> int:
    return max(1, math.ceil(max(shape[:2]) / DISPLAY_PX))


def map_extent(grid) -> list[float]:
    """imshow extent in metres relative to the grid's south-west corner."""
    return [0.0, grid.width * grid.gsd_m, 0.0, grid.height * grid.gsd_m]


def mosaic_preview(rgb: np.ndarray, covered: np.ndarray) -> np.ndarray:
    step = display_step(rgb.shape)
    small = rgb[::step, ::step].copy()
    small[~covered[::step, ::step]] = UNCOVERED_GREY
    return small


def labels_preview(labels: np.ndarray, region: np.ndarray | None = None) -> np.ndarray:
    step = display_step(labels.shape)
    small = LABEL_COLOURS[np.clip(labels[::step, ::step], 0, 2)]
    if region is not None:
        small[~region[::step, ::step]] = UNCOVERED_GREY
    return small


def display_background(result) -> np.ndarray:
    """The background of a scored flight's path figure (ground_tools.scoring.mosaic_score.ScoreResult): the field's
    orthomosaic on the scoring grid (the mosaic where the field has none), grey outside the field."""
    background = result.reference_rgb if result.reference_rgb is not None else result.mosaic_rgb
    step = display_step(background.shape)
    small = background[::step, ::step].copy()
    small[~result.region[::step, ::step]] = UNCOVERED_GREY
    return small


def histogram_floor(histograms: Sequence[dict]) -> float:
    """Where the SSIM histograms' x axis starts: below the lowest 0.5 % of any of them, at most 0.5."""
    floor = 0.5
    for hist in histograms:
        cumulative = np.cumsum(hist["fraction"])
        index = int(np.searchsorted(cumulative, 0.005))
        floor = min(floor, float(hist["edges"][min(index, len(hist["edges"]) - 1)]) - 0.05)
    return max(-1.0, floor)


def plot_ssim_map(ax, ssim: np.ndarray, grid, title: str):
    step = display_step(ssim.shape)
    image = ax.imshow(
        np.ma.masked_invalid(ssim[::step, ::step]),
        cmap="RdYlBu",
        vmin=SSIM_MAP_MIN,
        vmax=1.0,
        extent=map_extent(grid),
        interpolation="nearest",
    )
    ax.set_title(title)
    ax.set_xlabel("east (m)")
    ax.set_ylabel("north (m)")
    return image


def path_points(frames: list[dict], crs) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(east, north, commanded speed) of the frames with a geotag, in `crs`."""
    from mission.geodesy import WGS84, transformer

    rows = [
        (f["lon"], f["lat"], f.get("speed_cmd") if f.get("speed_cmd") is not None else f.get("speed"))
        for f in frames
        if isinstance(f.get("lat"), int | float) and isinstance(f.get("lon"), int | float)
    ]
    if not rows:
        return np.empty(0), np.empty(0), np.empty(0)
    lon, lat, speed = (np.array(c, dtype=float) for c in zip(*rows, strict=True))
    east, north = transformer(WGS84, crs).transform(lon, lat)
    return np.asarray(east), np.asarray(north), speed


def plot_path(
    ax, frames: list[dict], grid, background: np.ndarray | None, title: str, *, vmin=None, vmax=None
):
    """The flown path over the field, coloured by commanded speed."""
    if background is not None:
        ax.imshow(background, extent=map_extent(grid), interpolation="nearest")
    east, north, speed = path_points(frames, grid.crs)
    west, south = grid.bounds[0], grid.bounds[1]
    x, y = east - west, north - south
    ax.plot(x, y, color="white", linewidth=0.6, alpha=0.6)
    sc = ax.scatter(x, y, c=speed, cmap="viridis", s=9, vmin=vmin, vmax=vmax)
    ax.set_title(title)
    ax.set_xlabel("east (m)")
    ax.set_ylabel("north (m)")
    ax.set_aspect("equal")
    return sc


def save_flight_figures(
    result, frames: list[dict] | None, out_dir: Path, *, title: str = ""
) -> dict[str, Path]:
    """The figures of one scored flight (ground_tools.scoring.mosaic_score.ScoreResult); returns {name: path}."""
    plt = pyplot()
    out: dict[str, Path] = {}
    grid = result.grid
    panels = [("mosaic", mosaic_preview(result.mosaic_rgb, result.covered))]
    if result.predicted is not None:
        panels.append(("segmentation", labels_preview(result.predicted, result.covered)))
    if result.truth is not None:
        panels.append(("ground truth", labels_preview(result.truth, result.region)))
    fig, axes = plt.subplots(1, len(panels), figsize=(4.2 * len(panels), 5.2), squeeze=False)
    for ax, (name, image) in zip(axes[0], panels, strict=True):
        ax.imshow(image, extent=map_extent(grid), interpolation="nearest")
        ax.set_title(name)
        ax.set_xlabel("east (m)")
    fig.suptitle(title)
    out["maps"] = save_figure(fig, out_dir / "maps.png")
    if result.ssim_map is not None:
        fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(10, 5), gridspec_kw={"width_ratios": [1.3, 1]})
        image = plot_ssim_map(ax1, result.ssim_map, grid, "SSIM map (blue: similar, red: not)")
        fig.colorbar(image, ax=ax1, shrink=0.8)
        hist = result.summary["ssim_histogram"]
        edges = np.array(hist["edges"])
        ax2.bar(edges[:-1], hist["fraction"], width=np.diff(edges), align="edge", color="tab:blue")
        ax2.set_xlim(histogram_floor([hist]), 1.0)
        ax2.set_xlabel("SSIM")
        ax2.set_ylabel("fraction of covered pixels")
        ax2.set_title(f"mean SSIM {result.summary['ssim_mean']:.3f}")
        fig.suptitle(title)
        out["ssim"] = save_figure(fig, out_dir / "ssim.png")
    if frames:
        fig, ax = plt.subplots(figsize=(6, 7))
        sc = plot_path(ax, frames, grid, display_background(result), title or "path")
        fig.colorbar(sc, ax=ax, shrink=0.7, label="commanded speed (m/s)")
        out["path"] = save_figure(fig, out_dir / "path.png")
    return out
