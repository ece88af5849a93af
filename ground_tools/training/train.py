"""The training loop: random augmented crops from labelled rasters, Adam, validation IoU per class each
epoch, a checkpoint every epoch, and resume after an interruption. It runs on the CPU or a CUDA GPU
(`device`); there, worker processes cut the crops (`workers`) so that the GPU does not wait for them.

Validation never sees training pixels: with `val_data` it is those fields; otherwise the last
`val_fraction` of each large raster's rows (a strip the training crops never reach), or every k-th tile of a
tiled dataset.
"""

from __future__ import annotations

import json
import logging
import math
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np

from ground_tools.training.augment import AugmentConfig, sample_crop
from ground_tools.training.data import (
    ORTHOMOSAIC_GSD_M,
    LabelledRaster,
    load_sources,
    synthetic_camera_rasters,
)
from ground_tools.training.export import base_metadata, export_model_files
from ground_tools.training.model import CLASS_NAMES, DEFAULT_ARCHITECTURE, NUM_CLASSES, build_model
from mission.errors import UserError
from mission.files import atomic_path
from mission.progress import ProgressCallback, no_progress
from mission.resample import fraction_bytes, label_fractions

logger = logging.getLogger(__name__)

DEVICES = ("auto", "cpu", "cuda")
CHECKPOINT_LAST = "last.pt"
CHECKPOINT_BEST = "best.pt"
HISTORY_FILE = "history.jsonl"


