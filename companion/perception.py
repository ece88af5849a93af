"""Onboard perception: the segmentation model's per-pixel probabilities and the law's inputs cr and cl.

`frame_metrics(probs)` is DESIGN.md's definition exactly: cr = share of crop + weed pixels (argmax), cl = mean
top probability over those pixels, or over all pixels when there are none. `Segmenter` runs an exported
model (NAME.onnx + NAME.json, optionally NAME.pt and NAME.int8.xml) through onnxruntime (default: flying
needs no torch), OpenVINO (bf16, or int8 from NAME.int8.xml: the fastest on Intel CPUs), or torch; the temperature stored in NAME.json is applied inside, so callers see calibrated
probabilities. `Segmenter.metrics(rgb)` is what the companion calls every frame: it may run the model at a
reduced input resolution (NAME.json's `onboard.metrics_scale`, chosen where cr and cl agree with the full
resolution) for speed; `probabilities(rgb)` is always full resolution.
"""

from __future__ import annotations

import json
import logging
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from mission.errors import UserError

logger = logging.getLogger(__name__)
logger.addHandler(logging.NullHandler())

MODELS_DIR = Path(__file__).resolve().parent / "models"
DEFAULT_MODEL = MODELS_DIR / "default.onnx"
# openvino-int8 runs NAME.int8.xml, the int8 model `overfomo train --quantize` makes beside NAME.onnx
BACKENDS = ("onnxruntime", "openvino", "openvino-int8", "torch")
NUM_CLASSES = 3


def frame_metrics(probs: np.ndarray) -> tuple[float, float]:
    """(cr, cl) of an H x W x 3 probability map (class 0 background, 1 crop, 2 weed), DESIGN.md eq. 8-9."""
    probs = np.asarray(probs)
    if probs.ndim != 3 or probs.shape[2] != NUM_CLASSES or probs.shape[0] == 0 or probs.shape[1] == 0:
        raise UserError(f"frame_metrics needs an H x W x 3 probability map, got shape {probs.shape}")
    if not np.issubdtype(probs.dtype, np.floating):
        raise UserError(f"frame_metrics needs float probabilities, got dtype {probs.dtype}")
    classes = probs.argmax(axis=2)
    top = probs.max(axis=2)
    vegetation = classes != 0
    count = int(vegetation.sum())
    cr = count / vegetation.size
    cl = float(top[vegetation].mean(dtype=np.float64)) if count else float(top.mean(dtype=np.float64))
    return float(cr), cl


def softmax_hwc(logits_chw: np.ndarray, temperature: float) -> np.ndarray:
    """C x H x W logits to H x W x C float32 probabilities, after dividing by the temperature."""
    scaled = logits_chw.astype(np.float32) / np.float32(temperature)
    scaled -= scaled.max(axis=0, keepdims=True)
    np.exp(scaled, out=scaled)
    scaled /= scaled.sum(axis=0, keepdims=True)
    return np.ascontiguousarray(scaled.transpose(1, 2, 0))


def check_frame(rgb: np.ndarray) -> None:
    if not isinstance(rgb, np.ndarray):
        raise UserError(f"a frame must be a numpy array (H x W x 3 uint8 RGB), got {type(rgb).__name__}")
    if rgb.ndim != 3 or rgb.shape[2] != 3:
        raise UserError(
            f"a frame must be H x W x 3 (RGB), got shape {rgb.shape}; convert grey or RGBA images to RGB first"
        )
    if rgb.dtype != np.uint8:
        raise UserError(f"a frame must be uint8 RGB, got dtype {rgb.dtype}; scale it to 0..255 and cast to uint8")
    if rgb.shape[0] < 8 or rgb.shape[1] < 8:
        raise UserError(f"a frame of {rgb.shape[1]} x {rgb.shape[0]} px is too small to segment (8 x 8 at least)")


def pad_to_multiple(image: np.ndarray, multiple: int) -> tuple[np.ndarray, tuple[int, int]]:
    """Reflect-pad H and W up to multiples of `multiple` (the encoder's stride); returns the original size."""
    height, width = image.shape[:2]
    pad_h, pad_w = (-height) % multiple, (-width) % multiple
    if pad_h or pad_w:
        mode = "reflect" if pad_h < height and pad_w < width else "edge"
        image = np.pad(image, ((0, pad_h), (0, pad_w), (0, 0)), mode=mode)
    return image, (height, width)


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
        return info


