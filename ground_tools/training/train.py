"""The training loop: random augmented crops from labelled rasters, Adam, validation IoU per class each
epoch, a checkpoint every epoch, and resume after an interruption. It runs on the CPU or a CUDA GPU
(`device`); there, worker processes cut the crops (`workers`) so that the GPU does not wait for them.

Validation never sees training pixels: with `val_data` it is those fields; otherwise the last
`val_fraction` of each large raster's rows (a strip the training crops never reach), or every k-th tile of a
tiled dataset.

The parts: config (TrainConfig), batches (the split and the crops), tensors (batches on the device),
validation (IoU per class), checkpoints (resume, fine-tune, export).
"""

from __future__ import annotations

import json
import logging
import math
import time
from pathlib import Path

import numpy as np

from ground_tools.training.batches import RunBatches, batch_stream, split_rasters
from ground_tools.training.checkpoints import (
    CHECKPOINT_BEST,
    CHECKPOINT_LAST,
    config_record,
    export_checkpoint,
    load_initial_weights,
    save_atomic,
)
from ground_tools.training.config import TrainConfig
from ground_tools.training.data import LabelledRaster, load_sources, synthetic_camera_rasters
from ground_tools.training.model import build_model
from ground_tools.training.tensors import to_input_tensor, to_target_tensor, training_device
from ground_tools.training.validation import evaluate
from mission.errors import UserError
from mission.progress import ProgressCallback, no_progress

logger = logging.getLogger(__name__)

HISTORY_FILE = "history.jsonl"


def learning_rate_at(config: TrainConfig, step: int, total_steps: int) -> float:
    if config.lr_schedule == "constant":
        return config.learning_rate
    floor = 0.05 * config.learning_rate
    return floor + 0.5 * (config.learning_rate - floor) * (
        1.0 + math.cos(math.pi * min(1.0, step / total_steps))
    )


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
    teacher = None
    if config.teacher is not None:
        from ground_tools.training.distill import distillation_loss, load_teacher

        teacher = load_teacher(config.teacher, device)
        distilled = distillation_loss(
            loss_of, temperature=config.distill_temperature, weight=config.distill_weight
        )
        logger.info(
            "distilling from %s (T %g, weight %g on its targets)",
            config.teacher,
            config.distill_temperature,
            config.distill_weight,
        )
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
                if teacher is not None:
                    with torch.no_grad():
                        teacher_logits = teacher(x).float()
            logits = logits.float()
            loss = loss_of(logits, y) if teacher is None else distilled(logits, y, teacher_logits)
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
            "config": config_record(config),
        }
        save_atomic(checkpoint, last_path)
        if is_best:
            save_atomic(
                {
                    "architecture": config.architecture,
                    "model": kept.state_dict(),
                    "epoch": epoch,
                    "metrics": metrics,
                    "config": config_record(config),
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
