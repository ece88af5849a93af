"""Int8 post-training quantization of an exported model for the onboard OpenVINO route.

NNCF calibrates the int8 ranges on the network's real inputs: held-out camera frames, blurred at the lengths
the camera meets in flight, since the activations of a blurred frame are not those of a sharp one. Before
anything is written, the int8 network's labels (the argmax of its logits) are compared with the fp32
network's on those same inputs. Where quantizing the whole network moves too many labels (model v4: 86.8 %
agree), the decoder and the segmentation head are kept in fp32 and only the encoder is quantized (v4:
99.5 %); where that fails too, nothing is written. The result is an OpenVINO IR, NAME.int8.xml + NAME.int8.bin beside
NAME.onnx, which NAME.json names (with the part kept in fp32 and the agreement measured) so that
`Segmenter.load(NAME.onnx, backend="openvino-int8")` finds it. Needs the `openvino` extra (openvino, nncf);
flying it needs only openvino.
"""

from __future__ import annotations

import logging
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from mission.errors import UserError
from mission.files import atomic_path
from mission.motion_blur import motion_blur

logger = logging.getLogger(__name__)

CALIBRATION_BLUR_PX = (1.0, 3.0, 5.0, 7.0)  # the paper's L = 2 v - 3 over 2 to 5 m/s
# The share of calibration pixels whose int8 label must be the fp32 label (v2's whole-network int8: 99.7 %).
MIN_LABEL_AGREEMENT = 0.99
HEAD = "segmentation_head"
# What is kept in fp32, tried in this order: nothing, then the decoder and the segmentation head (the
# encoder alone in int8). The names are those of the modules in the exported graph.
FP32_SCOPES: tuple[tuple[str, ...], ...] = ((), ("decoder", HEAD))


@dataclass(frozen=True, kw_only=True)
class QuantizeResult:
    path: Path
    frames: int
    inputs: int
    blur_px: tuple[float, ...]
    fp32_scope: tuple[str, ...]  # the modules kept in fp32 (empty: the whole network is int8)
    label_agreement: float  # the share of calibration pixels whose int8 label is the fp32 label


def int8_name(model_path: Path) -> str:
    return Path(model_path).stem + ".int8.xml"


def calibration_inputs(segmenter, frames: Sequence[np.ndarray], blur_px: Sequence[float]) -> list[np.ndarray]:
    """The network inputs NNCF calibrates on: every frame at every blur length, preprocessed as in flight."""
    return [segmenter.preprocess(motion_blur(frame, length))[0] for frame in frames for length in blur_px]


def quantize_network(model, inputs: Sequence[np.ndarray], fp32_scope: Sequence[str]):
    """The OpenVINO model quantized by NNCF (MIXED preset) on `inputs`, the modules in `fp32_scope` left fp32."""
    import nncf

    options = {}
    if fp32_scope:
        # OpenVINO may name the head's last op after the network's output ("logits"), not after its module
        outputs = [result.input_value(0).get_node().get_friendly_name() for result in model.get_results()]
        options["ignored_scope"] = nncf.IgnoredScope(
            patterns=[f".*{module}.*" for module in fp32_scope],
            names=outputs if HEAD in fp32_scope else [],
            validate=False,  # a scope is a family of names, and a small model may lack some of them
        )
    return nncf.quantize(
        model.clone(),
        nncf.Dataset(list(inputs)),
        subset_size=len(inputs),
        preset=nncf.QuantizationPreset.MIXED,
        **options,
    )


def network_labels(model, inputs: Sequence[np.ndarray]) -> list[np.ndarray]:
    """The argmax label maps of an OpenVINO model for each input, computed at fp32 where it is not int8."""
    import openvino as ov

    compiled = ov.Core().compile_model(model, "CPU", {"INFERENCE_PRECISION_HINT": "f32"})
    return [np.asarray(compiled(x)[0]).argmax(axis=1).astype(np.uint8) for x in inputs]


def label_agreement(reference: Sequence[np.ndarray], labels: Sequence[np.ndarray]) -> float:
    """The share of pixels, over all the maps, where `labels` gives the `reference` label."""
    same = sum(int(np.count_nonzero(r == got)) for r, got in zip(reference, labels, strict=True))
    return same / sum(r.size for r in reference)


def _scope_text(fp32_scope: Sequence[str]) -> str:
    return f"{' and '.join(fp32_scope)} in fp32" if fp32_scope else "whole network int8"


def quantize_model(
    segmenter,
    frames: Sequence[np.ndarray],
    *,
    blur_px: Sequence[float] = CALIBRATION_BLUR_PX,
    source: str = "",
    min_agreement: float = MIN_LABEL_AGREEMENT,
) -> QuantizeResult:
    """Write NAME.int8.xml/.bin beside the segmenter's NAME.onnx (`companion.perception.segmenter.Segmenter`, loaded
    by the caller, who thereby checks the model before the long work) and name it in NAME.json: the first
    of FP32_SCOPES whose int8 labels agree with fp32 on at least `min_agreement` of the calibration pixels.
    Raises UserError, writing nothing, where none does."""
    try:
        import nncf
        import openvino as ov
    except ImportError:
        raise UserError("--quantize needs openvino and nncf: pip install -e '.[openvino]'") from None
    from ground_tools.training.export import update_metadata

    model_path = Path(segmenter.path)
    if not frames:
        raise UserError("--quantize needs held-out frames to calibrate on")
    inputs = calibration_inputs(segmenter, frames, blur_px)
    model = ov.convert_model(str(model_path))
    reference = network_labels(model, inputs)
    measured: list[tuple[tuple[str, ...], float]] = []
    for fp32_scope in FP32_SCOPES:
        quantized = quantize_network(model, inputs, fp32_scope)
        agreement = label_agreement(reference, network_labels(quantized, inputs))
        measured.append((fp32_scope, agreement))
        logger.info("int8, %s: labels agree with fp32 on %.2f %%", _scope_text(fp32_scope), 100 * agreement)
        if agreement >= min_agreement:
            break
    else:
        tried = ", ".join(f"{100 * a:.2f} % ({_scope_text(scope)})" for scope, a in measured)
        raise UserError(
            f"int8 quantization of {model_path} moves too many labels: they agree with fp32 on {tried} of "
            f"{len(inputs)} calibration inputs, below the {100 * min_agreement:.2f} % required; "
            "no int8 model written"
        )
    out = model_path.with_name(int8_name(model_path))
    # written under temporary names and renamed, so that a failure leaves any earlier int8 model whole
    with atomic_path(out, siblings=(".bin",)) as staged:
        ov.save_model(quantized, str(staged))
    update_metadata(
        model_path,
        {
            "int8": {
                "file": out.name,
                "source": source or "quantize_model",
                "frames": len(frames),
                "blur_px": [float(b) for b in blur_px],
                "inputs": len(inputs),
                "tool": f"nncf {nncf.__version__}, openvino {ov.__version__}",
                "preset": "mixed",
                "fp32_scope": list(fp32_scope),
                "label_agreement": round(agreement, 5),
                "min_label_agreement": min_agreement,
                "rejected": [
                    {"fp32_scope": list(scope), "label_agreement": round(a, 5)} for scope, a in measured[:-1]
                ],
            }
        },
    )
    logger.info("wrote %s from %d frames x %d blur lengths", out, len(frames), len(blur_px))
    return QuantizeResult(
        path=out,
        frames=len(frames),
        inputs=len(inputs),
        blur_px=tuple(float(b) for b in blur_px),
        fp32_scope=fp32_scope,
        label_agreement=agreement,
    )
