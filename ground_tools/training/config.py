"""What a training run is asked to do (`TrainConfig`), checked when it is made: bad values are UserErrors."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

from ground_tools.training.augment import AugmentConfig
from ground_tools.training.data import ORTHOMOSAIC_GSD_M
from ground_tools.training.model import DEFAULT_ARCHITECTURE
from mission.errors import UserError

DEVICES = ("auto", "cpu", "cuda")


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
    # Distillation (ground_tools.training.distill): a shipped model as the teacher, its targets softened by
    # `distill_temperature` and weighed `distill_weight` against the true labels' (1 - weight).
    teacher: Path | None = None
    distill_temperature: float = 2.0
    distill_weight: float = 0.7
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
        if not (math.isfinite(self.distill_temperature) and self.distill_temperature > 0):
            raise UserError(f"--distill-temperature must be positive, got {self.distill_temperature}")
        if not 0 <= self.distill_weight <= 1:
            raise UserError(f"--distill-weight must be in [0, 1], got {self.distill_weight}")
        if self.teacher is None and (self.distill_temperature != 2.0 or self.distill_weight != 0.7):
            raise UserError("--distill-temperature and --distill-weight need a --teacher")
        if self.precision not in ("bf16", "fp32"):
            raise UserError(f"unknown --precision {self.precision!r}; choose bf16 or fp32")
