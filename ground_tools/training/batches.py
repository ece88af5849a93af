"""Where the training crops come from and which pixels validate: the rasters split into training
regions and fixed validation tiles (validation never sees training pixels), and the run's batches, each
drawn from its own random stream so that worker processes, a resumed run and this process draw the same
crops.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ground_tools.training.augment import AugmentConfig, sample_crop
from ground_tools.training.data import LabelledRaster
from ground_tools.training.model import NUM_CLASSES
from mission.errors import UserError
from mission.resample import fraction_bytes, label_fractions


@dataclass(frozen=True, kw_only=True)
class TrainRegion:
    """Where training crops come from: views of a raster's training rows (crops reflect at their edges, so
    they never reach the held-out rows) and the weed pixels to centre some crops on."""

    field: str
    image: np.ndarray
    labels: np.ndarray
    focus_points: np.ndarray  # weed pixels (row, col), subsampled
    soft_targets: np.ndarray | None = None  # H x W x 3 uint8 class fractions (x 255) when training on them

    @property
    def weight(self) -> float:
        return float(self.labels.size)


def make_region(
    raster: LabelledRaster, row_range: tuple[int, int], *, max_points: int = 20000, soft: bool = False
) -> TrainRegion:
    rows = slice(*row_range)
    image, labels = raster.image[rows], raster.labels[rows]
    points = np.argwhere(labels == 2)
    if len(points) > max_points:
        points = points[np.linspace(0, len(points) - 1, max_points).astype(int)]
    soft_targets = None
    if soft:  # a raster that was not reduced has whole pixels: its fractions are its labels, one-hot
        fractions = raster.fractions
        if fractions is None:
            fractions = fraction_bytes(label_fractions(raster.labels, 1.0, NUM_CLASSES))
        soft_targets = fractions[rows]
    return TrainRegion(
        field=raster.field, image=image, labels=labels, focus_points=points, soft_targets=soft_targets
    )


@dataclass(frozen=True, kw_only=True)
class Split:
    train: list[TrainRegion]
    val: list[tuple[np.ndarray, np.ndarray]]  # fixed (image, labels) tiles


def grid_tiles(image: np.ndarray, labels: np.ndarray, tile_px: int) -> list[tuple[np.ndarray, np.ndarray]]:
    """Non-overlapping tile_px squares covering the raster (the last row/column of tiles may overlap)."""
    height, width = labels.shape
    if height < tile_px or width < tile_px:
        return []
    ys = sorted({*range(0, height - tile_px + 1, tile_px), height - tile_px})
    xs = sorted({*range(0, width - tile_px + 1, tile_px), width - tile_px})
    return [
        (image[y : y + tile_px, x : x + tile_px], labels[y : y + tile_px, x : x + tile_px])
        for y in ys
        for x in xs
    ]


def split_rasters(
    rasters: list[LabelledRaster],
    *,
    val_rasters: list[LabelledRaster] | None,
    val_fraction: float,
    tile_px: int,
    max_val_tiles: int,
    augment: AugmentConfig,
    soft: bool = False,
) -> Split:
    train: list[TrainRegion] = []
    val: list[tuple[np.ndarray, np.ndarray]] = []
    if val_rasters:
        train = [make_region(r, (0, r.labels.shape[0]), soft=soft) for r in rasters]
        for r in val_rasters:
            val.extend(grid_tiles(r.image, r.labels, tile_px))
    else:
        every = max(2, round(1.0 / val_fraction))
        for index, r in enumerate(rasters):
            height = r.labels.shape[0]
            strip = max(tile_px, int(round(height * val_fraction)))
            if height >= strip + tile_px:  # a field raster: hold out its last rows
                split_row = height - strip
                train.append(make_region(r, (0, split_row), soft=soft))
                val.extend(grid_tiles(r.image[split_row:], r.labels[split_row:], tile_px))
            elif index % every == every - 1:  # small tiles: hold out every k-th
                val.extend(grid_tiles(r.image, r.labels, tile_px))
            else:
                train.append(make_region(r, (0, height), soft=soft))
    if not train:
        raise UserError("no training data left after holding out the validation part; add more data")
    if not val:
        raise UserError(
            f"no validation tile of {tile_px} px could be cut from the data; pass --val-data or use larger rasters"
        )
    if len(val) > max_val_tiles:  # spread the kept tiles evenly over all fields
        keep = np.linspace(0, len(val) - 1, max_val_tiles).round().astype(int)
        val = [val[i] for i in keep]
    return Split(train=train, val=val)


def sample_batch(
    regions: list[TrainRegion], rng: np.random.Generator, batch_size: int, augment: AugmentConfig
) -> tuple[np.ndarray, np.ndarray]:
    weights = np.array([r.weight for r in regions])
    picks = rng.choice(len(regions), size=batch_size, p=weights / weights.sum())
    images, labels = [], []
    for pick in picks:
        region = regions[pick]
        targets = region.labels if region.soft_targets is None else region.soft_targets
        image, label = sample_crop(region.image, targets, rng, augment, focus_points=region.focus_points)
        images.append(image)
        labels.append(label)
    return np.stack(images), np.stack(labels)


@dataclass(frozen=True)
class RunBatches:
    """The training batches of a run, indexed by the run's step: step k (epoch k // steps_per_epoch) is drawn
    from its own random stream (seed, epoch, step within the epoch), so that worker processes, a resumed run
    and a run in this process all draw the same crops. A map-style dataset for torch's DataLoader (which cuts
    them in `workers` processes)."""

    regions: list[TrainRegion]
    seed: int
    steps_per_epoch: int
    batch_size: int
    augment: AugmentConfig

    def __getitem__(self, run_step: int) -> tuple[np.ndarray, np.ndarray]:
        if run_step < 0:
            raise IndexError(run_step)
        epoch, step = divmod(run_step, self.steps_per_epoch)
        rng = np.random.default_rng([self.seed, epoch, step])
        return sample_batch(self.regions, rng, self.batch_size, self.augment)


BATCH_TIMEOUT_S = 300.0  # a worker's batch takes well under a second; this only bounds a hung worker


def _as_is(batch):
    return batch


def batch_stream(batches: RunBatches, steps: range, workers: int):
    """The batches of these run steps in order: cut here (workers 0) or by `workers` processes ahead of the
    training (started once for the run, not once an epoch)."""
    if workers == 0:
        return (batches[step] for step in steps)
    from torch.utils.data import DataLoader

    return iter(
        DataLoader(
            batches,
            batch_size=None,
            sampler=steps,
            num_workers=workers,
            collate_fn=_as_is,
            prefetch_factor=4,
            # The workers are forked: torch gives each one thread; OpenCV's thread pool must be left alone
            # there (cv2.setNumThreads in a forked child hangs once the parent has used the pool).
            timeout=BATCH_TIMEOUT_S,
        )
    )
