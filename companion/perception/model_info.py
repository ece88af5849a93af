"""What NAME.json says about an exported model (NAME.onnx + NAME.json, optionally NAME.pt and NAME.int8.xml),
and where the shipped default model lives."""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from pathlib import Path

from companion.perception.architectures import NUM_CLASSES
from mission.errors import UserError

MODELS_DIR = Path(__file__).resolve().parents[1] / "models"
DEFAULT_MODEL = MODELS_DIR / "default.onnx"


@dataclass(frozen=True, kw_only=True)
class ModelInfo:
    """What NAME.json says about a model: how to feed it and what its outputs mean."""

    architecture: str
    classes: tuple[str, ...]
    scale: float
    mean: tuple[float, float, float]
    std: tuple[float, float, float]
    size_multiple: int
    temperature: float
    metrics_scale: float  # input resolution factor for the onboard cr/cl (1.0: full resolution)
    raw: dict

    @property
    def pixel_mean(self) -> tuple[float, float, float]:
        """The mean in 0..255 pixel units: input = (pixel - pixel_mean) / pixel_std."""
        return tuple(m / self.scale for m in self.mean)

    @property
    def pixel_std(self) -> tuple[float, float, float]:
        return tuple(s / self.scale for s in self.std)

    @classmethod
    def from_json(cls, data: dict, *, source: Path) -> ModelInfo:
        try:
            inputs = data["input"]
            info = cls(
                architecture=str(data["architecture"]),
                classes=tuple(data["classes"]),
                scale=float(inputs["scale"]),
                mean=tuple(float(v) for v in inputs["mean"]),
                std=tuple(float(v) for v in inputs["std"]),
                size_multiple=int(inputs.get("size_multiple", 32)),
                temperature=float(data.get("temperature", 1.0)),
                metrics_scale=float(data.get("onboard", {}).get("metrics_scale", 1.0)),
                raw=data,
            )
        except (KeyError, TypeError, ValueError) as exc:
            raise UserError(
                f"model metadata {source} is incomplete or malformed ({type(exc).__name__}: {exc}); "
                "re-export the model with `overfomo train --export CKPT --out NAME.onnx`"
            ) from None
        if len(info.classes) != NUM_CLASSES or len(info.mean) != 3 or len(info.std) != 3:
            raise UserError(f"model metadata {source} must describe 3 classes and 3 input channels")
        if not (math.isfinite(info.temperature) and info.temperature > 0):
            raise UserError(f"model metadata {source} has an unusable temperature {info.temperature!r}")
        if not 0 < info.metrics_scale <= 1:
            raise UserError(f"model metadata {source}: onboard.metrics_scale must be in (0, 1]")
        if not (math.isfinite(info.scale) and info.scale > 0 and all(s > 0 for s in info.std)):
            raise UserError(f"model metadata {source}: input.scale and input.std must be positive")
        return info


def read_model_info(model_path: Path) -> ModelInfo:
    meta_path = Path(model_path).with_suffix(".json")
    if not meta_path.is_file():
        raise UserError(
            f"model metadata {meta_path} is missing: every model needs its NAME.json beside NAME.onnx "
            "(written by `overfomo train`)"
        )
    try:
        data = json.loads(meta_path.read_text())
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise UserError(
            f"model metadata {meta_path} is not valid JSON ({exc}); re-export the model"
        ) from None
    if not isinstance(data, dict):
        raise UserError(f"model metadata {meta_path} must be a JSON object; re-export the model")
    return ModelInfo.from_json(data, source=meta_path)
