"""A training run's checkpoint files: the initial weights of a fine-tune, saving a checkpoint atomically
with the run's config, and exporting one as NAME.onnx + NAME.json + NAME.pt.
"""

from __future__ import annotations

from dataclasses import asdict
from pathlib import Path

from ground_tools.training.config import TrainConfig
from ground_tools.training.export import base_metadata, export_model_files
from ground_tools.training.model import build_model
from mission.errors import UserError
from mission.files import atomic_path

CHECKPOINT_LAST = "last.pt"
CHECKPOINT_BEST = "best.pt"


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


def save_atomic(obj, path: Path) -> None:
    import torch

    with atomic_path(path) as staged:
        torch.save(obj, staged)


def config_record(config: TrainConfig) -> dict:
    record = asdict(config)
    record["data"] = [str(p) for p in config.data]
    record["val_data"] = [str(p) for p in config.val_data]
    record["out"] = str(config.out)
    record["synthetic"] = list(config.synthetic)
    record["val_synthetic"] = list(config.val_synthetic)
    record["init_from"] = None if config.init_from is None else str(config.init_from)
    record["teacher"] = None if config.teacher is None else str(config.teacher)
    return record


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
        # distillation: the teacher it learned from, its temperature and weight (None: the labels alone)
        "teacher": config.get("teacher"),
        "distill_temperature": config.get("distill_temperature") if config.get("teacher") else None,
        "distill_weight": config.get("distill_weight") if config.get("teacher") else None,
        "data": config.get("data"),
        "synthetic": config.get("synthetic"),
        "exclude_fields": config.get("exclude_fields"),
        "validation_iou": {k[4:]: v for k, v in metrics.items() if k.startswith("iou_")},
    }
    paths = export_model_files(model, Path(out_onnx), metadata)
    return {"metadata": metadata, "paths": {k: str(v) for k, v in paths.items()}}