def int8_model_path(model_path: Path, info: ModelInfo) -> Path:
    """NAME.int8.xml (with its .bin) beside NAME.onnx, as NAME.json's `int8.file` names it."""
    entry = info.raw.get("int8")
    if not isinstance(entry, dict) or not entry.get("file"):
        raise UserError(
            f"model {model_path} has no int8 version; make one with "
            f"`overfomo train --quantize {model_path} --data HELD-OUT-FIELDS`"
        )
    path = Path(model_path).parent / str(entry["file"])
    if not path.is_file() or not path.with_suffix(".bin").is_file():
        raise UserError(f"the int8 model {path} (and its .bin) named in {Path(model_path).with_suffix('.json')} "
                        "is missing; run `overfomo train --quantize` again")
    return path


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
        raise UserError(f"model metadata {meta_path} is not valid JSON ({exc}); re-export the model") from None
    if not isinstance(data, dict):
        raise UserError(f"model metadata {meta_path} must be a JSON object; re-export the model")
    return ModelInfo.from_json(data, source=meta_path)


class _OnnxRuntimeRunner:
    def __init__(self, path: Path, *, threads: int | None) -> None:
        import onnxruntime as ort

        options = ort.SessionOptions()
        if threads:
            options.intra_op_num_threads = threads
            options.inter_op_num_threads = 1
        options.graph_optimization_level = ort.GraphOptimizationLevel.ORT_ENABLE_ALL
        try:
            self._session = ort.InferenceSession(str(path), options, providers=["CPUExecutionProvider"])
        except Exception as exc:  # noqa: BLE001 - onnxruntime raises its own untyped errors for bad files
            raise UserError(
                f"model {path} cannot be loaded by onnxruntime ({str(exc).splitlines()[0][:160]}); the file is "
                "corrupt or not an ONNX model: re-export it with `overfomo train --export CKPT --out NAME.onnx`"
            ) from None
        self._input = self._session.get_inputs()[0].name

    def __call__(self, batch: np.ndarray) -> np.ndarray:
        return self._session.run(None, {self._input: batch})[0]


class _OpenVinoRunner:
    """OpenVINO on the CPU: bf16 (AMX) for NAME.onnx, int8 for NAME.int8.xml. Each input shape gets its own
    statically shaped compiled model: the camera's frame size never changes in flight, and a static graph
    runs faster than the dynamic one."""

    MAX_SHAPES = 4

    def __init__(self, path: Path, *, threads: int | None, precision: str = "bf16") -> None:
        try:
            import openvino as ov
        except ImportError:
            raise UserError("the openvino backends need the openvino package: pip install -e '.[openvino]'") from None
        self._core = ov.Core()
        self._path = path
        self._config = {"INFERENCE_PRECISION_HINT": precision, "PERFORMANCE_HINT": "LATENCY"}
        if threads:
            self._config["INFERENCE_NUM_THREADS"] = threads
        self._model = self._read()
        self._requests: dict[tuple[int, ...], object] = {}

    def _read(self):
        try:
            return self._core.read_model(str(self._path))
        except Exception as exc:  # noqa: BLE001 - OpenVINO raises RuntimeError for any bad file
            raise UserError(
                f"model {self._path} cannot be loaded by OpenVINO ({str(exc).splitlines()[0][:160]}); re-export it"
            ) from None

    def _request_for(self, shape: tuple[int, ...]):
        request = self._requests.get(shape)
        if request is None:
            if len(self._requests) >= self.MAX_SHAPES:
                self._requests.pop(next(iter(self._requests)))
            model = self._model.clone()
            model.reshape(list(shape))
            try:
                compiled = self._core.compile_model(model, "CPU", self._config)
            except Exception as exc:  # noqa: BLE001
                raise UserError(
                    f"model {self._path} cannot run a {shape} input in OpenVINO ({str(exc).splitlines()[0][:160]})"
                ) from None
            request = self._requests[shape] = compiled.create_infer_request()
        return request

    def __call__(self, batch: np.ndarray) -> np.ndarray:
        request = self._request_for(tuple(batch.shape))
        request.infer({0: batch})
        return np.array(request.get_output_tensor(0).data)  # a copy: the next infer reuses the buffer


class _TorchRunner:
    def __init__(self, path: Path, info: ModelInfo, *, threads: int | None) -> None:
        try:
            import torch

            from ground_tools.training.model import build_model
        except ImportError:
            raise UserError("the torch backend needs the training extra: pip install -e '.[train]'") from None
        state_path = Path(path).with_suffix(".pt")
        if not state_path.is_file():
            raise UserError(f"the torch backend needs the weights {state_path} beside the model (NAME.pt)")
        if threads:
            torch.set_num_threads(threads)
        model = build_model(info.architecture)
        try:
            state = torch.load(state_path, map_location="cpu", weights_only=True)
            model.load_state_dict(state)
        except Exception as exc:  # noqa: BLE001 - torch raises many types for a bad file
            raise UserError(
                f"weights {state_path} cannot be loaded ({type(exc).__name__}); the file is corrupt or "
                f"not a {info.architecture} state_dict: re-export it"
            ) from None
        self._torch = torch
        self._model = model.eval()

    def __call__(self, batch: np.ndarray) -> np.ndarray:
        with self._torch.inference_mode():
            return self._model(self._torch.from_numpy(batch)).numpy()