@dataclass(frozen=True, kw_only=True)
class TrainConfig:
    data: tuple[Path, ...] = ()
    out: Path
    # Synthetic fields drawn in memory (seeds >= 1000) at synthetic_gsd_m and seen at the camera's GSD, as
    # flights see them: beside `data` or instead of it. val_synthetic: the same for validation.
    synthetic: tuple[int, ...] = ()
    val_synthetic: tuple[int, ...] = ()
    synthetic_size_m: tuple[float, float] = (30.0, 40.0)
    synthetic_gsd_m: float = ORTHOMOSAIC_GSD_M
    architecture: str = DEFAULT_ARCHITECTURE
    epochs: int = 20
    steps_per_epoch: int = 100
    batch_size: int = 16
    learning_rate: float = 1e-3
    lr_schedule: str = "constant"  # "constant" (the paper) or "cosine" (decays to 5 % over all epochs)
    # "ce" (cross-entropy) or "ce+dice"; Dice over-weights the rare weed class (crop gets called weed).
    loss: str = "ce"
    # Cross-entropy weight per class (background, crop, weed); None: unweighted. A weed weight > 1 counters
    # the under-calling of the rare weed class that unweighted fine-tunes showed (docs/model.md, A/B runs).
    class_weights: tuple[float, float, float] | None = None
    # Soft targets: each camera pixel's class area fractions (what it shows: 40 % weed, 60 % soil) rather than
    # its majority class, warped with the crop linearly rather than by nearest neighbour. Validation and
    # every score stay on the majority labels.
    soft_labels: bool = False
    # Exponential moving average of the weights (and BatchNorm statistics), decay per step; None: off. With
    # it, validation scores both and best.pt / the export hold the average: against the +-0.05 swings of
    # weed IoU between epochs of small-batch CPU runs (docs/model.md).
    ema_decay: float | None = None
    seed: int = 0
    exclude_fields: tuple[str, ...] = ()
    val_data: tuple[Path, ...] = ()
    val_fraction: float = 0.15
    val_tiles: int = 48
    augment: AugmentConfig = field(default_factory=AugmentConfig)
    precision: str = "bf16"  # "bf16" autocast (AMX on recent Xeons, 3x faster here) or "fp32"
    threads: int = 2
    device: str = "auto"  # "auto" (CUDA where torch sees a GPU, else the CPU), "cpu" or "cuda"
    # Processes that cut the crops (0: this process) and draw the synthetic fields; a GPU needs several.
    workers: int = 0
    # Stop after the last epoch that ends within this many minutes (continue with --resume).
    max_minutes: float | None = None
    resume: bool = False
    init_from: Path | None = None  # start from these weights (a state dict or a run checkpoint): fine-tuning
    stop_after_epoch: int | None = None  # end this invocation after that epoch (resume later)
    export_name: str = "model.onnx"
    command: str = ""  # the command line, recorded in the exported metadata

    def __post_init__(self) -> None:
        if not self.data and not self.synthetic:
            raise UserError("no training data: pass --data DIR (repeatable) and/or --synthetic SEEDS")
        if self.exclude_fields and not self.data:
            raise UserError("--exclude-field names fields of --data, and no --data was given")
        if self.device not in DEVICES:
            raise UserError(f"unknown --device {self.device!r}; choose {', '.join(DEVICES)}")
        if self.workers < 0:
            raise UserError(f"--workers must be 0 or more, got {self.workers}")
        if self.max_minutes is not None and not (self.max_minutes > 0 and math.isfinite(self.max_minutes)):
            raise UserError(f"--max-minutes must be a positive number, got {self.max_minutes}")
        if self.epochs < 1 or self.steps_per_epoch < 1 or self.batch_size < 1:
            raise UserError("--epochs, --steps-per-epoch and --batch-size must be at least 1")
        if self.augment.crop_px % 32:
            raise UserError(f"--crop {self.augment.crop_px} is not divisible by 32; use e.g. 256")
        if not 0 < self.val_fraction < 0.5:
            raise UserError(f"--val-fraction must be in (0, 0.5), got {self.val_fraction}")
        if self.lr_schedule not in ("constant", "cosine"):
            raise UserError(f"unknown --lr-schedule {self.lr_schedule!r}; choose constant or cosine")
        if self.loss not in ("ce", "ce+dice"):
            raise UserError(f"unknown --loss {self.loss!r}; choose ce or ce+dice")
        if self.class_weights is not None and (
            len(self.class_weights) != 3 or not all(w > 0 and math.isfinite(w) for w in self.class_weights)
        ):
            raise UserError(
                f"--class-weights needs three positive numbers (background,crop,weed), got {self.class_weights}"
            )
        if self.ema_decay is not None and not 0 < self.ema_decay < 1:
            raise UserError(f"--ema must be in (0, 1), e.g. 0.995; got {self.ema_decay}")
        if self.init_from is not None and self.resume:
            raise UserError("--init-from starts a new run and --resume continues one: pass only one of them")
        if self.precision not in ("bf16", "fp32"):
            raise UserError(f"unknown --precision {self.precision!r}; choose bf16 or fp32")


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


def to_target_tensor(targets: np.ndarray, device: str = "cpu"):
    """N x H x W uint8 class indices to int64, or N x H x W x C uint8 class fractions (x 255) to N x C x H x W
    float probabilities (normalised: the uint8 rounding leaves sums of 254-256)."""
    import torch

    y = torch.from_numpy(np.ascontiguousarray(targets)).to(device, non_blocking=True)
    if y.ndim == 3:
        return y.long()
    y = y.permute(0, 3, 1, 2).float()
    return y / y.sum(1, keepdim=True).clamp_min(1.0)


def training_device(name: str) -> str:
    """The torch device to train on: `name`, or for "auto" CUDA where torch sees a GPU, else the CPU."""
    import torch

    if name == "auto":
        return "cuda" if torch.cuda.is_available() else "cpu"
    if name == "cuda" and not torch.cuda.is_available():
        raise UserError("--device cuda: torch sees no CUDA GPU here; use --device cpu (or auto)")
    return name


