"""The default model's numbers, as docs/model.md quotes them (issue 4, "Must show").

On held-out synthetic frames (480 x 640, camera GSD; seeds the model never trained on):
- IoU crop / weed without blur;
- mean cl (and IoU) against vertical blur of 1, 3, 5, 7, 9, 11 px, before and after temperature scaling;
- the expected calibration error before and after (pixels pooled over all blur lengths);
- the law's cl key points calibrated to the model (ground_tools.calibration.calibrate_key_points) for each
  nominal speed, and G on a typical vegetated frame blurred as at nominal + q and nominal - q.

    .venv/bin/python scripts/report_model.py [--model companion/models/default.onnx] [--frames 16]
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from companion.perception import DEFAULT_MODEL, Segmenter, frame_metrics, softmax_hwc  # noqa: E402
from companion.speed_law import KeyPoints, g_value  # noqa: E402
from ground_tools.calibration import (  # noqa: E402
    band_edge_g,
    calibrate_key_points,
    calibration_speeds,
    expected_calibration_error,
)
from mission.motion_blur import blur_length_px, motion_blur  # noqa: E402

REPORT_SEEDS = (1900, 1901)  # held out: training used 1000-1011, the temperature fit 1950-1951
BLUR_TABLE_PX = (1, 3, 5, 7, 9, 11)


def held_out_frames(seeds, count: int):
    from ground_tools.training.data import LabelledRaster
    from ground_tools.training.temperature import cut_frames
    from mission.synth import synthesize

    rasters = []
    for seed in seeds:
        image, labels, _ = synthesize(seed, 1920, 2400, 0.0139)  # 26.7 x 33.4 m at the camera's GSD
        rasters.append(LabelledRaster(field=f"synthetic-{seed}", name="orthomosaic", image=image, labels=labels))
    return cut_frames(rasters, max_frames=count)


class LogitCache:
    """Logits per (frame, blur length), computed once (at the model's onboard metrics resolution too)."""

    def __init__(self, segmenter: Segmenter, frames):
        self.segmenter, self.frames, self._full, self._small = segmenter, frames, {}, {}

    def full(self, index: int, length: float) -> np.ndarray:
        key = (index, round(float(length), 6))
        if key not in self._full:
            self._full[key] = self.segmenter.logits(motion_blur(self.frames[index][0], length))
        return self._full[key]

    def onboard(self, index: int, length: float) -> np.ndarray:
        """Logits of the frame as Segmenter.metrics sees it (reduced resolution when the model says so)."""
        scale = self.segmenter.info.metrics_scale
        if scale >= 1.0:
            return self.full(index, length)
        import cv2

        key = (index, round(float(length), 6))
        if key not in self._small:
            image = motion_blur(self.frames[index][0], length)
            height, width = image.shape[:2]
            small = cv2.resize(image, (round(width * scale), round(height * scale)), interpolation=cv2.INTER_AREA)
            self._small[key] = self.segmenter.logits(small)
        return self._small[key]


def iou(pred: np.ndarray, truth: np.ndarray, cls: int) -> tuple[int, int]:
    return int(np.logical_and(pred == cls, truth == cls).sum()), int(np.logical_or(pred == cls, truth == cls).sum())


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--model", type=Path, default=DEFAULT_MODEL)
    parser.add_argument("--frames", type=int, default=16)
    parser.add_argument("--nominals", default="3,4,5", help="nominal speeds to calibrate the law at (q = 1)")
    parser.add_argument("--q", type=float, default=1.0)
    parser.add_argument("--json", type=Path, help="also write the numbers to this JSON file")
    args = parser.parse_args()

    segmenter = Segmenter.load(args.model)
    temperature = segmenter.temperature
    frames = held_out_frames(REPORT_SEEDS, args.frames)
    cache = LogitCache(segmenter, frames)
    report: dict = {"model": str(args.model), "temperature": temperature, "frames": len(frames),
                    "seeds": list(REPORT_SEEDS), "metrics_scale": segmenter.info.metrics_scale}
    print(f"model {args.model}: temperature {temperature:.4f}, {len(frames)} held-out 480 x 640 frames "
          f"(synthetic seeds {REPORT_SEEDS}), onboard metrics at {segmenter.info.metrics_scale:g}x resolution")

    # IoU and cl against blur, before (T = 1) and after temperature scaling; ECE over everything.
    rows, probs_before, probs_after, labels_all = [], [], [], []
    rng = np.random.default_rng(0)
    for length in BLUR_TABLE_PX:
        inter, union = np.zeros(3), np.zeros(3)
        cl_before, cl_after = [], []
        for index, (_, labels) in enumerate(frames):
            logits = cache.full(index, length)
            p1, pt = softmax_hwc(logits, 1.0), softmax_hwc(logits, temperature)
            pred = pt.argmax(axis=2)
            for cls in (1, 2):
                i, u = iou(pred, labels, cls)
                inter[cls] += i
                union[cls] += u
            onboard = cache.onboard(index, length)
            cl_before.append(frame_metrics(softmax_hwc(onboard, 1.0))[1])
            cl_after.append(frame_metrics(softmax_hwc(onboard, temperature))[1])
            pick = rng.choice(labels.size, size=3000, replace=False)
            probs_before.append(p1.reshape(-1, 3)[pick])
            probs_after.append(pt.reshape(-1, 3)[pick])
            labels_all.append(labels.reshape(-1)[pick])
        rows.append({"blur_px": length, "iou_crop": inter[1] / max(union[1], 1), "iou_weed": inter[2] / max(union[2], 1),
                     "cl_before": float(np.mean(cl_before)), "cl_after": float(np.mean(cl_after)),
                     "frames_cl_after": cl_after})
    labels_cat = np.concatenate(labels_all)
    ece_before = expected_calibration_error(np.concatenate(probs_before), labels_cat, class_axis=1)
    ece_after = expected_calibration_error(np.concatenate(probs_after), labels_cat, class_axis=1)
    print(f"\nwithout blur: IoU crop {rows[0]['iou_crop']:.3f}, weed {rows[0]['iou_weed']:.3f}")
    print("\n| blur (px) | " + " | ".join(str(r["blur_px"]) for r in rows) + " |")
    print("| --- |" + " --- |" * len(rows))
    print("| IoU crop | " + " | ".join(f"{r['iou_crop']:.3f}" for r in rows) + " |")
    print("| IoU weed | " + " | ".join(f"{r['iou_weed']:.3f}" for r in rows) + " |")
    print("| mean cl, T = 1 | " + " | ".join(f"{r['cl_before']:.4f}" for r in rows) + " |")
    print(f"| mean cl, T = {temperature:.3f} | " + " | ".join(f"{r['cl_after']:.4f}" for r in rows) + " |")
    falls_before = all(a["cl_before"] > b["cl_before"] for a, b in zip(rows[:5], rows[1:5], strict=False))
    falls_after = all(a["cl_after"] > b["cl_after"] for a, b in zip(rows[:5], rows[1:5], strict=False))
    per_frame = np.array([r["frames_cl_after"] for r in rows[:5]])  # blur 1..9 px
    share = float(np.mean(np.all(np.diff(per_frame, axis=0) < 0, axis=0)))
    print(f"\nmean cl falls through 1, 3, 5, 7, 9 px: before {falls_before}, after {falls_after}; "
          f"per frame (after): {share:.0%} of frames")
    print(f"ECE (15 bins, pixels pooled over blur 1-11 px): before {ece_before:.4f}, after {ece_after:.4f}")
    report.update(blur_table=[{k: v for k, v in r.items() if k != "frames_cl_after"} for r in rows],
                  ece_before=ece_before, ece_after=ece_after, cl_falls_before=falls_before,
                  cl_falls_after=falls_after, frames_where_cl_falls=share)

    # The calibrated law at each nominal speed, and G on a typical vegetated frame at nominal -/+ q: the
    # vegetated frame (cr >= 0.15) whose cl across the calibration speeds lies nearest the mean cl.
    def onboard_metrics(index: int, speed: float) -> tuple[float, float]:
        return frame_metrics(softmax_hwc(cache.onboard(index, blur_length_px(speed)), temperature))

    covers = [onboard_metrics(i, 2.0)[0] for i in range(len(frames))]
    vegetated = [i for i, cr in enumerate(covers) if cr >= 0.15] or list(range(len(frames)))
    report["law"] = []
    print("\n| nominal | key points cl (lo, mid, hi) | w1 half-width | typical frame (cr) | G at nominal + q | "
          "G at nominal - q | G, mean-cl frame at cr 0.25: + q, - q | paper law on the typical frame: + q, - q | "
          "key points from vegetated frames: cl (lo, mid, hi); G on the typical frame at + q, - q |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for nominal in (float(v) for v in args.nominals.split(",")):
        speeds = calibration_speeds(nominal, args.q)
        cl_table = np.array([[onboard_metrics(i, v)[1] for v in speeds] for i in range(len(frames))])
        # Calibrated as `overfomo calibrate-law` does (all frames), and on the vegetated frames alone.
        veg_mean = cl_table[vegetated].mean(axis=0)
        cl_by_speed = {v: float(c) for v, c in zip(speeds, cl_table.mean(axis=0), strict=True)}
        cl_by_speed_veg = {v: float(c) for v, c in zip(speeds, veg_mean, strict=True)}
        key_points = calibrate_key_points(cl_by_speed, nominal=nominal, q=args.q)
        typical = min(vegetated, key=lambda i: float(np.abs(cl_table[i] - veg_mean).sum()))
        try:
            veg_points = calibrate_key_points(cl_by_speed_veg, nominal=nominal, q=args.q)
        except Exception as exc:  # noqa: BLE001 - report why, keep the rest of the table
            veg_points, veg_error = None, str(exc)
        g = {}
        for name, speed in (("fast", nominal + args.q), ("slow", nominal - args.q)):
            cr, cl = onboard_metrics(typical, speed)
            g[name] = (g_value(cr, cl, key_points), g_value(cr, cl, KeyPoints.paper()), cr, cl,
                       g_value(cr, cl, veg_points) if veg_points else float("nan"))
        edge = band_edge_g(key_points, cl_by_speed, nominal=nominal, q=args.q)
        print(f"| {nominal:g} m/s | {', '.join(f'{v:.4f}' for v in key_points.cl_points)} | "
              f"{key_points.w1_half_width:.4f} | #{typical} ({covers[typical]:.2f}) | {g['fast'][0]:+.3f} | "
              f"{g['slow'][0]:+.3f} | {edge['fast']:+.3f}, {edge['slow']:+.3f} | "
              f"{g['fast'][1]:+.3f}, {g['slow'][1]:+.3f} | "
              + (f"{', '.join(f'{v:.4f}' for v in veg_points.cl_points)}; {g['fast'][4]:+.3f}, {g['slow'][4]:+.3f} |"
                 if veg_points else f"not calibratable: {veg_error} |"))
        report["law"].append({"nominal": nominal, "q": args.q, "cl_by_speed": cl_by_speed,
                              "key_points": key_points.as_dict(), "typical_frame": typical,
                              "G_fast": g["fast"][0], "G_slow": g["slow"][0], "band_edge_G": edge,
                              "G_fast_paper": g["fast"][1], "G_slow_paper": g["slow"][1],
                              "frame_fast": g["fast"][2:4], "frame_slow": g["slow"][2:4],
                              "vegetated_cl_by_speed": cl_by_speed_veg,
                              "vegetated_key_points": veg_points.as_dict() if veg_points else None,
                              "G_fast_vegetated_points": g["fast"][4], "G_slow_vegetated_points": g["slow"][4]})
    if args.json:
        args.json.write_text(json.dumps(report, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
