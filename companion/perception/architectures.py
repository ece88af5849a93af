"""Segmentation architectures by name: one registry, one factory, and an error that lists the valid names.

It lives beside the onboard code because a model's NAME.json names its architecture, which the torch
backend builds; torch and segmentation_models_pytorch are imported only when a model is built, so flying
on onnxruntime or OpenVINO never imports them. Training (`ground_tools.training`) uses the same registry.
"""

from __future__ import annotations

import logging
from collections.abc import Callable
from dataclasses import dataclass

from mission.errors import UserError

logger = logging.getLogger(__name__)

NUM_CLASSES = 3  # 0 background, 1 crop, 2 weed
CLASS_NAMES = ("background", "crop", "weed")


@dataclass(frozen=True, kw_only=True)
class Architecture:
    name: str
    description: str
    build: Callable[[int], object]
    input_multiple: int  # height and width must be multiples of this (the encoder's total stride)


def _unet_efficientnet_b1(classes: int):
    import segmentation_models_pytorch as smp

    # encoder_weights=None: nothing is downloaded, the weights come from our own training.
    return smp.Unet("efficientnet-b1", encoder_weights=None, classes=classes)


def _unet_tiny(classes: int):
    import segmentation_models_pytorch as smp

    # The same encoder family cut to three stages with a thin decoder: for tests and smoke runs.
    return smp.Unet(
        "efficientnet-b0", encoder_weights=None, encoder_depth=3, decoder_channels=(16, 8, 8), classes=classes
    )


def _unet_mobilenet_v2(classes: int):
    import segmentation_models_pytorch as smp

    # The CPU student (issue #27): MobileNetV2's inverted residuals and a thin decoder, still five stages up
    # to full resolution for the 1-3 px weeds; 3.1x faster than v4 on OpenVINO bf16, 2.8x on onnxruntime fp32
    # (benchmarks/bench_student_candidates.py, AMD EPYC family 26, one thread).
    return smp.Unet(
        "mobilenet_v2", encoder_weights=None, decoder_channels=(64, 32, 16, 16, 8), classes=classes
    )


ARCHITECTURES: dict[str, Architecture] = {
    arch.name: arch
    for arch in (
        Architecture(
            name="unet-efficientnet-b1",
            description="UNet with an EfficientNet-B1 encoder, as in the paper (default)",
            build=_unet_efficientnet_b1,
            input_multiple=32,
        ),
        Architecture(
            name="unet-mobilenet-v2",
            description="UNet with a MobileNetV2 encoder and a (64, 32, 16, 16, 8) decoder: the CPU student",
            build=_unet_mobilenet_v2,
            input_multiple=32,
        ),
        Architecture(
            name="unet-tiny",
            description="a three-stage UNet-EfficientNet-B0 with a thin decoder, for tests and smoke runs",
            build=_unet_tiny,
            input_multiple=8,
        ),
    )
}
DEFAULT_ARCHITECTURE = "unet-efficientnet-b1"


def architecture_names() -> list[str]:
    return sorted(ARCHITECTURES)


def get_architecture(name: str) -> Architecture:
    try:
        return ARCHITECTURES[name]
    except KeyError:
        raise UserError(
            f"unknown model architecture {name!r}; choose one of: {', '.join(architecture_names())}"
        ) from None


def build_model(name: str = DEFAULT_ARCHITECTURE, *, classes: int = NUM_CLASSES):
    """A freshly initialised torch model; the input size must be divisible by `input_multiple(name)`."""
    arch = get_architecture(name)
    logger.debug("building %s with %d classes", name, classes)
    return arch.build(classes)


def input_multiple(name: str) -> int:
    """Height and width of the input must be multiples of this (the encoder's total stride)."""
    return get_architecture(name).input_multiple
