"""Distillation: a student trained on a teacher's tempered probabilities beside the true labels (Hinton et
al., "Distilling the Knowledge in a Neural Network", 2015). The teacher is a shipped model (its NAME.pt
weights and NAME.json, which names its architecture), run frozen on the same augmented crops the student
sees, so its targets follow every blur and rotation; nothing is precomputed, and the synthetic fields give
it unlimited frames.

    loss = (1 - w) * CE(student, labels) + w * T^2 * KL(softmax(teacher / T) || softmax(student / T))

T^2 keeps the soft term's gradients on the scale of the hard one's as T grows.
"""

from __future__ import annotations

import json
from pathlib import Path

from mission.errors import UserError


def load_teacher(model_path: Path, device: str = "cpu"):
    """The teacher as a frozen torch module in eval mode, from NAME.pt (or NAME.onnx, whose NAME.pt and
    NAME.json sit beside it)."""
    import torch

    from ground_tools.training.model import build_model

    path = Path(model_path)
    weights, metadata = path.with_suffix(".pt"), path.with_suffix(".json")
    if not weights.is_file() or not metadata.is_file():
        raise UserError(
            f"--teacher {path}: a teacher needs its weights and its description beside it ({weights.name} and "
            f"{metadata.name}, as `overfomo train` exports them)"
        )
    try:
        architecture = json.loads(metadata.read_text())["architecture"]
    except (ValueError, KeyError):
        raise UserError(f"--teacher {path}: {metadata.name} names no architecture") from None
    teacher = build_model(architecture)
    try:
        state = torch.load(weights, map_location="cpu", weights_only=False)
        teacher.load_state_dict(state["model"] if isinstance(state, dict) and "model" in state else state)
    except Exception as exc:  # noqa: BLE001 - weights that do not fit their own description
        raise UserError(f"--teacher {path}: its weights do not load into a {architecture} ({exc})") from None
    teacher = teacher.to(device).to(memory_format=torch.channels_last).eval()
    for parameter in teacher.parameters():
        parameter.requires_grad_(False)
    return teacher


def distillation_loss(hard_loss, *, temperature: float, weight: float):
    """The loss of (student logits, targets, teacher logits): `hard_loss` on the labels, blended with the
    tempered KL divergence to the teacher."""
    import torch

    def loss_of(logits, targets, teacher_logits):
        soft = (
            torch.nn.functional.kl_div(
                torch.nn.functional.log_softmax(logits / temperature, dim=1),
                torch.nn.functional.log_softmax(teacher_logits / temperature, dim=1),
                log_target=True,
                reduction="none",
            )
            .sum(1)
            .mean()
        )
        return (1.0 - weight) * hard_loss(logits, targets) + weight * temperature**2 * soft

    return loss_of