def to_input_tensor(images: np.ndarray, device: str = "cpu"):
    """uint8 N x H x W x 3 RGB to the normalised float N x 3 x H x W tensor the model takes, on `device`
    (the uint8 batch travels, a quarter of the float one)."""
    import torch

    meta = base_metadata(DEFAULT_ARCHITECTURE)["input"]
    x = torch.from_numpy(np.ascontiguousarray(images)).to(device, non_blocking=True)
    x = x.permute(0, 3, 1, 2).float() * meta["scale"]
    mean = torch.tensor(meta["mean"], device=device).view(1, 3, 1, 1)
    std = torch.tensor(meta["std"], device=device).view(1, 3, 1, 1)
    return ((x - mean) / std).contiguous(memory_format=torch.channels_last)


def confusion_counts(pred: np.ndarray, truth: np.ndarray, classes: int = NUM_CLASSES) -> np.ndarray:
    """classes x classes confusion matrix (rows truth, columns prediction)."""
    index = truth.astype(np.int64).ravel() * classes + pred.astype(np.int64).ravel()
    return np.bincount(index, minlength=classes * classes).reshape(classes, classes)


def iou_from_confusion(confusion: np.ndarray) -> list[float]:
    tp = np.diag(confusion).astype(float)
    union = confusion.sum(0) + confusion.sum(1) - tp
    return [float(t / u) if u > 0 else float("nan") for t, u in zip(tp, union, strict=True)]


def evaluate(
    model,
    tiles: list[tuple[np.ndarray, np.ndarray]],
    *,
    precision: str,
    batch_size: int = 8,
    device: str = "cpu",
) -> dict:
    import torch

    model.eval()
    confusion = np.zeros((NUM_CLASSES, NUM_CLASSES), dtype=np.int64)
    with torch.no_grad(), torch.autocast(device, dtype=torch.bfloat16, enabled=precision == "bf16"):
        for start in range(0, len(tiles), batch_size):
            chunk = tiles[start : start + batch_size]
            logits = model(to_input_tensor(np.stack([t[0] for t in chunk]), device))
            pred = logits.float().argmax(1).cpu().numpy()
            confusion += confusion_counts(pred, np.stack([t[1] for t in chunk]))
    model.train()
    iou = iou_from_confusion(confusion)
    return {f"iou_{name}": value for name, value in zip(CLASS_NAMES, iou, strict=True)}


def learning_rate_at(config: TrainConfig, step: int, total_steps: int) -> float:
    if config.lr_schedule == "constant":
        return config.learning_rate
    floor = 0.05 * config.learning_rate
    return floor + 0.5 * (config.learning_rate - floor) * (
        1.0 + math.cos(math.pi * min(1.0, step / total_steps))
    )


def load_initial_weights(path: Path, model, architecture: str) -> None:
    """Load into `model` the weights in `path`: a bare state dict (companion/models/default.pt) or a run's
    best.pt / last.pt."""
    import torch

    if not path.is_file():
        raise UserError(f"--init-from: no such file {path}")
    try:
        loaded = torch.load(path, map_location="cpu", weights_only=False)
    except Exception as exc:  # noqa: BLE001 - any unreadable file is the user's to fix
        raise UserError(f"--init-from: {path} is not a torch checkpoint ({exc.__class__.__name__})") from None
    if isinstance(loaded, dict) and "model" in loaded:
        if loaded.get("architecture", architecture) != architecture:
            raise UserError(f"--init-from: {path} holds a {loaded['architecture']} model, not {architecture}")
        loaded = loaded["model"]
    if not isinstance(loaded, dict):
        raise UserError(f"--init-from: {path} holds no state dict")
    try:
        model.load_state_dict(loaded)  # strict: every key, every shape
    except RuntimeError:
        raise UserError(f"--init-from: the weights in {path} do not fit a {architecture} model") from None


def _save_atomic(obj, path: Path) -> None:
    import torch

    with atomic_path(path) as staged:
        torch.save(obj, staged)


def _config_record(config: TrainConfig) -> dict:
    record = asdict(config)
    record["data"] = [str(p) for p in config.data]
    record["val_data"] = [str(p) for p in config.val_data]
    record["out"] = str(config.out)
    record["synthetic"] = list(config.synthetic)
    record["val_synthetic"] = list(config.val_synthetic)
    record["init_from"] = None if config.init_from is None else str(config.init_from)
    return record


