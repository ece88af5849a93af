"""The default model's numbers, as docs/model.md quotes them (issue 4, "Must show").

On held-out synthetic frames (480 x 640, rendered at the camera's GSD from 1 cm fields; seeds the model
never trained on and never validated on):
- IoU crop / weed without blur, and where the weed IoU is lost: the share of weed pixels in structures under
  3 px wide, how many of them and of the wider ones are found, and the IoU with a 1-px tolerance;
- mean cl (and IoU) against vertical blur of 1, 3, 5, 7, 9, 11 px, before and after temperature scaling;
- the expected calibration error before and after (pixels pooled over all blur lengths);
- the law's cl key points calibrated to the model as `overfomo calibrate-law` fits them (frames with cr >=
  --min-cr) for each nominal speed, and G on a typical vegetated frame blurred as at nominal + q and - q.

    .venv/bin/python scripts/report_model.py [--model companion/models/default.onnx] [--frames 16]
"""

from __future__ import annotations

import argparse
import json
import sys
from dataclasses import asdict
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from companion.law.g_law import KeyPoints, g_value
from companion.perception.segmenter import DEFAULT_MODEL, Segmenter, frame_metrics, softmax_hwc
from ground_tools.calibration.key_points import calibrate_key_points
from ground_tools.calibration.law import DEFAULT_MIN_CR
from ground_tools.calibration.probabilities import expected_calibration_error
from ground_tools.calibration.speed_sweep import calibration_speeds
from ground_tools.scoring.metrics import ThinClassCounts, thin_class_counts
from mission.motion_blur import blur_length_px, motion_blur

REPORT_SEEDS = (1920, 1921)  # never used: training 1000-1015, validation 1900-1901, temperature 1950-1951
BLUR_TABLE_PX = (1, 3, 5, 7, 9, 11)


def held_out_frames(seeds, count: int):
    """480 x 640 frames as the camera renders them: fields drawn at 1 cm (what flights fly over), reduced
    to the camera's GSD by the camera emulator's own reduction, labels by its resolution rule."""
    from ground_tools.training.data import synthetic_camera_raster
    from ground_tools.training.temperature import cut_frames

    rasters = [synthetic_camera_raster(seed, (20.0, 30.0)) for seed in seeds]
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
            small = cv2.resize(
                image, (round(width * scale), round(height * scale)), interpolation=cv2.INTER_AREA
            )
            self._small[key] = self.segmenter.logits(small)
        return self._small[key]


def iou(pred: np.ndarray, truth: np.ndarray, cls: int) -> tuple[int, int]:
    return int(np.logical_and(pred == cls, truth == cls).sum()), int(
        np.logical_or(pred == cls, truth == cls).sum()
    )


