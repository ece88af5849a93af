"""Onboard perception: the segmentation model's per-pixel probabilities and the law's inputs cr and cl.

`frame_metrics(probs)` is DESIGN.md's definition exactly: cr = share of crop + weed pixels (argmax), cl = mean
top probability over those pixels, or over all pixels when there are none. `Segmenter` runs an exported
model (NAME.onnx + NAME.json, optionally NAME.pt and NAME.int8.xml) through one of the runtimes of
`companion.perception.runtimes`: asked for by name, or by default the fastest one installed whose model files exist
(openvino-int8, then openvino, then onnxruntime; flying never needs torch). The temperature stored in
NAME.json is applied inside, so callers see calibrated probabilities. `Segmenter.analyse(rgb)` is what the
companion calls every frame (cr, cl and the class map it logs; `metrics(rgb)` is its (cr, cl)): it may run the model at a reduced input resolution (NAME.json's
`onboard.metrics_scale`, chosen where cr and cl agree with the full resolution) for speed, and on OpenVINO it
runs the metrics fused into the graph; `probabilities(rgb)` is always the full map at full resolution.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from companion.perception.architectures import NUM_CLASSES
from companion.perception.model_info import DEFAULT_MODEL, ModelInfo, read_model_info
from companion.perception.runtimes import AUTO_ORDER, BACKENDS, Runner, open_runner, runner_class
from mission.errors import UserError

logger = logging.getLogger(__name__)
logger.addHandler(logging.NullHandler())

__all__ = [
    "AUTO_ORDER",
    "BACKENDS",
    "DEFAULT_MODEL",
    "FrameAnalysis",
    "ModelInfo",
    "Segmenter",
    "check_frame",
    "frame_analysis",
    "frame_metrics",
    "load_segmenter",
    "metrics_from_signed_top",
    "pad_to_multiple",
    "softmax_hwc",
]


@dataclass(frozen=True)
class FrameAnalysis:
    """What the model made of one frame: the law's inputs and the class map they were counted on."""

    cr: float
    cl: float
    classes: np.ndarray  # H x W uint8 argmax (0 background, 1 crop, 2 weed), at the metrics' resolution


def frame_analysis(probs: np.ndarray) -> FrameAnalysis:
    """cr, cl and the argmax of an H x W x 3 probability map (class 0 background, 1 crop, 2 weed), DESIGN.md
    eq. 8-9."""
    probs = np.asarray(probs)
    if probs.ndim != 3 or probs.shape[2] != NUM_CLASSES or probs.shape[0] == 0 or probs.shape[1] == 0:
        raise UserError(f"frame_metrics needs an H x W x 3 probability map, got shape {probs.shape}")
    if not np.issubdtype(probs.dtype, np.floating):
        raise UserError(f"frame_metrics needs float probabilities, got dtype {probs.dtype}")
    classes = probs.argmax(axis=2).astype(np.uint8)
    top = probs.max(axis=2)
    vegetation = classes != 0
    count = int(vegetation.sum())
    cr = count / vegetation.size
    cl = float(top[vegetation].mean(dtype=np.float64)) if count else float(top.mean(dtype=np.float64))
    return FrameAnalysis(float(cr), cl, classes)


def frame_metrics(probs: np.ndarray) -> tuple[float, float]:
    """(cr, cl) of an H x W x 3 probability map: `frame_analysis` without the class map."""
    analysis = frame_analysis(probs)
    return analysis.cr, analysis.cl


def metrics_from_signed_top(signed_top: np.ndarray) -> tuple[float, float]:
    """`frame_metrics` of the H x W map a fused graph returns: each pixel's top probability, negated where the
    argmax is background (a top probability is at least 1/3, so the sign is unambiguous)."""
    vegetation = signed_top > 0
    count = int(vegetation.sum())
    cr = count / vegetation.size
    if count:
        return float(cr), float(signed_top[vegetation].mean(dtype=np.float64))
    return float(cr), float(-signed_top.mean(dtype=np.float64))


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
        raise UserError(
            f"a frame must be uint8 RGB, got dtype {rgb.dtype}; scale it to 0..255 and cast to uint8"
        )
    if rgb.shape[0] < 8 or rgb.shape[1] < 8:
        raise UserError(
            f"a frame of {rgb.shape[1]} x {rgb.shape[0]} px is too small to segment (8 x 8 at least)"
        )


def pad_to_multiple(image: np.ndarray, multiple: int) -> tuple[np.ndarray, tuple[int, int]]:
    """Reflect-pad H and W up to multiples of `multiple` (the encoder's stride); returns the original size."""
    height, width = image.shape[:2]
    pad_h, pad_w = (-height) % multiple, (-width) % multiple
    if pad_h or pad_w:
        mode = "reflect" if pad_h < height and pad_w < width else "edge"
        image = np.pad(image, ((0, pad_h), (0, pad_w), (0, 0)), mode=mode)
    return image, (height, width)


