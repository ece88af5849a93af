"""Inference time of one 480 x 640 camera frame, per backend and route, with what each costs in accuracy.

Prints the CPU and its ISA (AMX / AVX-512 / AVX2, from /proc/cpuinfo), then one table from one run: the
median time of `Segmenter.metrics` (what the companion runs every frame: frame in, cr and cl out) over
--runs frames for torch eager fp32, onnxruntime fp32, OpenVINO (bf16 where the CPU has it, else fp32),
OpenVINO int8 (the model's NAME.int8.xml) unfused and fused, int8 with pinned threads, and the default path
(`load_segmenter(model)`: the backend it picks on this host). Against onnxruntime fp32 on held-out frames
(synthetic seeds no model trained on): the IoU per class of the argmax against the labels and its change
in points, and the largest |cr| and |cl| differences.

    taskset -c 1 .venv/bin/python benchmarks/bench_inference.py [--model companion/models/default.onnx]
        [--runs 20] [--frames 4] [--threads N] [--parts] [--against MODEL]

--against MODEL also times MODEL's default path and this model's in turn on the same frames, and prints the
ratio (issue #27's target: a student's default path 3x v4's). --parts adds where the time goes: OpenVINO's own per-layer counters for the fp32 graph (one static 480 x 640
graph, the latency hint), summed over the encoder, each decoder block and the segmentation head, and by
layer type.
"""

from __future__ import annotations

import argparse
import collections
import os
import re
import statistics
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from companion.perception.model_info import read_model_info
from companion.perception.runtimes import BackendUnavailable, OpenVinoInt8Runner
from companion.perception.segmenter import DEFAULT_MODEL, Segmenter, frame_metrics, load_segmenter

HELD_OUT_SEED = 1900  # synthetic seeds from here on were never trained on (training: 1000-1011)
CAMERA_GSD_M = 0.0139
FRAME_HW = (480, 640)


def cpu_description() -> tuple[str, str]:
    """(model name, the widest vector ISA) from /proc/cpuinfo."""
    model, flags = "unknown CPU", set()
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            key, _, value = line.partition(":")
            if key.strip() == "model name" and model == "unknown CPU":
                model = value.strip()
            elif key.strip() == "flags" and not flags:
                flags = set(value.split())
    except OSError:
        pass
    if {"amx_tile", "amx_bf16"} <= flags:
        isa = "AMX (bf16, int8) + AVX-512"
    elif "avx512f" in flags:
        isa = (
            "AVX-512"
            + (" with VNNI" if "avx512_vnni" in flags else "")
            + (" and BF16" if "avx512_bf16" in flags else "")
        )
    elif "avx2" in flags:
        isa = "AVX2"
    else:
        isa = "no AVX2"
    return model, isa


def held_out_frames(count: int) -> list[tuple[np.ndarray, np.ndarray]]:
    from mission.synth import synthesize

    height, width = FRAME_HW
    return [synthesize(HELD_OUT_SEED + i, width, height, CAMERA_GSD_M)[:2] for i in range(count)]


def median_ms(func, frames: list[np.ndarray], runs: int) -> float:
    func(frames[0])  # warm-up: graph compilation, allocations
    times = []
    for i in range(runs):
        frame = frames[i % len(frames)]
        start = time.perf_counter()
        func(frame)
        times.append((time.perf_counter() - start) * 1000.0)
    return statistics.median(times)


def iou(pred: np.ndarray, truth: np.ndarray, cls: int) -> float:
    union = np.logical_or(pred == cls, truth == cls).sum()
    return float(np.logical_and(pred == cls, truth == cls).sum() / union) if union else float("nan")


ROUTE_KEYS = ("ort", "default", "int8-unfused", "int8", "int8-pinned", "openvino", "torch")


