"""Inference time of one 480 x 640 camera frame, per backend and route, with what each costs in accuracy.

Prints a table: median of >= 20 runs per route, and, on held-out synthetic frames (seeds never trained
on), the IoU per class and the largest cr / cl differences against onnxruntime fp32 at full resolution.
Routes: torch eager fp32, onnxruntime fp32, OpenVINO bf16 and int8 (when installed and the model has its
NAME.int8.xml), and the onboard metrics route at reduced input resolution (Segmenter.metrics with
onboard.metrics_scale).

    .venv/bin/python benchmarks/bench_inference.py [--model companion/models/default.onnx] [--runs 20]
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from companion.perception import DEFAULT_MODEL, Segmenter, frame_metrics  # noqa: E402

HELD_OUT_SEEDS = (1900, 1901)  # synthetic fields the default model never saw (training: 1000-1011)


def held_out_frames(count: int, seeds=HELD_OUT_SEEDS) -> list[tuple[np.ndarray, np.ndarray]]:
    from ground_tools.training.data import LabelledRaster
    from ground_tools.training.temperature import cut_frames
    from mission.synth import synthesize

    rasters = []
    for seed in seeds:
        image, labels, _ = synthesize(seed, 1920, 2400, 0.0139)
        rasters.append(LabelledRaster(field=str(seed), name="o", image=image, labels=labels))
    return cut_frames(rasters, max_frames=count)


def median_ms(func, frame: np.ndarray, runs: int) -> float:
    func(frame)  # warm-up: allocations, JIT, graph optimisation
    times = []
    for _ in range(runs):
        start = time.perf_counter()
        func(frame)
        times.append((time.perf_counter() - start) * 1000.0)
    return statistics.median(times)


def iou(pred: np.ndarray, truth: np.ndarray, cls: int) -> float:
    inter = np.logical_and(pred == cls, truth == cls).sum()
    union = np.logical_or(pred == cls, truth == cls).sum()
    return float(inter / union) if union else float("nan")


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--model", type=Path, default=DEFAULT_MODEL)
    parser.add_argument("--runs", type=int, default=20)
    parser.add_argument("--frames", type=int, default=12, help="held-out frames for the accuracy columns")
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--scales", default="0.5,0.75", help="reduced input resolutions to measure")
    args = parser.parse_args()

    frames = held_out_frames(args.frames)
    timing_frame = frames[len(frames) // 2][0]
    routes: list[tuple[str, Segmenter, float]] = [
        ("torch eager fp32", Segmenter.load(args.model, backend="torch", threads=args.threads), 1.0),
        ("onnxruntime fp32", Segmenter.load(args.model, threads=args.threads), 1.0),
    ]
    try:
        import openvino  # noqa: F401

        ov = Segmenter.load(args.model, backend="openvino", threads=args.threads)
        routes.append(("openvino bf16", ov, 1.0))
    except Exception as exc:  # noqa: BLE001 - optional backend; say why it is missing
        print(f"(openvino not measured: {exc})")
        ov = None
    try:
        int8 = Segmenter.load(args.model, backend="openvino-int8", threads=args.threads)
        routes.append(("openvino int8", int8, 1.0))
    except Exception as exc:  # noqa: BLE001 - no int8 model yet: `overfomo train --quantize`
        print(f"(openvino int8 not measured: {exc})")
        int8 = None
    reference = routes[1][1]
    for scale in (float(s) for s in args.scales.split(",") if s):
        routes.append((f"onnxruntime fp32 @ {scale:g}x (metrics)", reference, scale))
        if ov is not None:
            routes.append((f"openvino bf16 @ {scale:g}x (metrics)", ov, scale))
        if int8 is not None:
            routes.append((f"openvino int8 @ {scale:g}x (metrics)", int8, scale))

    ref_metrics = [frame_metrics(reference.probabilities(image)) for image, _ in frames]
    print(f"model {args.model}, {len(frames)} held-out 480 x 640 frames (synthetic seeds {HELD_OUT_SEEDS}), "
          f"{args.threads} threads, median of {args.runs} runs")
    header = f"{'route':40s} {'median ms':>9s} {'IoU crop':>8s} {'IoU weed':>8s} {'max |dcr|':>9s} {'max |dcl|':>9s}"
    print(header)
    print("-" * len(header))
    for name, segmenter, scale in routes:
        run = (lambda f, s=segmenter, k=scale: _metrics_at(s, f, k)) if scale < 1 else segmenter.probabilities
        ms = median_ms(run, timing_frame, args.runs)
        d_cr, d_cl, iou_crop, iou_weed = [], [], [], []
        for (image, labels), (cr0, cl0) in zip(frames, ref_metrics, strict=True):
            if scale < 1:
                cr, cl = _metrics_at(segmenter, image, scale)
                iou_crop_v = iou_weed_v = float("nan")
            else:
                probs = segmenter.probabilities(image)
                cr, cl = frame_metrics(probs)
                pred = probs.argmax(axis=2)
                iou_crop_v, iou_weed_v = iou(pred, labels, 1), iou(pred, labels, 2)
            d_cr.append(abs(cr - cr0))
            d_cl.append(abs(cl - cl0))
            iou_crop.append(iou_crop_v)
            iou_weed.append(iou_weed_v)
        print(f"{name:40s} {ms:9.1f} {np.nanmean(iou_crop) if scale == 1 else float('nan'):8.3f} "
              f"{np.nanmean(iou_weed) if scale == 1 else float('nan'):8.3f} {max(d_cr):9.4f} {max(d_cl):9.4f}")
    return 0


def _metrics_at(segmenter: Segmenter, image: np.ndarray, scale: float) -> tuple[float, float]:
    import cv2

    height, width = image.shape[:2]
    small = cv2.resize(image, (round(width * scale), round(height * scale)), interpolation=cv2.INTER_AREA)
    return frame_metrics(segmenter.probabilities(small))


if __name__ == "__main__":
    raise SystemExit(main())