def _score(metrics: dict) -> float:
    return float(np.nanmean([metrics["iou_crop"], metrics["iou_weed"]]))


def training_loss(config: TrainConfig, device: str = "cpu"):
    """The loss of `config` as a function of (N x C x H x W logits, targets): cross-entropy, with the class
    weights if any, plus Dice for "ce+dice". Targets are N x H x W class indices, or N x C x H x W class
    probabilities (soft labels; Dice then scores the majority class)."""
    import segmentation_models_pytorch as smp
    import torch

    weight = None if config.class_weights is None else torch.tensor(config.class_weights, device=device)
    dice = smp.losses.DiceLoss(mode="multiclass") if config.loss == "ce+dice" else None

    def loss_of(logits, targets):
        if targets.ndim == 4:  # weighted mean over the pixels, as torch weighs hard labels
            class_weight = torch.ones(logits.shape[1], device=logits.device) if weight is None else weight
            weighted = targets * class_weight.view(1, -1, 1, 1)
            log_probs = torch.nn.functional.log_softmax(logits, dim=1)
            loss = -(weighted * log_probs).sum() / weighted.sum()
        else:
            loss = torch.nn.functional.cross_entropy(logits, targets, weight=weight)
        if dice is None:
            return loss
        return loss + dice(logits, targets.argmax(1) if targets.ndim == 4 else targets)

    return loss_of


def weight_average(model, decay: float | None):
    """The EMA of `model`'s weights and buffers (torch's AveragedModel), or None when decay is None."""
    if decay is None:
        return None
    from torch.optim.swa_utils import AveragedModel, get_ema_multi_avg_fn

    return AveragedModel(model, multi_avg_fn=get_ema_multi_avg_fn(decay), use_buffers=True)


