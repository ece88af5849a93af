"""The segmentation architectures training builds: the registry lives in `companion.perception.architectures`, which the
onboard torch backend shares (imports run companion <- ground_tools, never the other way)."""

from companion.perception.architectures import (
    ARCHITECTURES,
    CLASS_NAMES,
    DEFAULT_ARCHITECTURE,
    NUM_CLASSES,
    Architecture,
    architecture_names,
    build_model,
    input_multiple,
)

__all__ = [
    "ARCHITECTURES",
    "CLASS_NAMES",
    "DEFAULT_ARCHITECTURE",
    "NUM_CLASSES",
    "Architecture",
    "architecture_names",
    "build_model",
    "input_multiple",
]
