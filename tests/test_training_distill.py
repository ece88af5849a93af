"""Distillation (`overfomo train --teacher MODEL`): the loss blends the labels' cross-entropy with the
tempered KL divergence to a frozen teacher, and a run trains a student from the shipped model."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from cli_fixtures import run_cli

torch = pytest.importorskip("torch")

from ground_tools.training.distill import distillation_loss, load_teacher  # noqa: E402

REPO = Path(__file__).resolve().parents[1]
SHIPPED = REPO / "companion" / "models" / "default.pt"


def hard(logits, targets):
    return torch.nn.functional.cross_entropy(logits, targets)


def test_the_loss_is_the_labels_alone_at_weight_0_and_the_teacher_alone_at_weight_1():
    torch.manual_seed(0)
    logits, teacher = torch.randn(2, 3, 4, 4), torch.randn(2, 3, 4, 4)
    labels = torch.randint(0, 3, (2, 4, 4))
    only_labels = distillation_loss(hard, temperature=2.0, weight=0.0)
    assert only_labels(logits, labels, teacher).item() == pytest.approx(hard(logits, labels).item())
    only_teacher = distillation_loss(hard, temperature=2.0, weight=1.0)
    assert only_teacher(teacher, labels, teacher).item() == pytest.approx(0.0, abs=1e-6)  # it agrees
    assert only_teacher(logits, labels, teacher).item() > 0.01
    # the soft term is scaled by T^2: its gradient keeps its size as T grows
    student = logits.clone().requires_grad_(True)
    distillation_loss(hard, temperature=4.0, weight=1.0)(student, labels, teacher).backward()
    assert student.grad.abs().sum() > 0


def test_a_teacher_without_its_description_is_a_one_line_error(tmp_path):
    from mission.errors import UserError

    (tmp_path / "model.pt").write_bytes(SHIPPED.read_bytes())
    with pytest.raises(UserError, match="needs its weights and its description beside it"):
        load_teacher(tmp_path / "model.pt")
    (tmp_path / "model.json").write_text(json.dumps({"architecture": "unet-tiny"}))
    with pytest.raises(UserError, match="do not load into a unet-tiny"):
        load_teacher(tmp_path / "model.pt")
    done = run_cli("train", "--synthetic", "1000", "--distill-weight", "0.5", "--out", str(tmp_path / "run"))
    assert done.returncode == 2 and "need a --teacher" in done.stderr.strip().splitlines()[-1], done.stderr


def test_a_student_trains_from_the_shipped_model(tmp_path):
    out = tmp_path / "student"
    done = run_cli(
        "train",
        "--synthetic",
        "1000",
        "--synthetic-size",
        "10x10",
        "--val-synthetic",
        "1900",
        "--architecture",
        "unet-tiny",
        "--teacher",
        str(SHIPPED),
        "--epochs",
        "1",
        "--steps-per-epoch",
        "2",
        "--batch-size",
        "2",
        "--crop",
        "64",
        "--threads",
        "1",
        "--out",
        str(out),
        "--no-progress",
        timeout=600,
    )
    assert done.returncode == 0, done.stderr[-2000:]
    assert "distilling from" in done.stderr
    metadata = json.loads((out / "model.json").read_text())
    assert metadata["architecture"] == "unet-tiny"
    assert metadata["training"]["teacher"] == str(SHIPPED) and metadata["training"]["distill_weight"] == 0.7
