"""Which student network for the CPU (issue #27): the time of one 480 x 640 frame for candidate UNets,
untrained (the time does not depend on the weights), against v4's architecture in the same run.

Prints the CPU and its ISA, then per candidate its parameters and the median time a frame over --runs
rounds, interleaved (each round times every candidate once, so a busy machine slows them all alike), on
onnxruntime fp32 and on OpenVINO (bf16 where the CPU has it, else fp32: the companion's default path for a
model without an int8 twin), each on --threads threads, with the ratio to v4 on the same runtime.

    .venv/bin/python benchmarks/bench_student_candidates.py [--runs 15] [--threads 1]
"""

from __future__ import annotations

import argparse
import statistics
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from bench_inference import cpu_description

FRAME_HW = (480, 640)
CANDIDATES = {  # name: (encoder, encoder depth, decoder channels)
    "v4: efficientnet-b1, (256, 128, 64, 32, 16)": ("efficientnet-b1", 5, (256, 128, 64, 32, 16)),
    "efficientnet-b0, (64, 32, 16, 16, 8)": ("efficientnet-b0", 5, (64, 32, 16, 16, 8)),
    "mobilenet_v2, (64, 32, 16, 16, 8)": ("mobilenet_v2", 5, (64, 32, 16, 16, 8)),
    "mobilenet_v2, (32, 16, 16, 8, 8)": ("mobilenet_v2", 5, (32, 16, 16, 8, 8)),
    "mobilenet_v2 depth 4, (64, 32, 16, 8)": ("mobilenet_v2", 4, (64, 32, 16, 8)),
    "resnet18, (64, 32, 16, 16, 8)": ("resnet18", 5, (64, 32, 16, 16, 8)),
}


def export(name: str, spec, folder: Path) -> tuple[Path, int]:
    import segmentation_models_pytorch as smp
    import torch

    encoder, depth, decoder = spec
    model = smp.Unet(encoder, encoder_weights=None, encoder_depth=depth, decoder_channels=decoder, classes=3)
    model.eval()
    path = folder / f"{len(list(folder.iterdir()))}.onnx"
    with torch.no_grad():
        torch.onnx.export(
            model,
            torch.zeros(1, 3, *FRAME_HW),
            str(path),
            input_names=["image"],
            output_names=["logits"],
            opset_version=17,
            dynamo=False,
        )
    return path, sum(p.numel() for p in model.parameters())


def sessions(path: Path, threads: int) -> dict:
    import onnxruntime as ort
    import openvino as ov

    options = ort.SessionOptions()
    options.intra_op_num_threads = threads
    options.inter_op_num_threads = 1
    ort_session = ort.InferenceSession(str(path), options, providers=["CPUExecutionProvider"])
    core = ov.Core()
    compiled = core.compile_model(
        str(path), "CPU", {"PERFORMANCE_HINT": "LATENCY", "INFERENCE_NUM_THREADS": threads}
    )
    request = compiled.create_infer_request()
    precision = compiled.get_property("INFERENCE_PRECISION_HINT").get_type_name()  # bf16 or f32
    return {
        "onnxruntime fp32": lambda x: ort_session.run(None, {"image": x}),
        f"openvino {precision}": lambda x: request.infer({0: x}),
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=15)
    parser.add_argument("--threads", type=int, default=1)
    args = parser.parse_args()
    cpu, isa = cpu_description()
    print(f"CPU: {cpu} ({isa})")
    frame = np.random.default_rng(0).random((1, 3, *FRAME_HW), dtype=np.float32)
    with tempfile.TemporaryDirectory() as tmp:
        built = {}
        for name, spec in CANDIDATES.items():
            path, params = export(name, spec, Path(tmp))
            built[name] = (params, sessions(path, args.threads))
            for run in built[name][1].values():
                run(frame)  # compile, warm up
        times = {(name, rt): [] for name, (_, runs) in built.items() for rt in runs}
        for _ in range(args.runs):
            for name, (_, runs) in built.items():
                for runtime, run in runs.items():
                    started = time.perf_counter()
                    run(frame)
                    times[(name, runtime)].append(time.perf_counter() - started)
    runtimes = list(next(iter(built.values()))[1])
    v4 = next(iter(built))
    print(f"\n{args.threads} thread(s), median of {args.runs} interleaved rounds, 480 x 640 frame\n")
    print("| network | parameters | " + " | ".join(f"{rt} (ms, x v4)" for rt in runtimes) + " |")
    print("| --- | --- |" + " --- |" * len(runtimes))
    for name, (params, _) in built.items():
        cells = []
        for runtime in runtimes:
            ms = 1000 * statistics.median(times[(name, runtime)])
            base = 1000 * statistics.median(times[(v4, runtime)])
            cells.append(f"{ms:.0f} ({base / ms:.2f}x)")
        print(f"| {name} | {params / 1e6:.2f} M | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