def train(config: TrainConfig, *, progress: ProgressCallback = no_progress) -> dict:
    """Train (or resume) and export the best checkpoint; returns the final summary. `progress` counts each
    epoch's steps (task "epoch E/N"), with the running loss."""
    import torch

    device = training_device(config.device)
    torch.set_num_threads(config.threads)
    torch.manual_seed(config.seed)
    rasters = load_sources(list(config.data), exclude_fields=config.exclude_fields) if config.data else []
    rasters += _synthetic(config, config.synthetic, "training")
    val_rasters = load_sources(list(config.val_data)) if config.val_data else []
    val_rasters = (val_rasters + _synthetic(config, config.val_synthetic, "validation")) or None
    split = split_rasters(
        rasters,
        val_rasters=val_rasters,
        val_fraction=config.val_fraction,
        tile_px=config.augment.crop_px,
        max_val_tiles=config.val_tiles,
        augment=config.augment,
        soft=config.soft_labels,
    )
    fields = sorted({r.field for r in rasters})
    logger.info(
        "training on %d field(s) (%s), %d validation tiles", len(fields), ", ".join(fields), len(split.val)
    )

    model = build_model(config.architecture)
    if config.init_from is not None:  # checked before anything is written
        load_initial_weights(Path(config.init_from), model, config.architecture)
        logger.info("starting from the weights in %s", config.init_from)
    model = model.to(device).to(memory_format=torch.channels_last)
    if device == "cuda":
        torch.backends.cudnn.benchmark = True  # one crop size: let cuDNN pick its fastest kernels once
    logger.info("training on %s (%s precision), %d crop worker(s)", device, config.precision, config.workers)
    out = Path(config.out)
    out.mkdir(parents=True, exist_ok=True)
    optimizer = torch.optim.Adam(model.parameters(), lr=config.learning_rate)
    average = weight_average(model, config.ema_decay)
    start_epoch, best_score, history = 0, -1.0, []
    last_path = out / CHECKPOINT_LAST
    if config.resume:
        if not last_path.exists():
            raise UserError(f"--resume: no checkpoint {last_path}; start without --resume")
        checkpoint = torch.load(last_path, map_location="cpu", weights_only=False)
        if checkpoint["architecture"] != config.architecture:
            raise UserError(
                f"--resume: {last_path} holds a {checkpoint['architecture']} model, not {config.architecture}"
            )
        model.load_state_dict(checkpoint["model"])
        optimizer.load_state_dict(checkpoint["optimizer"])
        if average is not None:
            if checkpoint.get("ema") is None:
                raise UserError(f"--resume: {last_path} was trained without --ema; resume it without --ema")
            average.load_state_dict(checkpoint["ema"])
        start_epoch, best_score, history = (
            checkpoint["epoch"] + 1,
            checkpoint["best_score"],
            checkpoint["history"],
        )
        logger.info("resumed from %s after epoch %d", last_path, start_epoch)
    elif last_path.exists():
        raise UserError(
            f"{out} already holds a training run ({last_path}); pass --resume or choose another --out"
        )

    loss_of = training_loss(config, device)
    total_steps = config.epochs * config.steps_per_epoch
    model.train()
    last_epoch = (
        config.epochs if config.stop_after_epoch is None else min(config.epochs, config.stop_after_epoch)
    )
    run_started = time.monotonic()
    batches = RunBatches(
        regions=split.train,
        seed=config.seed,
        steps_per_epoch=config.steps_per_epoch,
        batch_size=config.batch_size,
        augment=config.augment,
    )
    stream = batch_stream(
        batches,
        range(start_epoch * config.steps_per_epoch, last_epoch * config.steps_per_epoch),
        config.workers,
    )
    for epoch in range(start_epoch, last_epoch):
        started, losses = time.monotonic(), []
        task = f"epoch {epoch + 1}/{config.epochs}"
        progress(task, 0, config.steps_per_epoch)
        for step in range(config.steps_per_epoch):
            images, labels = next(stream)
            lr = learning_rate_at(config, epoch * config.steps_per_epoch + step, total_steps)
            for group in optimizer.param_groups:
                group["lr"] = lr
            x = to_input_tensor(images, device)
            y = to_target_tensor(labels, device)
            with torch.autocast(device, dtype=torch.bfloat16, enabled=config.precision == "bf16"):
                logits = model(x)
            logits = logits.float()
            loss = loss_of(logits, y)
            optimizer.zero_grad(set_to_none=True)
            loss.backward()
            optimizer.step()
            if average is not None:
                average.update_parameters(model)
            losses.append(loss.item())
            progress(task, step + 1, config.steps_per_epoch, f"loss={np.mean(losses[-20:]):.3f}")
        metrics = evaluate(model, split.val, precision=config.precision, device=device)
        raw_metrics = None
        if average is not None:  # the average is what is kept; the raw weights' IoU is logged beside it
            raw_metrics = metrics
            metrics = evaluate(average.module, split.val, precision=config.precision, device=device)
        record = {
            "epoch": epoch + 1,
            "loss": float(np.mean(losses)),
            "lr": lr,
            "seconds": round(time.monotonic() - started, 1),
            **metrics,
        }
        if raw_metrics is not None:
            record["raw"] = raw_metrics
        history.append(record)
        score = _score(metrics)
        is_best = score > best_score
        best_score = max(best_score, score)
        kept = model if average is None else average.module
        checkpoint = {
            "architecture": config.architecture,
            "model": model.state_dict(),
            "optimizer": optimizer.state_dict(),
            "ema": None if average is None else average.state_dict(),
            "epoch": epoch,
            "best_score": best_score,
            "history": history,
            "config": _config_record(config),
        }
        _save_atomic(checkpoint, last_path)
        if is_best:
            _save_atomic(
                {
                    "architecture": config.architecture,
                    "model": kept.state_dict(),
                    "epoch": epoch,
                    "metrics": metrics,
                    "config": _config_record(config),
                },
                out / CHECKPOINT_BEST,
            )
        with open(out / HISTORY_FILE, "a") as fh:
            fh.write(json.dumps(record) + "\n")
        logger.info(
            "epoch %d/%d loss %.4f  val IoU background %.3f crop %.3f weed %.3f%s  (%.0f s)%s",
            epoch + 1,
            config.epochs,
            record["loss"],
            metrics["iou_background"],
            metrics["iou_crop"],
            metrics["iou_weed"],
            ""
            if raw_metrics is None
            else f" (EMA; raw weights crop {raw_metrics['iou_crop']:.3f} weed {raw_metrics['iou_weed']:.3f})",
            record["seconds"],
            "  best" if is_best else "",
        )
        if config.max_minutes is not None and epoch + 1 < last_epoch:
            elapsed = time.monotonic() - run_started
            if elapsed + record["seconds"] > 60 * config.max_minutes:  # the next epoch would end past it
                logger.info(
                    "stopping after epoch %d: another would end past --max-minutes %g; continue with --resume",
                    epoch + 1,
                    config.max_minutes,
                )
                break
    return export_checkpoint(out / CHECKPOINT_BEST, out / config.export_name)