class Segmenter:
    """A crop/weed segmentation model for H x W x 3 uint8 RGB frames; probabilities are temperature-scaled."""

    def __init__(self, *, path: Path, info: ModelInfo, runner, backend: str) -> None:
        self.path = path
        self.info = info
        self.backend = backend
        self._run = runner
        self._mean = (np.array(info.mean, dtype=np.float32) / np.float32(info.scale)).reshape(1, 1, 3)
        self._inv_std = (np.float32(info.scale) / np.array(info.std, dtype=np.float32)).reshape(1, 1, 3)

    @classmethod
    def load(cls, path: str | Path, backend: str = "onnxruntime", *, threads: int | None = None) -> Segmenter:
        """Load NAME.onnx with NAME.json beside it (and NAME.pt for the torch backend)."""
        path = Path(path)
        if backend not in BACKENDS:
            raise UserError(f"unknown inference backend {backend!r}; choose one of: {', '.join(BACKENDS)}")
        if path.suffix == ".json" or path.suffix == ".pt":
            path = path.with_suffix(".onnx")
        if not path.is_file():
            raise UserError(
                f"model {path} does not exist; pass the .onnx file written by `overfomo train` "
                f"(the default model is {DEFAULT_MODEL})"
            )
        info = read_model_info(path)
        if backend == "onnxruntime":
            runner = _OnnxRuntimeRunner(path, threads=threads)
        elif backend == "openvino":
            runner = _OpenVinoRunner(path, threads=threads)
        elif backend == "openvino-int8":
            runner = _OpenVinoRunner(int8_model_path(path, info), threads=threads)
        else:
            runner = _TorchRunner(path, info, threads=threads)
        logger.debug("loaded %s (%s, T = %.3f) with %s", path, info.architecture, info.temperature, backend)
        return cls(path=path, info=info, runner=runner, backend=backend)

    @classmethod
    def default(cls, backend: str = "onnxruntime", *, threads: int | None = None) -> Segmenter:
        """The model shipped in companion/models/ (trained on synthetic fields, see docs/model.md)."""
        return cls.load(DEFAULT_MODEL, backend, threads=threads)

    @property
    def temperature(self) -> float:
        return self.info.temperature

    def preprocess(self, rgb: np.ndarray) -> tuple[np.ndarray, tuple[int, int]]:
        """The model's 1 x 3 x H' x W' float32 input for a frame (normalised, padded to the stride), and the
        frame's (height, width): what the network sees, e.g. to calibrate a quantized model."""
        check_frame(rgb)
        padded, size = pad_to_multiple(rgb, self.info.size_multiple)
        x = (padded.astype(np.float32) - self._mean) * self._inv_std
        return np.ascontiguousarray(x.transpose(2, 0, 1)[None]), size

    def logits(self, rgb: np.ndarray) -> np.ndarray:
        """Raw logits (before the temperature), C x H x W float32: what temperature fitting needs."""
        batch, (height, width) = self.preprocess(rgb)
        out = np.asarray(self._run(batch), dtype=np.float32)
        if out.ndim != 4 or out.shape[1] != NUM_CLASSES:
            raise UserError(f"model {self.path} returned shape {out.shape}, not 1 x 3 x H x W logits")
        return out[0, :, :height, :width]

    def probabilities(self, rgb: np.ndarray, *, temperature: float | None = None) -> np.ndarray:
        """H x W x 3 float32 class probabilities (background, crop, weed), temperature-scaled.

        Sizes that are not multiples of the encoder's stride (32) are reflect-padded and cropped back."""
        return softmax_hwc(self.logits(rgb), self.info.temperature if temperature is None else temperature)

    def metrics(self, rgb: np.ndarray) -> tuple[float, float]:
        """(cr, cl) for the law, at the model's onboard metrics resolution (see the module doc)."""
        check_frame(rgb)
        scale = self.info.metrics_scale
        if scale < 1.0:
            import cv2

            height, width = rgb.shape[:2]
            size = (max(8, round(width * scale)), max(8, round(height * scale)))
            rgb = cv2.resize(rgb, size, interpolation=cv2.INTER_AREA)
        return frame_metrics(self.probabilities(rgb))