class Segmenter:
    """A crop/weed segmentation model for H x W x 3 uint8 RGB frames; probabilities are temperature-scaled.

    `backend` names the runtime that runs it (companion.perception.runtimes.BACKENDS)."""

    def __init__(self, *, path: Path, info: ModelInfo, runner: Runner) -> None:
        self.path = path
        self.info = info
        self.runner = runner
        self._mean = (np.array(info.mean, dtype=np.float32) / np.float32(info.scale)).reshape(1, 1, 3)
        self._inv_std = (np.float32(info.scale) / np.array(info.std, dtype=np.float32)).reshape(1, 1, 3)

    @classmethod
    def load(cls, path: str | Path, backend: str | None = None, *, threads: int | None = None) -> Segmenter:
        """Load NAME.onnx with NAME.json beside it, run by `backend`; None: the fastest runtime installed whose
        files the model has (companion.perception.runtimes.AUTO_ORDER), each one passed over with a warning."""
        path = Path(path)
        if backend is not None:
            runner_class(backend)  # an unknown name fails before anything is read
        if path.suffix in (".json", ".pt"):
            path = path.with_suffix(".onnx")
        if not path.is_file():
            raise UserError(
                f"model {path} does not exist; pass the .onnx file written by `overfomo train` "
                f"(the default model is {DEFAULT_MODEL})"
            )
        info = read_model_info(path)
        runner = open_runner(path, info, backend, threads=threads)
        how = "as asked" if backend is not None else f"the fastest installed of {', '.join(AUTO_ORDER)}"
        logger.info(
            "model %s (%s, T = %.3f) runs on %s (%s)",
            path,
            info.architecture,
            info.temperature,
            runner.name,
            how,
        )
        return cls(path=path, info=info, runner=runner)

    @classmethod
    def default(cls, backend: str | None = None, *, threads: int | None = None) -> Segmenter:
        """The model shipped in companion/models/ (trained on synthetic fields, see docs/model.md)."""
        return cls.load(DEFAULT_MODEL, backend, threads=threads)

    @property
    def backend(self) -> str:
        return self.runner.name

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
        out = np.asarray(self.runner.logits(batch), dtype=np.float32)
        if out.ndim != 4 or out.shape[1] != NUM_CLASSES:
            raise UserError(f"model {self.path} returned shape {out.shape}, not 1 x 3 x H x W logits")
        return out[0, :, :height, :width]

    def probabilities(self, rgb: np.ndarray, *, temperature: float | None = None) -> np.ndarray:
        """H x W x 3 float32 class probabilities (background, crop, weed), temperature-scaled.

        Sizes that are not multiples of the encoder's stride (32) are reflect-padded and cropped back."""
        return softmax_hwc(self.logits(rgb), self.info.temperature if temperature is None else temperature)

    def analyse(self, rgb: np.ndarray) -> FrameAnalysis:
        """cr, cl and the class map for the law and the log, at the model's onboard metrics resolution (see the
        module doc)."""
        check_frame(rgb)
        scale = self.info.metrics_scale
        if scale < 1.0:
            import cv2

            height, width = rgb.shape[:2]
            size = (max(8, round(width * scale)), max(8, round(height * scale)))
            rgb = cv2.resize(rgb, size, interpolation=cv2.INTER_AREA)
        if not self.runner.fuses_metrics:
            return frame_analysis(self.probabilities(rgb))
        padded, (height, width) = pad_to_multiple(rgb, self.info.size_multiple)
        signed_top, classes = self.runner.fused_metrics(padded)
        cr, cl = metrics_from_signed_top(signed_top[:height, :width])
        return FrameAnalysis(cr, cl, np.ascontiguousarray(classes[:height, :width]))

    def metrics(self, rgb: np.ndarray) -> tuple[float, float]:
        """(cr, cl) of `analyse`."""
        analysis = self.analyse(rgb)
        return analysis.cr, analysis.cl


def load_segmenter(
    model: str | Path | None,
    backend: str | None = None,
    *,
    threads: int | None = None,
    warm_up_hw: tuple[int, int] | None = None,
) -> Segmenter:
    """The one way in for a command: the given NAME.onnx, or with None the shipped default model.

    `warm_up_hw`: the (height, width) of the frames to come, run once now so that the first real frame does
    not pay for compiling the graph (OpenVINO compiles one per input shape: a second or more)."""
    segmenter = Segmenter.load(DEFAULT_MODEL if model is None else model, backend, threads=threads)
    if warm_up_hw is not None:
        segmenter.metrics(np.zeros((*warm_up_hw, 3), dtype=np.uint8))
    return segmenter
