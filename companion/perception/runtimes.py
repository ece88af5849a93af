"""The inference runtimes that run an exported model on the CPU, by name, and the automatic choice among them.

    onnxruntime     NAME.onnx in fp32 (a core dependency: always there)
    openvino        NAME.onnx through OpenVINO, in bf16 where the CPU has it (AMX), else fp32
    openvino-int8   NAME.int8.xml/.bin, the int8 model `overfomo train --quantize` makes and NAME.json names
    torch           NAME.pt in torch eager (the training extra): the reference the exports are checked against

With no backend named, `open_runner` takes the first of AUTO_ORDER that is installed and whose model files
exist, with a warning for each one it passes over; a file that exists but cannot be loaded is an error, not a
reason to fly on something slower without saying so.

OpenVINO compiles one static graph per input shape (the camera's frame size never changes in flight), and its
runners fuse the onboard metrics into the graph: uint8 frame in, normalisation, the network, the temperature,
the softmax's top probability and the argmax out as two small H x W maps (see `fused_metrics`), so neither
the normalised input nor the 3 x H x W logits pass through numpy on the way to cr, cl and the class map.
"""

from __future__ import annotations

import logging
import threading
from pathlib import Path
from typing import ClassVar

import numpy as np

from companion.perception.model_info import ModelInfo
from mission.errors import UserError

logger = logging.getLogger(__name__)

AUTO_ORDER = ("openvino-int8", "openvino", "onnxruntime")  # fastest first


class BackendUnavailable(UserError):
    """This backend cannot run this model here: its package is not installed, or the model has no files for
    it. The automatic choice moves on to the next backend; a backend asked for by name reports it."""


def error_line(exc: BaseException) -> str:
    """The telling line of a runtime's multi-line message (OpenVINO's first lines name its own source files)."""
    lines = [line.strip() for line in str(exc).splitlines() if line.strip()]
    telling = [line for line in lines if not line.startswith(("Exception from", "Check '"))]
    if telling:
        return telling[-1][:160]
    return (lines[0] if lines else type(exc).__name__)[:160]