def _synthetic(config: TrainConfig, seeds: tuple[int, ...], purpose: str) -> list[LabelledRaster]:
    if not seeds:
        return []
    logger.info(
        "drawing %d synthetic %s field(s) of %g x %g m at %g m/px, seen at the camera's GSD",
        len(seeds),
        purpose,
        *config.synthetic_size_m,
        config.synthetic_gsd_m,
    )
    return synthetic_camera_rasters(
        seeds, config.synthetic_size_m, gsd_m=config.synthetic_gsd_m, workers=max(1, config.workers)
    )


def export_checkpoint(checkpoint_path: Path, out_onnx: Path, *, command: str = "") -> dict:
    """Export a training checkpoint (best.pt or last.pt) as NAME.onnx + NAME.json + NAME.pt."""
    import torch

    checkpoint_path = Path(checkpoint_path)
    if not checkpoint_path.exists():
        raise UserError(f"checkpoint {checkpoint_path} does not exist")
    try:
        checkpoint = torch.load(checkpoint_path, map_location="cpu", weights_only=False)
        architecture, state = checkpoint["architecture"], checkpoint["model"]
    except (KeyError, TypeError, RuntimeError, EOFError, OSError) as exc:
        raise UserError(f"{checkpoint_path} is not an overfomo training checkpoint ({exc})") from None
    model = build_model(architecture)
    model.load_state_dict(state)
    history = checkpoint.get("history")
    metrics = checkpoint.get("metrics") or (history[-1] if history else {})
    config = checkpoint.get("config", {})
    metadata = base_metadata(architecture)
    metadata["training"] = {
        "command": config.get("command", ""),  # the training command (the last one, when it was resumed)
        "export_command": command,
        "checkpoint": checkpoint_path.name,
        "epoch": checkpoint["epoch"] + 1,
        "epochs": config.get("epochs"),
        "steps_per_epoch": config.get("steps_per_epoch"),
        "batch_size": config.get("batch_size"),
        "crop_px": config.get("augment", {}).get("crop_px"),
        "seed": config.get("seed"),
        "lr_schedule": config.get("lr_schedule"),
        "loss": config.get("loss"),
        "class_weights": config.get("class_weights"),
        "soft_labels": config.get("soft_labels"),
        "ema_decay": config.get("ema_decay"),
        "data": config.get("data"),
        "synthetic": config.get("synthetic"),
        "exclude_fields": config.get("exclude_fields"),
        "validation_iou": {k[4:]: v for k, v in metrics.items() if k.startswith("iou_")},
    }
    paths = export_model_files(model, Path(out_onnx), metadata)
    return {"metadata": metadata, "paths": {k: str(v) for k, v in paths.items()}}
