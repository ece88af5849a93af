"""Compare training checkpoints on held-out fields as the camera sees them: per class IoU, precision and
recall, and the share of pixels each model calls weed against the truth, sharp and blurred. For the A/B
runs that choose a training recipe (docs/model.md); prints a table, optionally writes JSON.

    .venv/bin/python scripts/compare_checkpoints.py runs/default-v2.pt runs/ab/*/last.pt \
        --val-data runs/heldout-v3 --blur 1 5 9 [--bias-fit-data runs/heldout-v3/calib] [--json out.json]

With --bias-fit-data, also the weed IoU after adding to the weed logit the offset that maximises weed IoU on
those other held-out fields (a prior shift: a model that calls too few pixels weed gains recall).

A checkpoint is a bare state dict (companion/models/default.pt) or a run's best.pt / last.pt. The fields are
cut into the same 256 px tiles that training validates on.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from ground_tools.training.batches import grid_tiles
from ground_tools.training.checkpoints import load_initial_weights
from ground_tools.training.data import load_sources
from ground_tools.training.model import CLASS_NAMES, DEFAULT_ARCHITECTURE, build_model
from ground_tools.training.tensors import to_input_tensor
from ground_tools.training.validation import confusion_counts
from mission.motion_blur import motion_blur

TILE_PX = 256


WEED = 2
BIAS_GRID = np.round(np.arange(0.0, 3.01, 0.25), 2)


def logits_of(model, tiles, blur_px: float, batch_size: int = 8) -> np.ndarray:
    """N x classes x H x W float16 logits of the tiles, blurred vertically by blur_px."""
    import torch

    out = []
    with torch.no_grad():
        for start in range(0, len(tiles), batch_size):
            chunk = tiles[start : start + batch_size]
            images = np.stack([motion_blur(image, blur_px) if blur_px > 1 else image for image, _ in chunk])
            out.append(model(to_input_tensor(images)).numpy().astype(np.float16))
    return np.concatenate(out)


def confusion_with_bias(logits: np.ndarray, labels: np.ndarray, weed_bias: float) -> np.ndarray:
    shifted = logits.astype(np.float32)
    shifted[:, WEED] += weed_bias
    return confusion_counts(shifted.argmax(1), labels)


def best_weed_bias(logits: np.ndarray, labels: np.ndarray) -> float:
    """The weed logit offset on BIAS_GRID with the highest weed IoU on these tiles."""
    ious = [class_scores(confusion_with_bias(logits, labels, b))["iou_weed"] for b in BIAS_GRID]
    return float(BIAS_GRID[int(np.nanargmax(ious))])


def class_scores(confusion: np.ndarray) -> dict:
    """IoU, precision, recall per class, and the predicted / true share of weed pixels."""
    tp = np.diag(confusion).astype(float)
    predicted, true = confusion.sum(0).astype(float), confusion.sum(1).astype(float)
    scores = {}
    for index, name in enumerate(CLASS_NAMES):
        union = predicted[index] + true[index] - tp[index]
        scores[f"iou_{name}"] = tp[index] / union if union else float("nan")
        scores[f"precision_{name}"] = tp[index] / predicted[index] if predicted[index] else float("nan")
        scores[f"recall_{name}"] = tp[index] / true[index] if true[index] else float("nan")
    total = confusion.sum()
    scores["weed_share_predicted"] = predicted[2] / total
    scores["weed_share_true"] = true[2] / total
    return scores


def tiles_of(sources: list[Path]) -> list[tuple[np.ndarray, np.ndarray]]:
    rasters = load_sources(sources)
    tiles = [tile for raster in rasters for tile in grid_tiles(raster.image, raster.labels, TILE_PX)]
    print(f"{len(tiles)} tiles of {TILE_PX} px from {', '.join(r.field for r in rasters)}")
    return tiles


def main() -> int:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("checkpoints", nargs="+", type=Path)
    parser.add_argument("--val-data", type=Path, required=True, action="append")
    parser.add_argument("--blur", type=float, nargs="+", default=[1.0], help="vertical blur lengths, px")
    parser.add_argument(
        "--bias-fit-data", type=Path, action="append", help="fields to fit the weed offset on"
    )
    parser.add_argument("--threads", type=int, default=1)
    parser.add_argument("--json", type=Path)
    args = parser.parse_args()
    import torch

    torch.set_num_threads(args.threads)
    tiles = tiles_of(args.val_data)
    fit_tiles = tiles_of(args.bias_fit_data) if args.bias_fit_data else None
    rows = []
    for path in args.checkpoints:
        model = build_model(DEFAULT_ARCHITECTURE).to(memory_format=torch.channels_last)
        load_initial_weights(path, model, DEFAULT_ARCHITECTURE)
        model.eval()
        bias = 0.0
        if fit_tiles is not None:
            bias = best_weed_bias(logits_of(model, fit_tiles, 1.0), np.stack([t[1] for t in fit_tiles]))
        labels = np.stack([t[1] for t in tiles])
        for blur in args.blur:
            logits = logits_of(model, tiles, blur)
            for weed_bias in sorted({0.0, bias}):
                scores = class_scores(confusion_with_bias(logits, labels, weed_bias))
                rows.append({"checkpoint": str(path), "blur_px": blur, "weed_bias": weed_bias, **scores})
                print(
                    f"{str(path):34s} blur {blur:4.1f} bias {weed_bias:4.2f}  IoU crop {scores['iou_crop']:.3f}"
                    f" weed {scores['iou_weed']:.3f}  weed P {scores['precision_weed']:.3f}"
                    f" R {scores['recall_weed']:.3f}  weed share {scores['weed_share_predicted']:.4f}"
                    f" (true {scores['weed_share_true']:.4f})",
                    flush=True,
                )
    if args.json:
        args.json.write_text(json.dumps(rows, indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