def main() -> int:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--model", type=Path, default=DEFAULT_MODEL)
    parser.add_argument("--frames", type=int, default=16)
    parser.add_argument("--nominals", default="3,4,5", help="nominal speeds to calibrate the law at (q = 1)")
    parser.add_argument("--q", type=float, default=1.0)
    parser.add_argument(
        "--min-cr",
        type=float,
        default=DEFAULT_MIN_CR,
        help=f"calibrate the law on frames with at least this cr, as calibrate-law (default {DEFAULT_MIN_CR:g})",
    )
    parser.add_argument("--json", type=Path, help="also write the numbers to this JSON file")
    args = parser.parse_args()

    segmenter = Segmenter.load(args.model)
    temperature = segmenter.temperature
    frames = held_out_frames(REPORT_SEEDS, args.frames)
    cache = LogitCache(segmenter, frames)
    report: dict = {
        "model": str(args.model),
        "temperature": temperature,
        "frames": len(frames),
        "seeds": list(REPORT_SEEDS),
        "metrics_scale": segmenter.info.metrics_scale,
    }
    print(
        f"model {args.model}: temperature {temperature:.4f}, {len(frames)} held-out 480 x 640 frames "
        f"(synthetic seeds {REPORT_SEEDS}), onboard metrics at {segmenter.info.metrics_scale:g}x resolution"
    )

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
        rows.append(
            {
                "blur_px": length,
                "iou_crop": inter[1] / max(union[1], 1),
                "iou_weed": inter[2] / max(union[2], 1),
                "cl_before": float(np.mean(cl_before)),
                "cl_after": float(np.mean(cl_after)),
                "frames_cl_after": cl_after,
            }
        )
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
    print(
        f"\nmean cl falls through 1, 3, 5, 7, 9 px: before {falls_before}, after {falls_after}; "
        f"per frame (after): {share:.0%} of frames"
    )
    print(f"ECE (15 bins, pixels pooled over blur 1-11 px): before {ece_before:.4f}, after {ece_after:.4f}")
    # Where the weed IoU is lost, without blur: thin structures and boundaries a pixel off (a camera pixel's
    # label is its majority class, so a blade's edge falls within a pixel either way).
    weed = sum(
        (
            thin_class_counts(cache.full(i, 1.0).argmax(axis=0), labels, 2)
            for i, (_, labels) in enumerate(frames)
        ),
        start=ThinClassCounts(0, 0, 0, 0, 0, 0, 0, 0),
    )
    wide = weed.truth - weed.thin
    print(
        f"weed without blur: {weed.thin / weed.truth:.0%} of the weed pixels lie in structures under 3 px wide "
        f"(found {weed.thin_found / weed.thin:.3f} of them, {weed.wide_found / max(wide, 1):.3f} of the wider); "
        f"{weed.false_calls_next_to_truth / max(weed.false_calls, 1):.0%} of the false weed calls touch a weed "
        f"pixel; IoU {weed.iou:.3f} strict, {weed.iou_within_1px:.3f} with a 1-px tolerance"
    )
    report["weed_anatomy_sharp"] = {**asdict(weed), "iou": weed.iou, "iou_within_1px": weed.iou_within_1px}
    report.update(
        blur_table=[{k: v for k, v in r.items() if k != "frames_cl_after"} for r in rows],
        ece_before=ece_before,
        ece_after=ece_after,
        cl_falls_before=falls_before,
        cl_falls_after=falls_after,
        frames_where_cl_falls=share,
    )

    # The calibrated law at each nominal speed, and G on a typical vegetated frame at nominal -/+ q. Key points
    # as `overfomo calibrate-law` fits them (the vegetated frames: cr >= --min-cr at nominal - q) and, for
    # comparison, from every frame (what the first shipped model's calibration did). The typical frame is
    # the vegetated frame whose cl across the calibration speeds lies nearest their mean; the share of
    # vegetated frames with G < 0 at + q and G > 0 at - q says how far that typical frame speaks for the rest.
    def onboard_metrics(index: int, speed: float) -> tuple[float, float]:
        return frame_metrics(softmax_hwc(cache.onboard(index, blur_length_px(speed)), temperature))

    report["law"] = []
    print(
        f"\n| nominal | key points cl (lo, mid, hi), frames cr >= {args.min_cr:g} | w1 half-width | typical frame (cr) "
        "| G at nominal + q | G at nominal - q | vegetated frames with both signs right | paper law on the typical "
        "frame: + q, - q | key points from all frames: cl (lo, mid, hi); G on the typical frame at + q, - q |"
    )
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    print("(cl across frames varies more with what they show than with blur: see `cl_spread` in --json)")
    for nominal in (float(v) for v in args.nominals.split(",")):
        speeds = calibration_speeds(nominal, args.q)
        table = [[onboard_metrics(i, v) for v in speeds] for i in range(len(frames))]
        cr_table = np.array([[m[0] for m in row] for row in table])
        cl_table = np.array([[m[1] for m in row] for row in table])
        vegetated = calibrated = cr_table[:, 0] >= args.min_cr
        if not calibrated.any():
            print(f"| {nominal:g} m/s | no frame has cr >= {args.min_cr:g} |")
            continue
        cl_by_speed = {v: float(c) for v, c in zip(speeds, cl_table[calibrated].mean(axis=0), strict=True)}
        cl_by_speed_all = {v: float(c) for v, c in zip(speeds, cl_table.mean(axis=0), strict=True)}
        veg_mean = cl_table[vegetated].mean(axis=0)
        typical = min(np.flatnonzero(vegetated), key=lambda i: float(np.abs(cl_table[i] - veg_mean).sum()))
        fits = {}
        for name, by_speed in (("calibrated", cl_by_speed), ("all", cl_by_speed_all)):
            try:
                fits[name] = calibrate_key_points(by_speed, nominal=nominal, q=args.q)
            except Exception as exc:  # noqa: BLE001 - report why, keep the rest of the table
                fits[name] = str(exc)
        g = {}
        for side, column in (("fast", len(speeds) - 1), ("slow", 0)):
            cr, cl = float(cr_table[typical, column]), float(cl_table[typical, column])
            g[side] = {
                name: g_value(cr, cl, kp) if isinstance(kp, KeyPoints) else float("nan")
                for name, kp in (*fits.items(), ("paper", KeyPoints.paper()))
            }
            g[side]["frame"] = (cr, cl)
        key_points, all_points = fits["calibrated"], fits["all"]
        right_signs = [
            isinstance(key_points, KeyPoints)
            and g_value(cr_table[i, -1], cl_table[i, -1], key_points)
            < 0
            < g_value(cr_table[i, 0], cl_table[i, 0], key_points)
            for i in np.flatnonzero(vegetated)
        ]
        if isinstance(key_points, KeyPoints):
            head = f"{', '.join(f'{v:.4f}' for v in key_points.cl_points)} | {key_points.w1_half_width:.4f}"
        else:
            head = f"not calibratable: {key_points} | -"
        tail = (
            f"{', '.join(f'{v:.4f}' for v in all_points.cl_points)}; {g['fast']['all']:+.3f}, {g['slow']['all']:+.3f}"
            if isinstance(all_points, KeyPoints)
            else f"not calibratable: {all_points}"
        )
        print(
            f"| {nominal:g} m/s | {head} | #{typical} ({cr_table[typical, 0]:.2f}) | {g['fast']['calibrated']:+.3f} | "
            f"{g['slow']['calibrated']:+.3f} | {sum(right_signs)} of {len(right_signs)} | "
            f"{g['fast']['paper']:+.3f}, {g['slow']['paper']:+.3f} | {tail} |"
        )
        report["law"].append(
            {
                "nominal": nominal,
                "q": args.q,
                "min_cr": args.min_cr,
                "frames_calibrated": int(calibrated.sum()),
                "cl_by_speed": cl_by_speed,
                "cl_by_speed_all_frames": cl_by_speed_all,
                "key_points": key_points.as_dict() if isinstance(key_points, KeyPoints) else key_points,
                "key_points_all_frames": all_points.as_dict()
                if isinstance(all_points, KeyPoints)
                else all_points,
                "typical_frame": int(typical),
                "vegetated_frames_with_right_signs": int(sum(right_signs)),
                "vegetated_frames": len(right_signs),
                "cl_spread": {
                    "std_across_vegetated_frames_at_nominal": float(
                        cl_table[vegetated, len(speeds) // 2].std()
                    ),
                    "mean_fall_per_frame_over_the_band": float(
                        (cl_table[vegetated, 0] - cl_table[vegetated, -1]).mean()
                    ),
                },
                "frame_fast": g["fast"]["frame"],
                "frame_slow": g["slow"]["frame"],
                "G_fast": g["fast"]["calibrated"],
                "G_slow": g["slow"]["calibrated"],
                "G_fast_paper": g["fast"]["paper"],
                "G_slow_paper": g["slow"]["paper"],
                "G_fast_all_frames": g["fast"]["all"],
                "G_slow_all_frames": g["slow"]["all"],
            }
        )
    if args.json:
        args.json.write_text(json.dumps(report, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