def routes(
    model: Path, threads: int, keys: set[str]
) -> tuple[list[tuple[str, Segmenter, object]], list[str]]:
    """(name, segmenter, per-frame function) for every route asked for that runs here, and why the others do
    not. onnxruntime fp32 always runs first: the others are measured against it."""
    out, missing = [], []

    def add(key, name, make, run=lambda s: s.metrics):
        if key != "ort" and key not in keys:
            return
        try:
            segmenter = make()
        except BackendUnavailable as why:
            missing.append(f"{name}: {why}")
            return
        precision = getattr(segmenter.runner, "precision", "")
        out.append((name.format(precision=precision), segmenter, run(segmenter)))

    def pinned():
        info = read_model_info(model)
        runner = OpenVinoInt8Runner(model, info, threads=threads, properties={"ENABLE_CPU_PINNING": True})
        return Segmenter(path=model, info=info, runner=runner)

    # the reference and the default path first, torch eager (the slowest) last
    add("ort", "onnxruntime fp32", lambda: Segmenter.load(model, "onnxruntime", threads=threads))
    add("default", "default path", lambda: load_segmenter(model, threads=threads))
    add(
        "int8-unfused",
        "openvino int8, unfused",
        lambda: Segmenter.load(model, "openvino-int8", threads=threads),
        lambda s: lambda frame: frame_metrics(s.probabilities(frame)),
    )
    add("int8", "openvino int8, fused", lambda: Segmenter.load(model, "openvino-int8", threads=threads))
    add("int8-pinned", "openvino int8, fused, pinned threads", pinned)
    add("openvino", "openvino {precision}, fused", lambda: Segmenter.load(model, "openvino", threads=threads))
    add("torch", "torch eager fp32", lambda: Segmenter.load(model, "torch", threads=threads))
    return out, missing


def time_by_part(model: Path, threads: int, runs: int = 5) -> tuple[float, dict, dict]:
    """(ms a frame, ms by network part, ms by layer type) from OpenVINO's per-layer counters, fp32 graph."""
    import openvino as ov

    core = ov.Core()
    network = core.read_model(str(model))
    network.reshape([1, 3, *FRAME_HW])
    properties = {"PERF_COUNT": "YES", "PERFORMANCE_HINT": "LATENCY", "INFERENCE_NUM_THREADS": threads}
    properties["INFERENCE_PRECISION_HINT"] = "f32"
    request = core.compile_model(network, "CPU", properties).create_infer_request()
    batch = np.random.default_rng(0).random((1, 3, *FRAME_HW), dtype=np.float32)
    for _ in range(2):
        request.infer({0: batch})
    started = time.perf_counter()
    for _ in range(runs):
        request.infer({0: batch})
    frame_ms = 1000 * (time.perf_counter() - started) / runs
    by_part, by_type = collections.Counter(), collections.Counter()
    for layer in request.get_profiling_info():  # the last inference's counters
        ms = layer.real_time.total_seconds() * 1000
        block = re.search(r"decoder.*?blocks[./](\d+)", layer.node_name)
        if block:
            part = f"decoder block {block.group(1)}"
        else:
            part = next((p for p in ("encoder", "segmentation_head") if p in layer.node_name), "other")
        by_part[part] += ms
        by_type[layer.node_type] += ms
    return frame_ms, dict(by_part), dict(by_type)


def print_parts(model: Path, threads: int) -> None:
    frame_ms, by_part, by_type = time_by_part(model, threads)
    total = sum(by_part.values()) or 1.0
    print(f"\nwhere the time goes (OpenVINO fp32, {threads} thread(s)): {frame_ms:.1f} ms a frame")
    for part, ms in sorted(by_part.items(), key=lambda kv: -kv[1]):
        print(f"  {part:24s} {ms:8.1f} ms {100 * ms / total:5.1f} %")
    print(
        "  by layer type: "
        + ", ".join(f"{k} {v:.0f} ms" for k, v in sorted(by_type.items(), key=lambda kv: -kv[1])[:6])
    )


