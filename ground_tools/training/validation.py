"""Validation of the model during training: the confusion matrix and IoU per class over fixed tiles."""

from __future__ import annotations

import numpy as np

from ground_tools.training.model import CLASS_NAMES, NUM_CLASSES
from ground_tools.training.tensors import to_input_tensor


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
