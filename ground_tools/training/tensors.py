"""Batches as torch tensors on the training device: the model's normalised input, the targets, the device."""

from __future__ import annotations

import numpy as np

from ground_tools.training.export import base_metadata
from ground_tools.training.model import DEFAULT_ARCHITECTURE
from mission.errors import UserError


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