def main() -> int:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--model", type=Path, default=DEFAULT_MODEL)
    parser.add_argument("--runs", type=int, default=20, help="timed frames per route (median)")
    parser.add_argument("--frames", type=int, default=4, help="held-out frames for the accuracy columns")
    parser.add_argument(
        "--routes",
        default=",".join(ROUTE_KEYS),
        help=f"comma-separated, of {', '.join(ROUTE_KEYS)} (default: all; ort always runs)",
    )
    parser.add_argument(
        "--threads",
        type=int,
        default=len(os.sched_getaffinity(0)),
        help="inference threads (default: the CPUs this process may run on)",
    )
    parser.add_argument("--parts", action="store_true", help="also print the time by network part (OpenVINO)")
    parser.add_argument(
        "--against",
        type=Path,
        metavar="MODEL",
        help="also time MODEL's default path and this model's, frame by frame in turn, and print the ratio "
        "(e.g. a student against companion/models/default.onnx)",
    )
    args = parser.parse_args()

    cpu, isa = cpu_description()
    print(f"CPU: {cpu}; ISA: {isa}; {len(os.sched_getaffinity(0))} CPU(s) usable, {args.threads} thread(s)")
    frames = held_out_frames(args.frames)
    images = [image for image, _ in frames]
    keys = {key.strip() for key in args.routes.split(",") if key.strip()}
    if keys - set(ROUTE_KEYS):
        parser.error(
            f"unknown route(s) {', '.join(sorted(keys - set(ROUTE_KEYS)))}; choose from {', '.join(ROUTE_KEYS)}"
        )
    table, missing = routes(args.model, args.threads, keys)
    for line in missing:
        print(f"(not measured: {line})")
    reference = next(s for name, s, _ in table if name == "onnxruntime fp32")
    ref_preds = [reference.probabilities(image).argmax(axis=2) for image in images]
    ref_metrics = [reference.metrics(image) for image in images]
    ref_iou = [
        np.mean([iou(p, labels, c) for p, (_, labels) in zip(ref_preds, frames, strict=True)]) for c in (1, 2)
    ]
    default = next((s for name, s, _ in table if name == "default path"), None)
    print(
        f"model {args.model}; default path: {default.backend if default else 'not measured'}; median of {args.runs} frames of "
        f"{FRAME_HW[0]} x {FRAME_HW[1]}; accuracy on {len(frames)} held-out frames (synthetic seeds "
        f"{HELD_OUT_SEED}-{HELD_OUT_SEED + len(frames) - 1}) against onnxruntime fp32"
    )
    header = (
        f"{'route':38s} {'median ms':>9s} {'x ort':>6s} {'IoU crop':>8s} {'IoU weed':>8s} {'dIoU pt':>7s} "
        f"{'max|dcr|':>8s} {'max|dcl|':>8s}"
    )
    print(header)
    print("-" * len(header))
    timings = {}
    for name, segmenter, run in table:
        ms = timings[name] = median_ms(run, images, args.runs)
        preds = [segmenter.probabilities(image).argmax(axis=2) for image in images]
        crop, weed = (
            np.mean([iou(p, labels, c) for p, (_, labels) in zip(preds, frames, strict=True)]) for c in (1, 2)
        )
        d_iou = 100 * max(abs(crop - ref_iou[0]), abs(weed - ref_iou[1]))
        metrics = [run(image) for image in images]
        d_cr = max(abs(m[0] - r[0]) for m, r in zip(metrics, ref_metrics, strict=True))
        d_cl = max(abs(m[1] - r[1]) for m, r in zip(metrics, ref_metrics, strict=True))
        speedup = timings.get("onnxruntime fp32", ms) / ms
        print(
            f"{name:38s} {ms:9.1f} {speedup:6.2f} {crop:8.3f} {weed:8.3f} {d_iou:7.2f} {d_cr:8.4f} {d_cl:8.4f}",
            flush=True,
        )
    if "default path" in timings:
        print(
            f"default path ({default.backend}): {timings['onnxruntime fp32'] / timings['default path']:.2f}x "
            "as fast as onnxruntime fp32 in this run"
        )
    if args.parts:
        print_parts(args.model, args.threads)
    if args.against is not None:
        print_against(args.model, args.against, images, args.runs, args.threads)
    return 0


def print_against(model: Path, baseline: Path, images: list[np.ndarray], runs: int, threads: int) -> None:
    """Both models' default paths timed in turn on the same frames (a busy machine slows both alike)."""
    mine, theirs = load_segmenter(model, threads=threads), load_segmenter(baseline, threads=threads)
    times: dict[str, list[float]] = {"mine": [], "theirs": []}
    for run in range(runs):
        image = images[run % len(images)]
        for name, segmenter in (("mine", mine), ("theirs", theirs)):
            started = time.perf_counter()
            segmenter.metrics(image)
            times[name].append(time.perf_counter() - started)
    ms_mine, ms_theirs = (1000 * statistics.median(times[k]) for k in ("mine", "theirs"))
    print(
        f"default paths in turn, median of {runs} frames: {model} ({mine.backend}) {ms_mine:.1f} ms, "
        f"{baseline} ({theirs.backend}) {ms_theirs:.1f} ms: {ms_theirs / ms_mine:.2f}x as fast"
    )


if __name__ == "__main__":
    raise SystemExit(main())