class Runner:
    """Runs the network on preprocessed input: `logits` maps the 1 x 3 x H x W float32 input to 1 x 3 x H x W
    float32 logits. A runner whose `fuses_metrics` is true also has `fused_metrics`."""

    name: ClassVar[str]
    fuses_metrics: ClassVar[bool] = False

    def __init__(self, model: Path, info: ModelInfo, *, threads: int | None = None) -> None:
        raise NotImplementedError

    def logits(self, batch: np.ndarray) -> np.ndarray:
        raise NotImplementedError

    def fused_metrics(self, image: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """For an H x W x 3 uint8 frame (H and W multiples of the model's stride): the H x W float32 signed top
        (each pixel's top temperature-scaled probability, negative where the argmax is background) and the
        H x W uint8 argmax (0 background, 1 crop, 2 weed; ties as numpy's argmax breaks them)."""
        raise NotImplementedError(f"the {self.name} backend does not fuse the metrics")


class OnnxRuntimeRunner(Runner):
    name = "onnxruntime"

    def __init__(self, model: Path, info: ModelInfo, *, threads: int | None = None) -> None:
        try:
            import onnxruntime as ort
        except ImportError:
            raise BackendUnavailable("onnxruntime is not installed: pip install -e . installs it") from None
        options = ort.SessionOptions()
        if threads:
            options.intra_op_num_threads = threads
            options.inter_op_num_threads = 1
        options.graph_optimization_level = ort.GraphOptimizationLevel.ORT_ENABLE_ALL
        # Idle pool threads sleep instead of spinning: on a busy host (training runs, the simulator) a spinning
        # thread takes the core the working thread needs. Measured on 2 loaded cores: 15-25 % faster, same logits.
        options.add_session_config_entry("session.intra_op.allow_spinning", "0")
        try:
            self._session = ort.InferenceSession(str(model), options, providers=["CPUExecutionProvider"])
        except Exception as exc:  # noqa: BLE001 - onnxruntime raises its own untyped errors for bad files
            raise UserError(
                f"model {model} cannot be loaded by onnxruntime ({error_line(exc)}); the file is corrupt or not "
                "an ONNX model: re-export it with `overfomo train --export CKPT --out NAME.onnx`"
            ) from None
        self._input = self._session.get_inputs()[0].name

    def logits(self, batch: np.ndarray) -> np.ndarray:
        return self._session.run(None, {self._input: batch})[0]


class OpenVinoRunner(Runner):
    """OpenVINO on the CPU, NAME.onnx in bf16 where the CPU has it (AMX), else fp32. Latency hint: one
    stream, every thread on the one frame in flight."""

    name = "openvino"
    fuses_metrics = True
    MAX_SHAPES = 4  # compiled graphs kept: (kind, shape) pairs

    def __init__(
        self, model: Path, info: ModelInfo, *, threads: int | None = None, properties: dict | None = None
    ) -> None:
        try:
            import openvino as ov
        except ImportError:
            raise BackendUnavailable(
                f"the {self.name} backend needs the openvino package: pip install -e '.[openvino]'"
            ) from None
        self._ov = ov
        self._info = info
        self._path = self.model_file(Path(model), info)
        self._core = ov.Core()
        self.precision = (
            "bf16" if "BF16" in self._core.get_property("CPU", "OPTIMIZATION_CAPABILITIES") else "f32"
        )
        self._config = {
            "INFERENCE_PRECISION_HINT": self.precision,
            "PERFORMANCE_HINT": "LATENCY",
            "NUM_STREAMS": 1,
        }
        if threads:
            self._config["INFERENCE_NUM_THREADS"] = threads
        self._config.update(properties or {})
        try:
            self._model = self._core.read_model(str(self._path))
        except Exception as exc:  # noqa: BLE001 - OpenVINO raises RuntimeError for any bad file
            raise UserError(
                f"model {self._path} cannot be loaded by OpenVINO ({error_line(exc)}); the file is corrupt or "
                "truncated: re-export it (or re-run `overfomo train --quantize` for NAME.int8.xml)"
            ) from None
        self._requests: dict[tuple, object] = {}
        # An infer request serves one caller at a time ("Infer Request is busy" otherwise), and the ground
        # tools score two flights at once from one segmenter (`overfomo evaluate --jobs 2`).
        self._lock = threading.Lock()

    @classmethod
    def model_file(cls, model: Path, info: ModelInfo) -> Path:
        """The file this backend runs for the model NAME.onnx."""
        return model

    def logits(self, batch: np.ndarray) -> np.ndarray:
        with self._lock:
            request = self._request_for("logits", tuple(batch.shape))
            request.infer({0: batch})
            return np.array(request.get_output_tensor(0).data)  # a copy: the next infer reuses the buffer

    def fused_metrics(self, image: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        with self._lock:
            request = self._request_for("fused", (1, *image.shape))
            request.infer({0: np.ascontiguousarray(image[None])})
            # copies: the next infer reuses the buffers
            return np.array(request.get_output_tensor(0).data[0]), np.array(
                request.get_output_tensor(1).data[0]
            )

    @property
    def compiled_shapes(self) -> list[tuple[int, ...]]:
        """The frame shapes (1, H, W, 3) whose fused metrics graph is compiled and ready."""
        return [shape for kind, shape in self._requests if kind == "fused"]

    def _request_for(self, kind: str, shape: tuple[int, ...]):
        request = self._requests.get((kind, shape))
        if request is None:
            if len(self._requests) >= self.MAX_SHAPES:
                self._requests.pop(next(iter(self._requests)))
            model = self._model.clone()
            if kind == "fused":
                height, width = shape[1:3]
                model.reshape([1, 3, height, width])
                model = self._fused_metrics_graph(model)
            else:
                model.reshape(list(shape))
            try:
                compiled = self._core.compile_model(model, "CPU", self._config)
            except Exception as exc:  # noqa: BLE001
                raise UserError(
                    f"model {self._path} cannot run a {shape} input in OpenVINO ({error_line(exc)})"
                ) from None
            request = self._requests[(kind, shape)] = compiled.create_infer_request()
        return request

    def _fused_metrics_graph(self, model):
        """The network between a 1 x H x W x 3 uint8 frame and its 1 x H x W signed top probability and
        class map."""
        ov = self._ov
        import openvino.opset13 as ops
        from openvino.preprocess import PrePostProcessor

        info = self._info
        steps = PrePostProcessor(model)
        steps.input().tensor().set_element_type(ov.Type.u8).set_layout(ov.Layout("NHWC"))
        steps.input().model().set_layout(ov.Layout("NCHW"))
        steps.input().preprocess().convert_element_type(ov.Type.f32).mean(list(info.pixel_mean)).scale(
            list(info.pixel_std)
        )
        model = steps.build()
        logits = model.get_results()[0].input_value(0)  # 1 x 3 x H x W
        channel = np.array([1])
        highest = ops.reduce_max(logits, channel, keep_dims=True)
        # the top softmax probability of logits / T is 1 / sum(exp((logits - max) / T))
        scaled = ops.multiply(ops.subtract(logits, highest), np.float32(1.0 / info.temperature))
        top = ops.divide(np.float32(1.0), ops.reduce_sum(ops.exp(scaled), channel, keep_dims=False))
        background, crop, weed = (
            ops.squeeze(ops.slice(logits, np.array([c]), np.array([c + 1]), np.array([1]), channel), channel)
            for c in (0, 1, 2)
        )
        # argmax picks the first of equal values, so a tie with the background is background
        is_vegetation = ops.greater(ops.maximum(crop, weed), background)
        signed = ops.select(is_vegetation, top, ops.negative(top))
        plant = ops.select(ops.greater(weed, crop), np.uint8(2), np.uint8(1))  # a tie is crop, as argmax
        classes = ops.select(is_vegetation, plant, np.uint8(0))
        logits.get_tensor().set_names(set())
        signed.output(0).get_tensor().set_names({"signed_top"})
        classes.output(0).get_tensor().set_names({"classes"})
        return ov.Model([ops.result(signed), ops.result(classes)], model.get_parameters(), "fused_metrics")


class OpenVinoFp32Runner(OpenVinoRunner):
    """NAME.onnx in OpenVINO at fp32 on every CPU, bf16 or not: the ground tools' reference segmentation (the
    same labels as onnxruntime to float rounding on any host, about twice as fast on this project's CPUs)."""

    name = "openvino-fp32"

    def __init__(self, model: Path, info: ModelInfo, *, threads: int | None = None) -> None:
        super().__init__(model, info, threads=threads, properties={"INFERENCE_PRECISION_HINT": "f32"})
        self.precision = "f32"


class OpenVinoInt8Runner(OpenVinoRunner):
    """NAME.int8.xml (with its .bin), the int8 model beside NAME.onnx that NAME.json's `int8.file` names."""

    name = "openvino-int8"

    @classmethod
    def model_file(cls, model: Path, info: ModelInfo) -> Path:
        entry = info.raw.get("int8")
        if not isinstance(entry, dict) or not entry.get("file"):
            raise BackendUnavailable(
                f"model {model} has no int8 version; make one with "
                f"`overfomo train --quantize {model} --data HELD-OUT-FIELDS`"
            )
        path = model.parent / str(entry["file"])
        missing = [p.name for p in (path, path.with_suffix(".bin")) if not p.is_file()]
        if missing:
            raise BackendUnavailable(
                f"the int8 model {' and '.join(missing)} that {model.with_suffix('.json').name} names is missing "
                f"beside {model}; run `overfomo train --quantize {model} --data HELD-OUT-FIELDS` again"
            )
        return path


class TorchRunner(Runner):
    name = "torch"

    def __init__(self, model: Path, info: ModelInfo, *, threads: int | None = None) -> None:
        try:
            import segmentation_models_pytorch  # noqa: F401 - the architectures need it
            import torch
        except ImportError:
            raise BackendUnavailable(
                "the torch backend needs the training extra: pip install -e '.[train]'"
            ) from None
        from companion.perception.architectures import build_model

        state_path = Path(model).with_suffix(".pt")
        if not state_path.is_file():
            raise BackendUnavailable(
                f"the torch backend needs the weights {state_path} beside the model (NAME.pt)"
            )
        if threads:
            torch.set_num_threads(threads)
        network = build_model(info.architecture)
        try:
            state = torch.load(state_path, map_location="cpu", weights_only=True)
            network.load_state_dict(state)
        except Exception as exc:  # noqa: BLE001 - torch raises many types for a bad file
            raise UserError(
                f"weights {state_path} cannot be loaded ({type(exc).__name__}); the file is corrupt or "
                f"not a {info.architecture} state_dict: re-export it"
            ) from None
        self._torch = torch
        self._network = network.eval()

    def logits(self, batch: np.ndarray) -> np.ndarray:
        with self._torch.inference_mode():
            return self._network(self._torch.from_numpy(batch)).numpy()


BACKENDS: dict[str, type[Runner]] = {
    runner.name: runner
    for runner in (
        OnnxRuntimeRunner,
        OpenVinoRunner,
        OpenVinoFp32Runner,
        OpenVinoInt8Runner,
        TorchRunner,
    )
}


def runner_class(backend: str) -> type[Runner]:
    try:
        return BACKENDS[backend]
    except KeyError:
        raise UserError(
            f"unknown inference backend {backend!r}; choose one of: {', '.join(BACKENDS)}"
        ) from None


def open_runner(model: Path, info: ModelInfo, backend: str | None, *, threads: int | None = None) -> Runner:
    """The runner for `backend`, or with None the fastest of AUTO_ORDER that runs here (see the module doc)."""
    if backend is not None:
        return runner_class(backend)(model, info, threads=threads)
    for name, next_name in zip(AUTO_ORDER, AUTO_ORDER[1:], strict=False):
        try:
            return BACKENDS[name](model, info, threads=threads)
        except BackendUnavailable as why:
            logger.warning("not using %s: %s; trying %s", name, why, next_name)
    return BACKENDS[AUTO_ORDER[-1]](model, info, threads=threads)
