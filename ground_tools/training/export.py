"""ONNX export (opset 17, dynamic height and width) and the metadata file the onboard Segmenter reads.

A model is two files side by side: `NAME.onnx` and `NAME.json` (classes, input normalisation, temperature,
how it was trained), optionally `NAME.pt` (a state_dict for the torch backend).
"""

from __future__ import annotations

import json
import logging
import os
import warnings
from pathlib import Path

from ground_tools.training.model import CLASS_NAMES, input_multiple

logger = logging.getLogger(__name__)

ONNX_OPSET = 17
METADATA_FORMAT = 1
# ImageNet statistics: the usual input normalisation for EfficientNet encoders.
INPUT_MEAN = (0.485, 0.456, 0.406)
INPUT_STD = (0.229, 0.224, 0.225)


def base_metadata(architecture: str) -> dict:
    return {
        "format": METADATA_FORMAT,
        "architecture": architecture,
        "classes": list(CLASS_NAMES),
        "input": {
            "color": "RGB",
            "layout": "NCHW",
            "scale": 1.0 / 255.0,
            "mean": list(INPUT_MEAN),
            "std": list(INPUT_STD),
            "size_multiple": input_multiple(architecture),
        },
        "output": "logits",
        "temperature": 1.0,
    }


def write_json_atomic(path: Path, data: dict) -> None:
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text(json.dumps(data, indent=2) + "\n")
    os.replace(tmp, path)


def export_onnx(model, path: Path, *, sample_hw: tuple[int, int] = (256, 256)) -> Path:
    """Write the model as ONNX with dynamic batch, height and width; the output is logits."""
    import torch

    path = Path(path)
    tmp = path.with_name(path.name + ".tmp.onnx")
    model = model.eval().float()
    sample = torch.zeros(1, 3, *sample_hw)
    with torch.no_grad(), warnings.catch_warnings():
        warnings.simplefilter("ignore")  # the TorchScript exporter's deprecation and shape-inference chatter
        torch.onnx.export(
            model,
            (sample,),
            str(tmp),
            opset_version=ONNX_OPSET,
            input_names=["image"],
            output_names=["logits"],
            dynamic_axes={"image": {0: "batch", 2: "height", 3: "width"}, "logits": {0: "batch", 2: "height", 3: "width"}},
            dynamo=False,
        )
    os.replace(tmp, path)
    logger.info("exported %s", path)
    return path


def export_model_files(model, out_onnx: Path, metadata: dict, *, with_state_dict: bool = True) -> dict[str, Path]:
    """NAME.onnx, NAME.json and (optionally) NAME.pt for a trained model."""
    import torch

    out_onnx = Path(out_onnx)
    if out_onnx.suffix != ".onnx":
        raise ValueError("the exported model's name must end in .onnx")
    out_onnx.parent.mkdir(parents=True, exist_ok=True)
    paths = {"onnx": export_onnx(model, out_onnx)}
    if with_state_dict:
        pt = out_onnx.with_suffix(".pt")
        tmp = pt.with_name(pt.name + ".tmp")
        torch.save(model.state_dict(), tmp)
        os.replace(tmp, pt)
        paths["pt"] = pt
    meta_path = out_onnx.with_suffix(".json")
    write_json_atomic(meta_path, metadata)
    paths["json"] = meta_path
    return paths
